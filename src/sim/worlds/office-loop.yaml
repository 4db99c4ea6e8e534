# office-loop: a 2 m corridor round a closed central block (x 2..32, y 2.5..42.5).
# The corridor's outer walls are x = 0, x = 34, y = 0.5, y = 44.5; rooms open off the outer side through
# 1 m doorways (entrance lobby, meeting room and an office to the south; copy room, kitchen and an
# office to the east; quiet room and an office to the north; an office to the west). Other doors are
# closed leaves (dark segments). Walls carry posters, notice boards, doors and blank stretches.
# Route `loop` walks once round the corridor centre line (148 m) and ends where it started;
# (3, 1.5) facing east (scripts/demo.sh's view) looks down the south corridor.
name: office-loop
description: "corridors round a 30 x 40 m central block, offices and a kitchen off the outer side"
ceiling: {height_m: 2.7, texture: [ceiling]}
floor: {texture: [carpet]}
lighting:
  ambient: 0.55
  lights:
    - {at: [7, 1.5], intensity: 0.45, radius_m: 5}
    - {at: [17, 1.5], intensity: 0.45, radius_m: 5}
    - {at: [27, 1.5], intensity: 0.45, radius_m: 5}
    - {at: [33, 7.5], intensity: 0.45, radius_m: 5}
    - {at: [33, 17.5], intensity: 0.45, radius_m: 5}
    - {at: [33, 27.5], intensity: 0.45, radius_m: 5}
    - {at: [33, 37.5], intensity: 0.45, radius_m: 5}
    - {at: [27, 43.5], intensity: 0.45, radius_m: 5}
    - {at: [17, 43.5], intensity: 0.45, radius_m: 5}
    - {at: [7, 43.5], intensity: 0.45, radius_m: 5}
    - {at: [1, 37.5], intensity: 0.45, radius_m: 5}
    - {at: [1, 27.5], intensity: 0.45, radius_m: 5}
    - {at: [1, 17.5], intensity: 0.45, radius_m: 5}
    - {at: [1, 7.5], intensity: 0.45, radius_m: 5}
    - {at: [5, -2.5], intensity: 0.5, radius_m: 4}
    - {at: [17.5, -3], intensity: 0.5, radius_m: 4}
    - {at: [24.5, -2.5], intensity: 0.5, radius_m: 4}
    - {at: [36.5, 6.5], intensity: 0.5, radius_m: 4}
    - {at: [37, 19.5], intensity: 0.5, radius_m: 4}
    - {at: [37, 31], intensity: 0.5, radius_m: 4}
    - {at: [11, 47], intensity: 0.5, radius_m: 4}
    - {at: [23, 47.5], intensity: 0.5, radius_m: 4}
    - {at: [-3, 32.5], intensity: 0.5, radius_m: 4}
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
  - {from: [0, 0.5], to: [3, 0.5], texture: [blank]}
  - {from: [3, 0.5], to: [4.2, 0.5], texture: [poster_starry], u_offset_m: 0}
  - {from: [4.2, 0.5], to: [6, 0.5], texture: [concrete]}
  - {from: [7, 0.5], to: [10, 0.5], texture: [blank_warm]}
  - {from: [10, 0.5], to: [11, 0.5], texture: [door], u_offset_m: 0}
  - {from: [11, 0.5], to: [15.5, 0.5], texture: [blank]}
  - {from: [19.5, 0.5], to: [22, 0.5], texture: [concrete]}
  - {from: [23, 0.5], to: [24.5, 0.5], texture: [blank_warm]}
  - {from: [24.5, 0.5], to: [26.3, 0.5], texture: [notice], u_offset_m: 0}
  - {from: [26.3, 0.5], to: [29, 0.5], texture: [blank]}
  - {from: [29, 0.5], to: [30.2, 0.5], texture: [poster_fish], u_offset_m: 0}
  - {from: [30.2, 0.5], to: [31.5, 0.5], texture: [concrete]}
  - {from: [31.5, 0.5], to: [32.5, 0.5], texture: [door_grey], u_offset_m: 0}
  - {from: [32.5, 0.5], to: [34, 0.5], texture: [blank_warm]}
  # east: copy-room door y 3..4, kitchen door y 15..16.2, office E1 door y 27..28
  - {from: [34, 0.5], to: [34, 5.5], texture: [blank_warm]}
  - {from: [34, 6.5], to: [34, 10.5], texture: [blank]}
  - {from: [34, 10.5], to: [34, 11.7], texture: [poster_aero], u_offset_m: 0}
  - {from: [34, 11.7], to: [34, 12.5], texture: [concrete]}
  - {from: [34, 12.5], to: [34, 13.5], texture: [door], u_offset_m: 0}
  - {from: [34, 13.5], to: [34, 17.5], texture: [blank_warm]}
  - {from: [34, 18.7], to: [34, 20.5], texture: [blank]}
  - {from: [34, 20.5], to: [34, 22.3], texture: [notice_news], u_offset_m: 0}
  - {from: [34, 22.3], to: [34, 24.5], texture: [concrete]}
  - {from: [34, 24.5], to: [34, 25.5], texture: [door], u_offset_m: 0}
  - {from: [34, 25.5], to: [34, 29.5], texture: [blank_warm]}
  - {from: [34, 30.5], to: [34, 32.5], texture: [blank]}
  - {from: [34, 32.5], to: [34, 33.7], texture: [poster_squirrel], u_offset_m: 0}
  - {from: [34, 33.7], to: [34, 36.5], texture: [concrete]}
  - {from: [34, 36.5], to: [34, 37.5], texture: [door_grey], u_offset_m: 0}
  - {from: [34, 37.5], to: [34, 40.5], texture: [blank_warm]}
  - {from: [34, 40.5], to: [34, 41.7], texture: [poster_orange], u_offset_m: 0}
  - {from: [34, 41.7], to: [34, 44.5], texture: [blank]}
  # north: quiet-room door x 10..11, office N1 door x 19..20
  - {from: [0, 44.5], to: [4, 44.5], texture: [blank]}
  - {from: [4, 44.5], to: [5, 44.5], texture: [door], u_offset_m: 0}
  - {from: [5, 44.5], to: [7, 44.5], texture: [blank_warm]}
  - {from: [7, 44.5], to: [8.2, 44.5], texture: [poster_messi], u_offset_m: 0}
  - {from: [8.2, 44.5], to: [12, 44.5], texture: [concrete]}
  - {from: [13, 44.5], to: [17, 44.5], texture: [blank]}
  - {from: [17, 44.5], to: [18, 44.5], texture: [door_grey], u_offset_m: 0}
  - {from: [18, 44.5], to: [21, 44.5], texture: [blank_warm]}
  - {from: [22, 44.5], to: [24, 44.5], texture: [concrete]}
  - {from: [24, 44.5], to: [25.2, 44.5], texture: [poster_blox], u_offset_m: 0}
  - {from: [25.2, 44.5], to: [27, 44.5], texture: [blank]}
  - {from: [27, 44.5], to: [28, 44.5], texture: [door], u_offset_m: 0}
  - {from: [28, 44.5], to: [29.5, 44.5], texture: [blank_warm]}
  - {from: [29.5, 44.5], to: [31.3, 44.5], texture: [notice], u_offset_m: 0}
  - {from: [31.3, 44.5], to: [34, 44.5], texture: [concrete]}
  # west: office W1 door y 31..32
  - {from: [0, 0.5], to: [0, 6.5], texture: [concrete]}
  - {from: [0, 6.5], to: [0, 7.5], texture: [door_grey], u_offset_m: 0}
  - {from: [0, 7.5], to: [0, 10.5], texture: [blank]}
  - {from: [0, 10.5], to: [0, 11.7], texture: [poster_suzanne], u_offset_m: 0}
  - {from: [0, 11.7], to: [0, 16.5], texture: [blank_warm]}
  - {from: [0, 16.5], to: [0, 17.5], texture: [door], u_offset_m: 0}
  - {from: [0, 17.5], to: [0, 20.5], texture: [concrete]}
  - {from: [0, 20.5], to: [0, 22.3], texture: [notice_news], u_offset_m: 0}
  - {from: [0, 22.3], to: [0, 24.5], texture: [blank]}
  - {from: [0, 24.5], to: [0, 25.7], texture: [poster_shapes], u_offset_m: 0}
  - {from: [0, 25.7], to: [0, 33.5], texture: [blank_warm]}
  - {from: [0, 34.5], to: [0, 38.5], texture: [concrete]}
  - {from: [0, 38.5], to: [0, 39.5], texture: [door], u_offset_m: 0}
  - {from: [0, 39.5], to: [0, 41.5], texture: [blank]}
  - {from: [0, 41.5], to: [0, 42.7], texture: [poster_aloe], u_offset_m: 0}
  - {from: [0, 42.7], to: [0, 44.5], texture: [blank_warm]}
  # ---- central block (closed) ----
  - {from: [2, 2.5], to: [5, 2.5], texture: [blank]}
  - {from: [5, 2.5], to: [6.2, 2.5], texture: [poster_butterfly], u_offset_m: 0}
  - {from: [6.2, 2.5], to: [9, 2.5], texture: [blank_warm]}
  - {from: [9, 2.5], to: [10, 2.5], texture: [door], u_offset_m: 0}
  - {from: [10, 2.5], to: [12.5, 2.5], texture: [blank]}
  - {from: [12.5, 2.5], to: [14.3, 2.5], texture: [notice_news], u_offset_m: 0}
  - {from: [14.3, 2.5], to: [15.5, 2.5], texture: [blank_warm]}
  - {from: [15.5, 2.5], to: [19.5, 2.5], texture: [mural], u_offset_m: 0}
  - {from: [19.5, 2.5], to: [22, 2.5], texture: [blank]}
  - {from: [22, 2.5], to: [23, 2.5], texture: [door], u_offset_m: 0}
  - {from: [23, 2.5], to: [26, 2.5], texture: [blank_warm]}
  - {from: [26, 2.5], to: [27.2, 2.5], texture: [poster_smarties], u_offset_m: 0}
  - {from: [27.2, 2.5], to: [29.5, 2.5], texture: [blank]}
  - {from: [29.5, 2.5], to: [30.5, 2.5], texture: [door_grey], u_offset_m: 0}
  - {from: [30.5, 2.5], to: [32, 2.5], texture: [blank_warm]}
  - {from: [32, 2.5], to: [32, 6.5], texture: [blank]}
  - {from: [32, 6.5], to: [32, 7.5], texture: [door], u_offset_m: 0}
  - {from: [32, 7.5], to: [32, 11.5], texture: [concrete]}
  - {from: [32, 11.5], to: [32, 12.7], texture: [poster_baboon], u_offset_m: 0}
  - {from: [32, 12.7], to: [32, 15.5], texture: [blank]}
  - {from: [32, 15.5], to: [32, 17.3], texture: [notice], u_offset_m: 0}
  - {from: [32, 17.3], to: [32, 19.5], texture: [concrete]}
  - {from: [32, 19.5], to: [32, 20.5], texture: [door], u_offset_m: 0}
  - {from: [32, 20.5], to: [32, 24], texture: [blank]}
  - {from: [32, 24], to: [32, 25.2], texture: [poster_graf], u_offset_m: 0}
  - {from: [32, 25.2], to: [32, 28.5], texture: [concrete]}
  - {from: [32, 28.5], to: [32, 29.5], texture: [door], u_offset_m: 0}
  - {from: [32, 29.5], to: [32, 33.5], texture: [blank]}
  - {from: [32, 33.5], to: [32, 34.7], texture: [poster_fruits], u_offset_m: 0}
  - {from: [32, 34.7], to: [32, 37.5], texture: [concrete]}
  - {from: [32, 37.5], to: [32, 39.3], texture: [notice_news], u_offset_m: 0}
  - {from: [32, 39.3], to: [32, 42.5], texture: [blank]}
  - {from: [2, 42.5], to: [5, 42.5], texture: [blank_warm]}
  - {from: [5, 42.5], to: [6, 42.5], texture: [door], u_offset_m: 0}
  - {from: [6, 42.5], to: [9, 42.5], texture: [blank]}
  - {from: [9, 42.5], to: [10.2, 42.5], texture: [poster_starry], u_offset_m: 0}
  - {from: [10.2, 42.5], to: [14, 42.5], texture: [blank_warm]}
  - {from: [14, 42.5], to: [15.8, 42.5], texture: [notice], u_offset_m: 0}
  - {from: [15.8, 42.5], to: [18, 42.5], texture: [blank]}
  - {from: [18, 42.5], to: [19, 42.5], texture: [door], u_offset_m: 0}
  - {from: [19, 42.5], to: [22, 42.5], texture: [blank_warm]}
  - {from: [22, 42.5], to: [23.2, 42.5], texture: [poster_fish], u_offset_m: 0}
  - {from: [23.2, 42.5], to: [26, 42.5], texture: [blank]}
  - {from: [26, 42.5], to: [27, 42.5], texture: [door_grey], u_offset_m: 0}
  - {from: [27, 42.5], to: [29, 42.5], texture: [blank_warm]}
  - {from: [29, 42.5], to: [30.2, 42.5], texture: [poster_aero], u_offset_m: 0}
  - {from: [30.2, 42.5], to: [32, 42.5], texture: [blank]}
  - {from: [2, 2.5], to: [2, 5], texture: [blank]}
  - {from: [2, 5], to: [2, 6.2], texture: [poster_orange], u_offset_m: 0}
  - {from: [2, 6.2], to: [2, 8.5], texture: [blank_warm]}
  - {from: [2, 8.5], to: [2, 9.5], texture: [door], u_offset_m: 0}
  - {from: [2, 9.5], to: [2, 12.5], texture: [concrete]}
  - {from: [2, 12.5], to: [2, 14.3], texture: [notice], u_offset_m: 0}
  - {from: [2, 14.3], to: [2, 17.5], texture: [blank]}
  - {from: [2, 17.5], to: [2, 18.5], texture: [door], u_offset_m: 0}
  - {from: [2, 18.5], to: [2, 21.5], texture: [blank_warm]}
  - {from: [2, 21.5], to: [2, 22.7], texture: [poster_messi], u_offset_m: 0}
  - {from: [2, 22.7], to: [2, 26.5], texture: [concrete]}
  - {from: [2, 26.5], to: [2, 27.5], texture: [door_grey], u_offset_m: 0}
  - {from: [2, 27.5], to: [2, 30.5], texture: [blank]}
  - {from: [2, 30.5], to: [2, 31.7], texture: [poster_squirrel], u_offset_m: 0}
  - {from: [2, 31.7], to: [2, 35.5], texture: [blank_warm]}
  - {from: [2, 35.5], to: [2, 36.5], texture: [door], u_offset_m: 0}
  - {from: [2, 36.5], to: [2, 39], texture: [concrete]}
  - {from: [2, 39], to: [2, 40.8], texture: [notice_news], u_offset_m: 0}
  - {from: [2, 40.8], to: [2, 42.5], texture: [blank]}
  # ---- rooms (only those with open doorways are built) ----
  # office S1 (x 0..6, y -8..-2)
  - {polyline: [[2, 0.5], [2, -5.5], [8, -5.5], [8, 0.5]], texture: [room_wall, room_wall2, room_wall]}
  - {box: [2.6, -4.9, 4.4, -4.1], texture: [desk], height_m: 0.75}
  - {box: [5.4, -4.9, 7.2, -4.1], texture: [desk], height_m: 0.75}
  - {box: [2.05, -2.5, 2.5, -0.5], texture: [cabinet], height_m: 1.2}
  # entrance lobby (x 12..19, y -9..-2), glass entrance doors x 14.5..16.5, reception desk
  - {polyline: [[14, 0.5], [14, -6.5], [16.5, -6.5]], texture: [concrete, room_wall]}
  - {from: [16.5, -6.5], to: [18.5, -6.5], texture: [glass], u_offset_m: 0}
  - {polyline: [[18.5, -6.5], [21, -6.5], [21, 0.5]], texture: [room_wall, concrete]}
  - {polygon: [[18.8, -3.7], [20.6, -3.7], [20.6, -1.5], [20, -1.5], [20, -3.1], [18.8, -3.1]], texture: [desk], height_m: 1.1}
  - {box: [14.1, -5.5, 14.6, -2], texture: [sofa], height_m: 0.8}
  # meeting room (x 19..26, y -8..-2)
  - {polyline: [[21, -5.5], [28, -5.5], [28, 0.5]], texture: [room_wall2, room_wall]}
  - {box: [22.5, -4, 26.5, -2], texture: [desk], height_m: 0.75}
  # copy room (x 32..37, y 1..7): printer
  - {polyline: [[34, 3.5], [39, 3.5], [39, 9.5], [34, 9.5]], texture: [room_wall, room_wall2, room_wall]}
  - {box: [37.8, 5.5, 38.9, 6.5], texture: [machine], height_m: 1.1}
  - {box: [35, 3.55, 37, 4], texture: [shelf], height_m: 1.8}
  # kitchen (x 32..38, y 13..21): counter, table, fridge
  - {polyline: [[34, 15.5], [40, 15.5], [40, 23.5], [34, 23.5]], texture: [room_wall2, counter, room_wall]}
  - {box: [39.3, 16.5, 39.95, 22.5], texture: [counter], height_m: 0.9}
  - {box: [36.2, 19, 37.6, 21], texture: [desk], height_m: 0.75}
  - {box: [39.2, 22.7, 39.95, 23.45], texture: [machine], height_m: 1.9}
  # office E1 (x 32..38, y 25..32)
  - {polyline: [[34, 27.5], [40, 27.5], [40, 34.5], [34, 34.5]], texture: [room_wall, room_wall2, room_wall]}
  - {box: [38.4, 28.5, 39.2, 30.5], texture: [desk], height_m: 0.75}
  - {box: [38.4, 31.5, 39.2, 33.5], texture: [desk], height_m: 0.75}
  # quiet room (x 6..12, y 42..47)
  - {polyline: [[8, 44.5], [8, 49.5], [14, 49.5], [14, 44.5]], texture: [room_wall, room_wall2, room_wall]}
  - {box: [8.6, 48.3, 11, 49.2], texture: [sofa], height_m: 0.8}
  - {box: [9.2, 46.7, 10.4, 47.5], texture: [desk], height_m: 0.45}
  # office N1 (x 18..24, y 42..48)
  - {polyline: [[20, 44.5], [20, 50.5], [26, 50.5], [26, 44.5]], texture: [room_wall2, room_wall, room_wall]}
  - {box: [21, 49.1, 23, 49.9], texture: [desk], height_m: 0.75}
  - {box: [24, 49.1, 25.6, 49.9], texture: [desk], height_m: 0.75}
  - {box: [25.5, 45, 25.95, 47], texture: [shelf], height_m: 1.8}
  # office W1 (x -8..-2, y 26..34)
  - {polyline: [[0, 28.5], [-6, 28.5], [-6, 36.5], [0, 36.5]], texture: [room_wall, room_wall2, room_wall]}
  - {box: [-5.4, 30.5, -4.6, 32.5], texture: [desk], height_m: 0.75}
  - {box: [-5.4, 33.5, -4.6, 35.5], texture: [desk], height_m: 0.75}
routes:
  # from outside the lobby round three sides of the block to the west corridor (open)
  - {name: three-sides, points: [[17.5, 1.5], [33, 1.5], [33, 43.5], [1, 43.5], [1, 24]]}
  # once round the corridor centre line, starting and ending outside the lobby
  - {name: loop, points: [[17.5, 1.5], [33, 1.5], [33, 43.5], [1, 43.5], [1, 1.5], [17.5, 1.5]]}
  # round the loop, on along its first side, then back the other way: revisits in both walking
  # directions (loop closure); homing from its end is far shorter across the closed loop
  - {name: revisit, points: [[17.5, 1.5], [33, 1.5], [33, 43.5], [1, 43.5], [1, 1.5], [17.5, 1.5],
                             [33, 1.5], [33, 22], [33, 1.5], [25, 1.5]]}
  # turning twice in the west corridor
  - {name: spin, kind: spin, at: [1, 22.5], turns: 2, start_yaw_deg: 90}
places:
  - {name: entrance, at: [17.5, -5]}
  - {name: lobby, at: [17.5, -1.5]}
  - {name: reception, at: [19.3, -1.1]}
  - {name: meeting-room, at: [24.5, -0.8]}
  - {name: office-s1, at: [5, -2.5]}
  - {name: printer, at: [37, 6]}
  - {name: kitchen, at: [36.5, 17.7]}
  - {name: office-e1, at: [36.5, 31]}
  - {name: quiet-room, at: [11, 46]}
  - {name: office-n1, at: [23, 47]}
  - {name: office-w1, at: [-3, 32.5]}
  - {name: corridor-se, at: [33, 1.5]}
  - {name: corridor-ne, at: [33, 43.5]}
  - {name: corridor-nw, at: [1, 43.5]}
  - {name: corridor-sw, at: [1, 1.5]}
