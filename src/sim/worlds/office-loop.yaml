# office-loop: a 2 m corridor round a closed central block (x 0..30, y 0..40).
# The corridor's outer walls are x = -2, x = 32, y = -2, y = 42; rooms open off the outer side through
# 1 m doorways (entrance lobby, meeting room and an office to the south; copy room, kitchen and an
# office to the east; quiet room and an office to the north; an office to the west). Other doors are
# closed leaves (dark segments). Walls carry posters, notice boards, doors and blank stretches.
# Route `loop` walks once round the corridor centre line (148 m) and ends where it started.
name: office-loop
description: "corridors round a 30 x 40 m central block, offices and a kitchen off the outer side"
ceiling: {height_m: 2.7, texture: [ceiling]}
floor: {texture: [carpet]}
lighting:
  ambient: 0.55
  lights:
    - {at: [5, -1], intensity: 0.45, radius_m: 5}
    - {at: [15, -1], intensity: 0.45, radius_m: 5}
    - {at: [25, -1], intensity: 0.45, radius_m: 5}
    - {at: [31, 5], intensity: 0.45, radius_m: 5}
    - {at: [31, 15], intensity: 0.45, radius_m: 5}
    - {at: [31, 25], intensity: 0.45, radius_m: 5}
    - {at: [31, 35], intensity: 0.45, radius_m: 5}
    - {at: [25, 41], intensity: 0.45, radius_m: 5}
    - {at: [15, 41], intensity: 0.45, radius_m: 5}
    - {at: [5, 41], intensity: 0.45, radius_m: 5}
    - {at: [-1, 35], intensity: 0.45, radius_m: 5}
    - {at: [-1, 25], intensity: 0.45, radius_m: 5}
    - {at: [-1, 15], intensity: 0.45, radius_m: 5}
    - {at: [-1, 5], intensity: 0.45, radius_m: 5}
    - {at: [3, -5], intensity: 0.5, radius_m: 4}
    - {at: [15.5, -5.5], intensity: 0.5, radius_m: 4}
    - {at: [22.5, -5], intensity: 0.5, radius_m: 4}
    - {at: [34.5, 4], intensity: 0.5, radius_m: 4}
    - {at: [35, 17], intensity: 0.5, radius_m: 4}
    - {at: [35, 28.5], intensity: 0.5, radius_m: 4}
    - {at: [9, 44.5], intensity: 0.5, radius_m: 4}
    - {at: [21, 45], intensity: 0.5, radius_m: 4}
    - {at: [-5, 30], intensity: 0.5, radius_m: 4}
textures:
  ceiling:          {plain: 202, noise: 2, procedural: grain}
  # floor: a low-contrast aerial crop reads as flecked carpet
  carpet:           {photo: aero3.jpg, crop: [0.3, 0.3, 0.3, 0.3], width_m: 3, height_m: 3, contrast: 0.15, procedural: grain}
  blank:            {plain: 188, noise: 3, procedural: grain}
  blank_warm:       {plain: 172, noise: 3, procedural: grain}
  concrete:         {photo: building.jpg, crop: [0.05, 0.55, 0.3, 0.3], width_m: 3, height_m: 2.7, contrast: 0.15, procedural: grain}
  room_wall:        {plain: 198, noise: 3, procedural: grain}
  room_wall2:       {photo: leuvenA.jpg, crop: [0.55, 0, 0.4, 0.3], width_m: 3, height_m: 2.7, contrast: 0.2, procedural: blobs}
  # closed doors: dark wood leaves
  door:             {plain: 72, noise: 4, width_m: 1, height_m: 2.7, procedural: stripes}
  # fire / plant-room doors
  door_grey:        {plain: 112, noise: 3, width_m: 1, height_m: 2.7, procedural: stripes}
  # lobby entrance doors
  glass:            {plain: 140, noise: 2, width_m: 2, height_m: 2.7, procedural: grain}
  # notice boards: stacked sheets of music
  notice:           {photo: notes.png, width_m: 1.8, height_m: 0.3, procedural: stripes}
  # notice board: newspaper cuttings
  notice_news:      {photo: sudoku.png, crop: [0, 0, 1, 0.5], width_m: 1.8, height_m: 0.9, contrast: 0.8, procedural: tiles}
  # posters: 1.2 m floor-to-ceiling panels
  poster_starry:    {photo: starry_night.jpg, crop: [0.3, 0, 0.35, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_butterfly: {photo: butterfly.jpg, crop: [0.25, 0, 0.32, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_fruits:    {photo: fruits.jpg, crop: [0, 0, 0.42, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_baboon:    {photo: baboon.jpg, crop: [0.3, 0, 0.44, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_messi:     {photo: messi5.jpg, crop: [0.35, 0, 0.28, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_fish:      {photo: HappyFish.jpg, crop: [0.3, 0, 0.33, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_squirrel:  {photo: squirrel_cls.jpg, crop: [0.3, 0, 0.35, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_suzanne:   {photo: Blender_Suzanne1.jpg, crop: [0.3, 0, 0.33, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_aero:      {photo: aero1.jpg, crop: [0, 0, 0.33, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_graf:      {photo: graf1.png, crop: [0.5, 0, 0.36, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_smarties:  {photo: smarties.png, crop: [0.2, 0, 0.38, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_aloe:      {photo: aloeL.jpg, crop: [0.3, 0, 0.38, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_orange:    {photo: orange.jpg, crop: [0.25, 0, 0.44, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_shapes:    {photo: pic2.png, crop: [0.2, 0, 0.33, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  poster_blox:      {photo: blox.jpg, crop: [0.3, 0, 0.44, 1], width_m: 1.2, height_m: 2.7, procedural: blobs}
  # mural facing the lobby
  mural:            {photo: leuvenB.jpg, width_m: 4, height_m: 2.7, contrast: 0.8, procedural: bricks}
  desk:             {photo: rubberwhale1.png, crop: [0.32, 0.8, 0.33, 0.2], width_m: 1.2, height_m: 0.75, contrast: 0.6, procedural: grain}
  cabinet:          {plain: 150, noise: 3, procedural: stripes}
  # printer, fridge
  machine:          {plain: 220, noise: 2, procedural: grain}
  counter:          {photo: stuff.jpg, crop: [0, 0.5, 1, 0.5], width_m: 1.5, height_m: 0.9, contrast: 0.8, procedural: tiles}
  sofa:             {photo: rubberwhale1.png, crop: [0.63, 0, 0.32, 0.6], width_m: 1, height_m: 0.8, procedural: grain}
  shelf:            {photo: box_in_scene.png, crop: [0.2, 0.05, 0.6, 0.6], width_m: 1.6, height_m: 1.8, procedural: stripes}
walls:
  # ---- corridor, outer side (rooms behind it) ----
  # south: office S1 door x 4..5, lobby opening x 13.5..17.5, meeting-room door x 20..21
  - {from: [-2, -2], to: [1, -2], texture: [blank]}
  - {from: [1, -2], to: [2.2, -2], texture: [poster_starry], u_offset_m: 0}
  - {from: [2.2, -2], to: [4, -2], texture: [concrete]}
  - {from: [5, -2], to: [8, -2], texture: [blank_warm]}
  - {from: [8, -2], to: [9, -2], texture: [door], u_offset_m: 0}
  - {from: [9, -2], to: [13.5, -2], texture: [blank]}
  - {from: [17.5, -2], to: [20, -2], texture: [concrete]}
  - {from: [21, -2], to: [22.5, -2], texture: [blank_warm]}
  - {from: [22.5, -2], to: [24.3, -2], texture: [notice], u_offset_m: 0}
  - {from: [24.3, -2], to: [27, -2], texture: [blank]}
  - {from: [27, -2], to: [28.2, -2], texture: [poster_fish], u_offset_m: 0}
  - {from: [28.2, -2], to: [29.5, -2], texture: [concrete]}
  - {from: [29.5, -2], to: [30.5, -2], texture: [door_grey], u_offset_m: 0}
  - {from: [30.5, -2], to: [32, -2], texture: [blank_warm]}
  # east: copy-room door y 3..4, kitchen door y 15..16.2, office E1 door y 27..28
  - {from: [32, -2], to: [32, 3], texture: [blank_warm]}
  - {from: [32, 4], to: [32, 8], texture: [blank]}
  - {from: [32, 8], to: [32, 9.2], texture: [poster_aero], u_offset_m: 0}
  - {from: [32, 9.2], to: [32, 10], texture: [concrete]}
  - {from: [32, 10], to: [32, 11], texture: [door], u_offset_m: 0}
  - {from: [32, 11], to: [32, 15], texture: [blank_warm]}
  - {from: [32, 16.2], to: [32, 18], texture: [blank]}
  - {from: [32, 18], to: [32, 19.8], texture: [notice_news], u_offset_m: 0}
  - {from: [32, 19.8], to: [32, 22], texture: [concrete]}
  - {from: [32, 22], to: [32, 23], texture: [door], u_offset_m: 0}
  - {from: [32, 23], to: [32, 27], texture: [blank_warm]}
  - {from: [32, 28], to: [32, 30], texture: [blank]}
  - {from: [32, 30], to: [32, 31.2], texture: [poster_squirrel], u_offset_m: 0}
  - {from: [32, 31.2], to: [32, 34], texture: [concrete]}
  - {from: [32, 34], to: [32, 35], texture: [door_grey], u_offset_m: 0}
  - {from: [32, 35], to: [32, 38], texture: [blank_warm]}
  - {from: [32, 38], to: [32, 39.2], texture: [poster_orange], u_offset_m: 0}
  - {from: [32, 39.2], to: [32, 42], texture: [blank]}
  # north: quiet-room door x 10..11, office N1 door x 19..20
  - {from: [-2, 42], to: [2, 42], texture: [blank]}
  - {from: [2, 42], to: [3, 42], texture: [door], u_offset_m: 0}
  - {from: [3, 42], to: [5, 42], texture: [blank_warm]}
  - {from: [5, 42], to: [6.2, 42], texture: [poster_messi], u_offset_m: 0}
  - {from: [6.2, 42], to: [10, 42], texture: [concrete]}
  - {from: [11, 42], to: [15, 42], texture: [blank]}
  - {from: [15, 42], to: [16, 42], texture: [door_grey], u_offset_m: 0}
  - {from: [16, 42], to: [19, 42], texture: [blank_warm]}
  - {from: [20, 42], to: [22, 42], texture: [concrete]}
  - {from: [22, 42], to: [23.2, 42], texture: [poster_blox], u_offset_m: 0}
  - {from: [23.2, 42], to: [25, 42], texture: [blank]}
  - {from: [25, 42], to: [26, 42], texture: [door], u_offset_m: 0}
  - {from: [26, 42], to: [27.5, 42], texture: [blank_warm]}
  - {from: [27.5, 42], to: [29.3, 42], texture: [notice], u_offset_m: 0}
  - {from: [29.3, 42], to: [32, 42], texture: [concrete]}
  # west: office W1 door y 31..32
  - {from: [-2, -2], to: [-2, 4], texture: [concrete]}
  - {from: [-2, 4], to: [-2, 5], texture: [door_grey], u_offset_m: 0}
  - {from: [-2, 5], to: [-2, 8], texture: [blank]}
  - {from: [-2, 8], to: [-2, 9.2], texture: [poster_suzanne], u_offset_m: 0}
  - {from: [-2, 9.2], to: [-2, 14], texture: [blank_warm]}
  - {from: [-2, 14], to: [-2, 15], texture: [door], u_offset_m: 0}
  - {from: [-2, 15], to: [-2, 18], texture: [concrete]}
  - {from: [-2, 18], to: [-2, 19.8], texture: [notice_news], u_offset_m: 0}
  - {from: [-2, 19.8], to: [-2, 22], texture: [blank]}
  - {from: [-2, 22], to: [-2, 23.2], texture: [poster_shapes], u_offset_m: 0}
  - {from: [-2, 23.2], to: [-2, 31], texture: [blank_warm]}
  - {from: [-2, 32], to: [-2, 36], texture: [concrete]}
  - {from: [-2, 36], to: [-2, 37], texture: [door], u_offset_m: 0}
  - {from: [-2, 37], to: [-2, 39], texture: [blank]}
  - {from: [-2, 39], to: [-2, 40.2], texture: [poster_aloe], u_offset_m: 0}
  - {from: [-2, 40.2], to: [-2, 42], texture: [blank_warm]}
  # ---- central block (closed) ----
  - {from: [0, 0], to: [3, 0], texture: [blank]}
  - {from: [3, 0], to: [4.2, 0], texture: [poster_butterfly], u_offset_m: 0}
  - {from: [4.2, 0], to: [7, 0], texture: [blank_warm]}
  - {from: [7, 0], to: [8, 0], texture: [door], u_offset_m: 0}
  - {from: [8, 0], to: [10.5, 0], texture: [blank]}
  - {from: [10.5, 0], to: [12.3, 0], texture: [notice_news], u_offset_m: 0}
  - {from: [12.3, 0], to: [13.5, 0], texture: [blank_warm]}
  - {from: [13.5, 0], to: [17.5, 0], texture: [mural], u_offset_m: 0}
  - {from: [17.5, 0], to: [20, 0], texture: [blank]}
  - {from: [20, 0], to: [21, 0], texture: [door], u_offset_m: 0}
  - {from: [21, 0], to: [24, 0], texture: [blank_warm]}
  - {from: [24, 0], to: [25.2, 0], texture: [poster_smarties], u_offset_m: 0}
  - {from: [25.2, 0], to: [27.5, 0], texture: [blank]}
  - {from: [27.5, 0], to: [28.5, 0], texture: [door_grey], u_offset_m: 0}
  - {from: [28.5, 0], to: [30, 0], texture: [blank_warm]}
  - {from: [30, 0], to: [30, 4], texture: [blank]}
  - {from: [30, 4], to: [30, 5], texture: [door], u_offset_m: 0}
  - {from: [30, 5], to: [30, 9], texture: [concrete]}
  - {from: [30, 9], to: [30, 10.2], texture: [poster_baboon], u_offset_m: 0}
  - {from: [30, 10.2], to: [30, 13], texture: [blank]}
  - {from: [30, 13], to: [30, 14.8], texture: [notice], u_offset_m: 0}
  - {from: [30, 14.8], to: [30, 17], texture: [concrete]}
  - {from: [30, 17], to: [30, 18], texture: [door], u_offset_m: 0}
  - {from: [30, 18], to: [30, 21.5], texture: [blank]}
  - {from: [30, 21.5], to: [30, 22.7], texture: [poster_graf], u_offset_m: 0}
  - {from: [30, 22.7], to: [30, 26], texture: [concrete]}
  - {from: [30, 26], to: [30, 27], texture: [door], u_offset_m: 0}
  - {from: [30, 27], to: [30, 31], texture: [blank]}
  - {from: [30, 31], to: [30, 32.2], texture: [poster_fruits], u_offset_m: 0}
  - {from: [30, 32.2], to: [30, 35], texture: [concrete]}
  - {from: [30, 35], to: [30, 36.8], texture: [notice_news], u_offset_m: 0}
  - {from: [30, 36.8], to: [30, 40], texture: [blank]}
  - {from: [0, 40], to: [3, 40], texture: [blank_warm]}
  - {from: [3, 40], to: [4, 40], texture: [door], u_offset_m: 0}
  - {from: [4, 40], to: [7, 40], texture: [blank]}
  - {from: [7, 40], to: [8.2, 40], texture: [poster_starry], u_offset_m: 0}
  - {from: [8.2, 40], to: [12, 40], texture: [blank_warm]}
  - {from: [12, 40], to: [13.8, 40], texture: [notice], u_offset_m: 0}
  - {from: [13.8, 40], to: [16, 40], texture: [blank]}
  - {from: [16, 40], to: [17, 40], texture: [door], u_offset_m: 0}
  - {from: [17, 40], to: [20, 40], texture: [blank_warm]}
  - {from: [20, 40], to: [21.2, 40], texture: [poster_fish], u_offset_m: 0}
  - {from: [21.2, 40], to: [24, 40], texture: [blank]}
  - {from: [24, 40], to: [25, 40], texture: [door_grey], u_offset_m: 0}
  - {from: [25, 40], to: [27, 40], texture: [blank_warm]}
  - {from: [27, 40], to: [28.2, 40], texture: [poster_aero], u_offset_m: 0}
  - {from: [28.2, 40], to: [30, 40], texture: [blank]}
  - {from: [0, 0], to: [0, 2.5], texture: [blank]}
  - {from: [0, 2.5], to: [0, 3.7], texture: [poster_orange], u_offset_m: 0}
  - {from: [0, 3.7], to: [0, 6], texture: [blank_warm]}
  - {from: [0, 6], to: [0, 7], texture: [door], u_offset_m: 0}
  - {from: [0, 7], to: [0, 10], texture: [concrete]}
  - {from: [0, 10], to: [0, 11.8], texture: [notice], u_offset_m: 0}
  - {from: [0, 11.8], to: [0, 15], texture: [blank]}
  - {from: [0, 15], to: [0, 16], texture: [door], u_offset_m: 0}
  - {from: [0, 16], to: [0, 19], texture: [blank_warm]}
  - {from: [0, 19], to: [0, 20.2], texture: [poster_messi], u_offset_m: 0}
  - {from: [0, 20.2], to: [0, 24], texture: [concrete]}
  - {from: [0, 24], to: [0, 25], texture: [door_grey], u_offset_m: 0}
  - {from: [0, 25], to: [0, 28], texture: [blank]}
  - {from: [0, 28], to: [0, 29.2], texture: [poster_squirrel], u_offset_m: 0}
  - {from: [0, 29.2], to: [0, 33], texture: [blank_warm]}
  - {from: [0, 33], to: [0, 34], texture: [door], u_offset_m: 0}
  - {from: [0, 34], to: [0, 36.5], texture: [concrete]}
  - {from: [0, 36.5], to: [0, 38.3], texture: [notice_news], u_offset_m: 0}
  - {from: [0, 38.3], to: [0, 40], texture: [blank]}
  # ---- rooms (only those with open doorways are built) ----
  # office S1 (x 0..6, y -8..-2)
  - {polyline: [[0, -2], [0, -8], [6, -8], [6, -2]], texture: [room_wall, room_wall2, room_wall]}
  - {box: [0.6, -7.4, 2.4, -6.6], texture: [desk], height_m: 0.75}
  - {box: [3.4, -7.4, 5.2, -6.6], texture: [desk], height_m: 0.75}
  - {box: [0.05, -5, 0.5, -3], texture: [cabinet], height_m: 1.2}
  # entrance lobby (x 12..19, y -9..-2), glass entrance doors x 14.5..16.5, reception desk
  - {polyline: [[12, -2], [12, -9], [14.5, -9]], texture: [concrete, room_wall]}
  - {from: [14.5, -9], to: [16.5, -9], texture: [glass], u_offset_m: 0}
  - {polyline: [[16.5, -9], [19, -9], [19, -2]], texture: [room_wall, concrete]}
  - {polygon: [[16.8, -6.2], [18.6, -6.2], [18.6, -4], [18, -4], [18, -5.6], [16.8, -5.6]], texture: [desk], height_m: 1.1}
  - {box: [12.1, -8, 12.6, -4.5], texture: [sofa], height_m: 0.8}
  # meeting room (x 19..26, y -8..-2)
  - {polyline: [[19, -8], [26, -8], [26, -2]], texture: [room_wall2, room_wall]}
  - {box: [20.5, -6.5, 24.5, -4.5], texture: [desk], height_m: 0.75}
  # copy room (x 32..37, y 1..7): printer
  - {polyline: [[32, 1], [37, 1], [37, 7], [32, 7]], texture: [room_wall, room_wall2, room_wall]}
  - {box: [35.8, 3, 36.9, 4], texture: [machine], height_m: 1.1}
  - {box: [33, 1.05, 35, 1.5], texture: [shelf], height_m: 1.8}
  # kitchen (x 32..38, y 13..21): counter, table, fridge
  - {polyline: [[32, 13], [38, 13], [38, 21], [32, 21]], texture: [room_wall2, counter, room_wall]}
  - {box: [37.3, 14, 37.95, 20], texture: [counter], height_m: 0.9}
  - {box: [34.2, 16.5, 35.6, 18.5], texture: [desk], height_m: 0.75}
  - {box: [37.2, 20.2, 37.95, 20.95], texture: [machine], height_m: 1.9}
  # office E1 (x 32..38, y 25..32)
  - {polyline: [[32, 25], [38, 25], [38, 32], [32, 32]], texture: [room_wall, room_wall2, room_wall]}
  - {box: [36.4, 26, 37.2, 28], texture: [desk], height_m: 0.75}
  - {box: [36.4, 29, 37.2, 31], texture: [desk], height_m: 0.75}
  # quiet room (x 6..12, y 42..47)
  - {polyline: [[6, 42], [6, 47], [12, 47], [12, 42]], texture: [room_wall, room_wall2, room_wall]}
  - {box: [6.6, 45.8, 9, 46.7], texture: [sofa], height_m: 0.8}
  - {box: [7.2, 44.2, 8.4, 45], texture: [desk], height_m: 0.45}
  # office N1 (x 18..24, y 42..48)
  - {polyline: [[18, 42], [18, 48], [24, 48], [24, 42]], texture: [room_wall2, room_wall, room_wall]}
  - {box: [19, 46.6, 21, 47.4], texture: [desk], height_m: 0.75}
  - {box: [22, 46.6, 23.6, 47.4], texture: [desk], height_m: 0.75}
  - {box: [23.5, 42.5, 23.95, 44.5], texture: [shelf], height_m: 1.8}
  # office W1 (x -8..-2, y 26..34)
  - {polyline: [[-2, 26], [-8, 26], [-8, 34], [-2, 34]], texture: [room_wall, room_wall2, room_wall]}
  - {box: [-7.4, 28, -6.6, 30], texture: [desk], height_m: 0.75}
  - {box: [-7.4, 31, -6.6, 33], texture: [desk], height_m: 0.75}
routes:
  # once round the corridor centre line, starting and ending outside the lobby
  - {name: loop, points: [[15.5, -1], [31, -1], [31, 41], [-1, 41], [-1, -1], [15.5, -1]]}
  # turning twice in the west corridor
  - {name: spin, kind: spin, at: [-1, 20], turns: 2, start_yaw_deg: 90}
places:
  - {name: entrance, at: [15.5, -7.5]}
  - {name: lobby, at: [15.5, -4]}
  - {name: reception, at: [17.3, -3.6]}
  - {name: meeting-room, at: [22.5, -3.3]}
  - {name: office-s1, at: [3, -5]}
  - {name: printer, at: [35, 3.5]}
  - {name: kitchen, at: [34.5, 15.2]}
  - {name: office-e1, at: [34.5, 28.5]}
  - {name: quiet-room, at: [9, 43.5]}
  - {name: office-n1, at: [21, 44.5]}
  - {name: office-w1, at: [-5, 30]}
  - {name: corridor-se, at: [31, -1]}
  - {name: corridor-ne, at: [31, 41]}
  - {name: corridor-nw, at: [-1, 41]}
  - {name: corridor-sw, at: [-1, -1]}
