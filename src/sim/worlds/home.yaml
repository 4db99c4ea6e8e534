# home: a furnished flat, about 11 x 9.6 m.
#
#   y 5.6..9.6   bedroom (x 0..4.8) | bathroom (x 4.8..7.6) | study (x 7.6..11)
#   y 4.2..5.6   hall, front door at the east end (x = 11)
#   y 0..4.2     living room (x 0..6) | kitchen (x 6..11), a door between them
#
# Interior doors are 0.9 m gaps; the front door is a closed (dark) leaf. Furniture is low boxes
# (sofa 0.8 m, tables 0.75 m, bed 0.5 m, counter 0.9 m, wardrobe and shelves 2 m).
# Routes keep >= 0.35 m from every wall (checked).
name: home
description: "a furnished flat: living room, kitchen, bedroom, bathroom, study off a hall"
ceiling: {height_m: 2.6, texture: [ceiling]}
floor: {texture: [parquet]}
lighting:
  ambient: 0.55
  lights:
    - {at: [3, 2.2], intensity: 0.5, radius_m: 4}
    - {at: [8.5, 2], intensity: 0.5, radius_m: 4}
    - {at: [6, 4.9], intensity: 0.4, radius_m: 3}
    - {at: [2.4, 7.6], intensity: 0.45, radius_m: 3.5}
    - {at: [6.2, 7.6], intensity: 0.4, radius_m: 3}
    - {at: [9.3, 7.6], intensity: 0.45, radius_m: 3.5}
textures:
  ceiling:       {plain: 200, noise: 2, procedural: grain}
  # floor: a low-contrast crop of the cardboard/wood strip
  parquet:       {photo: rubberwhale1.png, crop: [0.32, 0.8, 0.33, 0.2], width_m: 1.2, height_m: 0.6, contrast: 0.2, brightness: 0.75, procedural: grain}
  # nearly blank walls
  plaster:       {plain: 192, noise: 3, procedural: grain}
  plaster_warm:  {plain: 176, noise: 4, procedural: grain}
  hall_wall:     {photo: box_in_scene.png, crop: [0.8, 0, 0.2, 0.55], width_m: 1.6, height_m: 2.6, contrast: 0.15, procedural: grain}
  # living-room feature wall
  wallpaper:     {photo: fruits.jpg, crop: [0.1, 0.1, 0.35, 0.35], width_m: 0.9, height_m: 0.9, contrast: 0.35, procedural: blobs}
  # a big print over the sofa
  painting:      {photo: starry_night.jpg, width_m: 2.2, height_m: 2.6, procedural: blobs}
  bedroom_wall:  {photo: leuvenA.jpg, crop: [0.5, 0, 0.5, 0.35], width_m: 2.5, height_m: 2.6, contrast: 0.2, procedural: blobs}
  kitchen_tiles: {photo: sudoku.png, crop: [0.1, 0.1, 0.4, 0.4], width_m: 1, height_m: 1, contrast: 0.45, procedural: tiles}
  bath_tiles:    {procedural: tiles, width_m: 0.6, height_m: 0.6}
  study_wall:    {photo: graf1.png, crop: [0, 0, 0.45, 0.6], width_m: 2.4, height_m: 2.6, contrast: 0.6, procedural: blobs}
  front_door:    {plain: 80, noise: 5, width_m: 0.9, height_m: 2.6, procedural: stripes}
  # knitted orange fabric
  sofa:          {photo: rubberwhale1.png, crop: [0.63, 0, 0.32, 0.6], width_m: 1, height_m: 0.8, procedural: grain}
  # striped cloth
  bedspread:     {photo: rubberwhale1.png, crop: [0, 0.4, 0.45, 0.35], width_m: 1.2, height_m: 0.5, procedural: stripes}
  wood:          {photo: rubberwhale1.png, crop: [0, 0, 0.55, 0.3], width_m: 1.2, height_m: 0.8, contrast: 0.7, brightness: 0.8, procedural: stripes}
  # shelf of books
  books:         {photo: box_in_scene.png, crop: [0.2, 0.05, 0.6, 0.6], width_m: 1.6, height_m: 2, procedural: stripes}
  # fridge, cupboard fronts
  appliance:     {plain: 225, noise: 2, procedural: grain}
  counter:       {photo: stuff.jpg, crop: [0, 0.5, 1, 0.5], width_m: 1.5, height_m: 0.9, contrast: 0.8, procedural: tiles}
  porcelain:     {plain: 238, noise: 2, procedural: grain}
walls:
  # outer walls (front door leaf in the east wall at y 4.45..5.35)
  - {polyline: [[11, 5.35], [11, 9.6], [7.6, 9.6]], texture: [study_wall, study_wall]}
  - {from: [7.6, 9.6], to: [4.8, 9.6], texture: [bath_tiles]}
  - {polyline: [[4.8, 9.6], [0, 9.6], [0, 5.6]], texture: [bedroom_wall, plaster]}
  - {polyline: [[0, 5.6], [0, 4.2]], texture: [hall_wall]}
  - {polyline: [[0, 4.2], [0, 0], [6, 0]], texture: [painting, plaster_warm]}
  - {polyline: [[6, 0], [11, 0], [11, 4.2]], texture: [kitchen_tiles, plaster]}
  - {from: [11, 4.2], to: [11, 4.45], texture: [hall_wall]}
  - {from: [11, 4.45], to: [11, 5.35], texture: [front_door], u_offset_m: 0}
  - {from: [11, 5.35], to: [11, 5.6], texture: [hall_wall]}
  # south side of the hall: living-room door x 4.0..4.9, kitchen door x 8.6..9.5
  - {from: [0, 4.2], to: [4, 4.2], texture: [hall_wall]}
  - {from: [4.9, 4.2], to: [8.6, 4.2], texture: [hall_wall]}
  - {from: [9.5, 4.2], to: [11, 4.2], texture: [hall_wall]}
  # north side of the hall: bedroom door x 2.0..2.9, bathroom 5.6..6.5, study 8.8..9.7
  - {from: [0, 5.6], to: [2, 5.6], texture: [hall_wall]}
  - {from: [2.9, 5.6], to: [5.6, 5.6], texture: [hall_wall]}
  - {from: [6.5, 5.6], to: [8.8, 5.6], texture: [hall_wall]}
  - {from: [9.7, 5.6], to: [11, 5.6], texture: [hall_wall]}
  # living room | kitchen wall, door at y 1.0..1.9
  - {from: [6, 0], to: [6, 1], texture: [wallpaper]}
  - {from: [6, 1.9], to: [6, 4.2], texture: [wallpaper]}
  # bedroom | bathroom | study
  - {from: [4.8, 5.6], to: [4.8, 9.6], texture: [bedroom_wall]}
  - {from: [7.6, 5.6], to: [7.6, 9.6], texture: [plaster_warm]}
  # living room furniture
  - {box: [0.15, 0.9, 1.05, 3.1], texture: [sofa], height_m: 0.8}  # sofa along the west wall
  - {box: [1.6, 1.5, 2.4, 2.5], texture: [wood], height_m: 0.45}  # coffee table
  - {box: [2.8, 0.05, 4.4, 0.45], texture: [books], height_m: 2}  # bookshelf
  - {box: [5.55, 2.3, 5.95, 3.8], texture: [wood], height_m: 0.55}  # TV bench
  - {polygon: [[0.2, 3.4], [1, 3.35], [1.1, 4.1], [0.25, 4.15]], texture: [sofa], height_m: 0.8}  # armchair
  # kitchen: L-shaped counter, fridge, dining table
  - {polygon: [[6.6, 0.05], [10.95, 0.05], [10.95, 3], [10.35, 3], [10.35, 0.65], [6.6, 0.65]], texture: [counter], height_m: 0.9}  # L-shaped counter
  - {box: [6.05, 3.45, 6.75, 4.15], texture: [appliance], height_m: 1.9}  # fridge
  - {box: [7.3, 2.1, 8.6, 3], texture: [wood], height_m: 0.75}  # dining table
  # bedroom: bed, nightstand, wardrobe
  - {box: [0.6, 7.4, 2.2, 9.55], texture: [bedspread], height_m: 0.5}  # double bed
  - {box: [2.25, 9.05, 2.7, 9.5], texture: [wood], height_m: 0.55}  # nightstand
  - {box: [3, 9, 4.75, 9.55], texture: [wood], height_m: 2}  # wardrobe
  # bathroom: bath, toilet, washbasin
  - {box: [4.85, 8.85, 6.6, 9.55], texture: [porcelain], height_m: 0.55}  # bath
  - {box: [4.85, 7.2, 5.45, 7.9], texture: [porcelain], height_m: 0.45}  # toilet
  - {box: [7, 6.8, 7.55, 7.8], texture: [porcelain], height_m: 0.85}  # washbasin
  # study: desk, bookcase; hall: shoe cabinet
  - {box: [9, 8.9, 10.9, 9.55], texture: [wood], height_m: 0.75}  # desk
  - {box: [10.55, 6.4, 10.95, 8.4], texture: [books], height_m: 2}  # bookcase
  - {box: [0.05, 4.3, 0.45, 5.5], texture: [wood], height_m: 1}  # shoe cabinet
routes:
  # from the front door through kitchen, living room and bedroom to the bathroom (an open route:
  # homing and replay then have somewhere to go)
  - name: tour
    points: [
      [10.5, 4.9], [9.05, 4.9], [9.05, 3.4], [9.6, 2.7], [9.6, 1.45], [6, 1.45],
      [5, 1.45], [3.1, 1.2], [3.1, 3.2], [4.45, 3.5], [4.45, 4.9], [2.45, 4.9],
      [2.45, 6.4], [3.6, 7.5], [2.75, 8.3], [2.45, 6.4], [2.45, 4.9], [6.05, 4.9],
      [6.05, 6.5], [6.15, 7.6]]
  # the same tour back to the front door: it ends where it began
  - name: tour-closed
    points: [
      [10.5, 4.9], [9.05, 4.9], [9.05, 3.4], [9.6, 2.7], [9.6, 1.45], [6, 1.45],
      [5, 1.45], [3.1, 1.2], [3.1, 3.2], [4.45, 3.5], [4.45, 4.9], [2.45, 4.9],
      [2.45, 6.4], [3.6, 7.5], [2.75, 8.3], [2.45, 6.4], [2.45, 4.9], [6.05, 4.9],
      [6.05, 6.5], [6.15, 7.6], [6.05, 6.5], [6.05, 4.9], [10.5, 4.9]]
  # turning twice on the spot in the living room
  - {name: spin, kind: spin, at: [3.4, 2.4], turns: 2, start_yaw_deg: 0}
places:
  - {name: front-door, at: [10.5, 4.9]}
  - {name: hall, at: [7.5, 4.9]}
  - {name: kitchen, at: [9.4, 2]}
  - {name: dining-table, at: [8, 3.5]}
  - {name: living-room, at: [3.4, 2.4]}
  - {name: sofa, at: [1.5, 3.4]}
  - {name: bedroom, at: [3.7, 7.4]}
  - {name: bathroom, at: [6.2, 7.6]}
  - {name: study, at: [9, 7.6]}
