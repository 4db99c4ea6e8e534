# mezzanine: a ~400 m walk through a public building round a courtyard (2-D, one floor height).
#
#   entrance hall A  x 0..20,   y 0..16     glass doors south, opens east into
#   corridor C1      x 20..80,  y 6.8..9.2  (seminar room north, cloakroom south) into
#   gallery hall B   x 80..110, y -4..24    the mezzanine gallery runs along the north side
#                                           (balustrade y = 20, 1.05 m), reached by the stair
#                                           on the east side; the gallery leads north into
#   corridor C2      x 88..90.4, y 24..84   (office west, kitchenette east) into
#   library hall C   x 75..105, y 84..104   shelves and reading tables, out west into
#   corridor C3      x 13.8..75, y 92.8..95.2 (quiet room north) turning south into
#   corridor C4      x 13.8..16.2, y 40..95.2 (office east) into
#   cafeteria D      x 5..25,   y 24..40    where the walk ends.
#
# Route `walk` (about 406 m) never revisits a place. Doors into unbuilt rooms are closed leaves.
name: mezzanine
description: "a long walk: entrance hall, corridors, a gallery hall with a mezzanine, a library and a cafeteria"
ceiling: {height_m: 3.5, texture: [ceiling]}
floor: {texture: [terrazzo]}
lighting:
  ambient: 0.55
  lights:
    - {at: [10, 8], intensity: 0.5, radius_m: 8}
    - {at: [4, 13], intensity: 0.4, radius_m: 6}
    - {at: [16, 3], intensity: 0.4, radius_m: 5}
    - {at: [26, 8], intensity: 0.45, radius_m: 5}
    - {at: [38, 8], intensity: 0.45, radius_m: 5}
    - {at: [50, 8], intensity: 0.45, radius_m: 5}
    - {at: [62, 8], intensity: 0.45, radius_m: 5}
    - {at: [74, 8], intensity: 0.45, radius_m: 5}
    - {at: [38, 13], intensity: 0.45, radius_m: 4}
    - {at: [58.5, 4.5], intensity: 0.35, radius_m: 3}
    - {at: [87, 8], intensity: 0.5, radius_m: 8}
    - {at: [102, 8], intensity: 0.5, radius_m: 8}
    - {at: [95, 22], intensity: 0.45, radius_m: 5}
    - {at: [107, 16], intensity: 0.4, radius_m: 4}
    - {at: [89.2, 30], intensity: 0.45, radius_m: 5}
    - {at: [89.2, 42], intensity: 0.45, radius_m: 5}
    - {at: [89.2, 54], intensity: 0.45, radius_m: 5}
    - {at: [89.2, 66], intensity: 0.45, radius_m: 5}
    - {at: [89.2, 78], intensity: 0.45, radius_m: 5}
    - {at: [85, 43.5], intensity: 0.45, radius_m: 4}
    - {at: [93.5, 63], intensity: 0.45, radius_m: 4}
    - {at: [82, 90], intensity: 0.5, radius_m: 7}
    - {at: [96, 97], intensity: 0.5, radius_m: 7}
    - {at: [69, 94], intensity: 0.45, radius_m: 5}
    - {at: [57, 94], intensity: 0.45, radius_m: 5}
    - {at: [45, 94], intensity: 0.45, radius_m: 5}
    - {at: [33, 94], intensity: 0.45, radius_m: 5}
    - {at: [21, 94], intensity: 0.45, radius_m: 5}
    - {at: [43.5, 98], intensity: 0.4, radius_m: 4}
    - {at: [15, 88], intensity: 0.45, radius_m: 5}
    - {at: [15, 76], intensity: 0.45, radius_m: 5}
    - {at: [15, 64], intensity: 0.45, radius_m: 5}
    - {at: [15, 52], intensity: 0.45, radius_m: 5}
    - {at: [19.5, 63.5], intensity: 0.4, radius_m: 4}
    - {at: [10, 30], intensity: 0.5, radius_m: 7}
    - {at: [20, 34], intensity: 0.5, radius_m: 7}
textures:
  ceiling:          {plain: 204, noise: 2, procedural: grain}
  # floor: a low-contrast aerial crop
  terrazzo:         {photo: aero1.jpg, crop: [0.5, 0.5, 0.3, 0.3], width_m: 3, height_m: 3, contrast: 0.15, procedural: grain}
  # nearly blank walls
  blank:            {plain: 190, noise: 3, procedural: grain}
  blank_warm:       {plain: 174, noise: 3, procedural: grain}
  blank_cool:       {plain: 205, noise: 2, procedural: grain}
  concrete:         {photo: building.jpg, crop: [0.05, 0.55, 0.3, 0.3], width_m: 3, height_m: 3.5, contrast: 0.15, procedural: grain}
  # C2's brick walls
  bricks:           {procedural: bricks, width_m: 2.4, height_m: 1.2}
  # C3's wood panelling
  panel:            {photo: rubberwhale1.png, crop: [0.32, 0.8, 0.33, 0.2], width_m: 1.5, height_m: 3.5, contrast: 0.3, procedural: stripes}
  # cafeteria wall tiles
  tiles:            {procedural: tiles, width_m: 0.6, height_m: 0.6}
  plaster_photo:    {photo: leuvenA.jpg, crop: [0.55, 0, 0.4, 0.3], width_m: 3, height_m: 3.5, contrast: 0.2, procedural: blobs}
  # windows (bright)
  window:           {plain: 232, noise: 1, width_m: 2, height_m: 3.5, procedural: stripes}
  door:             {plain: 74, noise: 4, width_m: 1, height_m: 3.5, procedural: stripes}
  door_grey:        {plain: 114, noise: 3, width_m: 1, height_m: 3.5, procedural: stripes}
  glass:            {plain: 148, noise: 2, width_m: 2, height_m: 3.5, procedural: grain}
  # notice boards
  notice:           {photo: notes.png, width_m: 1.8, height_m: 0.3, procedural: stripes}
  notice_news:      {photo: sudoku.png, crop: [0, 0.5, 1, 0.5], width_m: 1.8, height_m: 0.9, contrast: 0.8, procedural: tiles}
  # posters: 1.5 m panels
  poster_starry:    {photo: starry_night.jpg, crop: [0, 0, 0.5, 1], width_m: 1.5, height_m: 3.5, procedural: blobs}
  poster_butterfly: {photo: butterfly.jpg, crop: [0.2, 0, 0.4, 1], width_m: 1.5, height_m: 3.5, procedural: blobs}
  poster_fruits:    {photo: fruits.jpg, crop: [0.5, 0, 0.5, 1], width_m: 1.5, height_m: 3.5, procedural: blobs}
  poster_baboon:    {photo: baboon.jpg, crop: [0, 0.2, 0.6, 0.8], width_m: 1.5, height_m: 3.5, procedural: blobs}
  poster_messi:     {photo: messi5.jpg, crop: [0.3, 0, 0.4, 1], width_m: 1.5, height_m: 3.5, procedural: blobs}
  poster_fish:      {photo: HappyFish.jpg, crop: [0.2, 0, 0.5, 1], width_m: 1.5, height_m: 3.5, procedural: blobs}
  poster_squirrel:  {photo: squirrel_cls.jpg, crop: [0.2, 0, 0.5, 1], width_m: 1.5, height_m: 3.5, procedural: blobs}
  poster_suzanne:   {photo: Blender_Suzanne1.jpg, crop: [0.2, 0, 0.5, 1], width_m: 1.5, height_m: 3.5, procedural: blobs}
  poster_smarties:  {photo: smarties.png, crop: [0, 0, 0.6, 1], width_m: 1.5, height_m: 3.5, procedural: blobs}
  poster_apple:     {photo: apple.jpg, crop: [0.2, 0, 0.6, 1], width_m: 1.5, height_m: 3.5, procedural: blobs}
  poster_shapes:    {photo: pic4.png, crop: [0.2, 0, 0.5, 1], width_m: 1.5, height_m: 3.5, procedural: blobs}
  poster_blox:      {photo: blox.jpg, crop: [0, 0, 0.6, 1], width_m: 1.5, height_m: 3.5, procedural: blobs}
  # big pieces in the halls
  banner:           {photo: starry_night.jpg, width_m: 6, height_m: 3.5, procedural: blobs}
  mural:            {photo: graf3.png, width_m: 4, height_m: 3.2, procedural: blobs}
  site_map:         {photo: aero3.jpg, width_m: 3, height_m: 2.2, contrast: 0.8, procedural: tiles}
  art:              {photo: aloeL.jpg, crop: [0, 0, 1, 0.6], width_m: 4, height_m: 2.5, procedural: blobs}
  leuven:           {photo: leuvenB.jpg, width_m: 5, height_m: 3.5, procedural: bricks}
  # shelves of books
  books:            {photo: box_in_scene.png, crop: [0.2, 0.05, 0.6, 0.6], width_m: 1.6, height_m: 2.2, procedural: stripes}
  pillar:           {photo: building.jpg, crop: [0.05, 0.55, 0.2, 0.4], width_m: 0.6, height_m: 2, contrast: 0.3, brightness: 0.75, procedural: grain}
  # the gallery's balustrade and stair rail
  balustrade:       {plain: 118, noise: 2, width_m: 2, height_m: 1.05, procedural: stripes}
  desk:             {photo: rubberwhale1.png, crop: [0.32, 0.8, 0.33, 0.2], width_m: 1.2, height_m: 0.75, contrast: 0.6, procedural: grain}
  bench:            {photo: rubberwhale1.png, crop: [0, 0, 0.55, 0.3], width_m: 1.8, height_m: 0.45, contrast: 0.6, procedural: stripes}
  exhibit:          {photo: stuff.jpg, width_m: 2, height_m: 1, procedural: blobs}
  counter:          {photo: stuff.jpg, crop: [0, 0.5, 1, 0.5], width_m: 1.5, height_m: 0.95, contrast: 0.8, procedural: tiles}
  cabinet:          {plain: 150, noise: 3, procedural: stripes}
walls:
  # ==== entrance hall A (x 0..20, y 0..16): glass doors x 2..6, opens east into C1 at y 6.8..9.2
  - {from: [0, 0], to: [2, 0], texture: [blank]}
  - {from: [2, 0], to: [6, 0], texture: [glass], u_offset_m: 0}
  - {from: [6, 0], to: [8, 0], texture: [blank]}
  - {from: [8, 0], to: [9.8, 0], texture: [notice_news], u_offset_m: 0}
  - {from: [9.8, 0], to: [13.5, 0], texture: [blank]}
  - {from: [13.5, 0], to: [18.5, 0], texture: [window], u_offset_m: 0}
  - {from: [18.5, 0], to: [20, 0], texture: [blank]}
  - {from: [20, 0], to: [20, 2.5], texture: [blank_warm]}
  - {from: [20, 2.5], to: [20, 5.5], texture: [site_map], u_offset_m: 0}
  - {from: [20, 5.5], to: [20, 6.8], texture: [blank_warm]}
  - {from: [20, 9.2], to: [20, 11], texture: [blank_warm]}
  - {from: [20, 11], to: [20, 12.5], texture: [poster_starry], u_offset_m: 0}
  - {from: [20, 12.5], to: [20, 16], texture: [blank_warm]}
  - {from: [0, 16], to: [3, 16], texture: [blank]}
  - {from: [3, 16], to: [9, 16], texture: [banner], u_offset_m: 0}
  - {from: [9, 16], to: [12, 16], texture: [concrete]}
  - {from: [12, 16], to: [13, 16], texture: [door], u_offset_m: 0}
  - {from: [13, 16], to: [15.5, 16], texture: [blank]}
  - {from: [15.5, 16], to: [16.5, 16], texture: [door_grey], u_offset_m: 0}
  - {from: [16.5, 16], to: [20, 16], texture: [concrete]}
  - {from: [0, 0], to: [0, 6], texture: [concrete]}
  - {from: [0, 6], to: [0, 11], texture: [window], u_offset_m: 0}
  - {from: [0, 11], to: [0, 16], texture: [blank]}
  # reception desk, pillars, benches
  - {polygon: [[12, 1], [17, 1], [17, 3], [16.3, 3], [16.3, 1.7], [12, 1.7]], texture: [desk], height_m: 1.1}
  - {box: [7.7, 6.2, 8.3, 6.8], texture: [pillar]}
  - {box: [13.7, 9.2, 14.3, 9.8], texture: [pillar]}
  # ==== corridor C1 (y 6.8..9.2, x 20..80): seminar-room door x 35..36 (north), cloakroom x 57..58.2
  - {from: [20, 9.2], to: [23, 9.2], texture: [blank]}
  - {from: [23, 9.2], to: [24.5, 9.2], texture: [poster_butterfly], u_offset_m: 0}
  - {from: [24.5, 9.2], to: [28, 9.2], texture: [concrete]}
  - {from: [28, 9.2], to: [29, 9.2], texture: [door], u_offset_m: 0}
  - {from: [29, 9.2], to: [34, 9.2], texture: [blank]}
  - {from: [34, 9.2], to: [35, 9.2], texture: [blank]}
  - {from: [36, 9.2], to: [42, 9.2], texture: [blank]}
  - {from: [42, 9.2], to: [45, 9.2], texture: [blank]}
  - {from: [45, 9.2], to: [46.5, 9.2], texture: [poster_fruits], u_offset_m: 0}
  - {from: [46.5, 9.2], to: [52, 9.2], texture: [concrete]}
  - {from: [52, 9.2], to: [57, 9.2], texture: [window], u_offset_m: 0}
  - {from: [57, 9.2], to: [64, 9.2], texture: [blank_warm]}
  - {from: [64, 9.2], to: [65, 9.2], texture: [door_grey], u_offset_m: 0}
  - {from: [65, 9.2], to: [70, 9.2], texture: [blank]}
  - {from: [70, 9.2], to: [71.8, 9.2], texture: [notice_news], u_offset_m: 0}
  - {from: [71.8, 9.2], to: [80, 9.2], texture: [concrete]}
  - {from: [20, 6.8], to: [23, 6.8], texture: [concrete]}
  - {from: [23, 6.8], to: [28, 6.8], texture: [window], u_offset_m: 0}
  - {from: [28, 6.8], to: [31.5, 6.8], texture: [blank]}
  - {from: [31.5, 6.8], to: [32.5, 6.8], texture: [door], u_offset_m: 0}
  - {from: [32.5, 6.8], to: [38, 6.8], texture: [concrete]}
  - {from: [38, 6.8], to: [39.5, 6.8], texture: [poster_baboon], u_offset_m: 0}
  - {from: [39.5, 6.8], to: [44, 6.8], texture: [blank]}
  - {from: [44, 6.8], to: [49, 6.8], texture: [window], u_offset_m: 0}
  - {from: [49, 6.8], to: [56, 6.8], texture: [concrete]}
  - {from: [56, 6.8], to: [57, 6.8], texture: [blank]}
  - {from: [58.2, 6.8], to: [61, 6.8], texture: [blank]}
  - {from: [61, 6.8], to: [64, 6.8], texture: [blank]}
  - {from: [64, 6.8], to: [65.8, 6.8], texture: [notice], u_offset_m: 0}
  - {from: [65.8, 6.8], to: [72, 6.8], texture: [concrete]}
  - {from: [72, 6.8], to: [73, 6.8], texture: [door], u_offset_m: 0}
  - {from: [73, 6.8], to: [80, 6.8], texture: [blank]}
  # seminar room (x 34..42, y 9.2..16)
  - {polyline: [[34, 9.2], [34, 16], [42, 16], [42, 9.2]], texture: [plaster_photo, window, blank]}
  - {box: [36.5, 12.5, 40.5, 13.7], texture: [desk], height_m: 0.75}
  # cloakroom (x 56..61, y 2..6.8)
  - {polyline: [[56, 6.8], [56, 2], [61, 2], [61, 6.8]], texture: [blank_warm, blank, blank_warm]}
  - {box: [56.5, 2.4, 60.5, 3], texture: [cabinet], height_m: 1.7}
  # ==== gallery hall B (x 80..110, y -4..24): C1 enters west at y 6.8..9.2, C2 leaves north x 88..90.4
  - {from: [80, -4], to: [80, 0], texture: [blank]}
  - {from: [80, 0], to: [80, 1.5], texture: [poster_suzanne], u_offset_m: 0}
  - {from: [80, 1.5], to: [80, 6.8], texture: [blank]}
  - {from: [80, 9.2], to: [80, 12], texture: [blank]}
  - {from: [80, 12], to: [80, 17], texture: [leuven], u_offset_m: 0}
  - {from: [80, 17], to: [80, 21], texture: [blank]}
  - {from: [80, 21], to: [80, 22.8], texture: [notice], u_offset_m: 0}
  - {from: [80, 22.8], to: [80, 24], texture: [blank]}
  - {from: [80, -4], to: [83, -4], texture: [concrete]}
  - {from: [83, -4], to: [91, -4], texture: [window], u_offset_m: 0}
  - {from: [91, -4], to: [96, -4], texture: [concrete]}
  - {from: [96, -4], to: [104, -4], texture: [window], u_offset_m: 0}
  - {from: [104, -4], to: [110, -4], texture: [concrete]}
  - {from: [110, -4], to: [110, 1], texture: [blank_cool]}
  - {from: [110, 1], to: [110, 5], texture: [mural], u_offset_m: 0}
  - {from: [110, 5], to: [110, 8], texture: [blank]}
  - {from: [110, 8], to: [110, 9.5], texture: [door_grey], u_offset_m: 0}
  - {from: [110, 9.5], to: [110, 24], texture: [blank_cool]}
  - {from: [80, 24], to: [82.5, 24], texture: [blank]}
  - {from: [82.5, 24], to: [83.7, 24], texture: [art], u_offset_m: 0}
  - {from: [83.7, 24], to: [88, 24], texture: [blank]}
  - {from: [90.4, 24], to: [93, 24], texture: [blank]}
  - {from: [93, 24], to: [94.5, 24], texture: [poster_smarties], u_offset_m: 0}
  - {from: [94.5, 24], to: [97, 24], texture: [blank_warm]}
  - {from: [97, 24], to: [103, 24], texture: [banner], u_offset_m: 0}
  - {from: [103, 24], to: [110, 24], texture: [blank]}
  # the mezzanine gallery: balustrade along y = 20, down the stair rail x = 105 (the stair is the
  # strip x 105..110, y 12..20)
  - {polyline: [[80, 20], [105, 20], [105, 12]], texture: [balustrade], height_m: 1.05}
  - {box: [87.7, 1.7, 88.3, 2.3], texture: [pillar]}
  - {box: [99.7, 1.7, 100.3, 2.3], texture: [pillar]}
  - {box: [87.7, 13.7, 88.3, 14.3], texture: [pillar]}
  - {box: [99.7, 13.7, 100.3, 14.3], texture: [pillar]}
  - {box: [91, 0.5, 97, 2], texture: [exhibit], height_m: 1}
  - {box: [91, 13.5, 97, 15], texture: [exhibit], height_m: 1}
  # ==== corridor C2 (x 88..90.4, y 24..84): office door y 41..42 (west), kitchenette y 61..62.2 (east)
  - {from: [88, 24], to: [88, 28], texture: [bricks]}
  - {from: [88, 28], to: [88, 29.5], texture: [poster_shapes], u_offset_m: 0}
  - {from: [88, 29.5], to: [88, 34], texture: [bricks]}
  - {from: [88, 34], to: [88, 35], texture: [door], u_offset_m: 0}
  - {from: [88, 35], to: [88, 40], texture: [bricks]}
  - {from: [88, 40], to: [88, 41], texture: [bricks]}
  - {from: [88, 42], to: [88, 47], texture: [bricks]}
  - {from: [88, 47], to: [88, 52], texture: [bricks]}
  - {from: [88, 52], to: [88, 53.5], texture: [poster_blox], u_offset_m: 0}
  - {from: [88, 53.5], to: [88, 62], texture: [blank]}
  - {from: [88, 62], to: [88, 63], texture: [door_grey], u_offset_m: 0}
  - {from: [88, 63], to: [88, 72], texture: [bricks]}
  - {from: [88, 72], to: [88, 73.8], texture: [notice], u_offset_m: 0}
  - {from: [88, 73.8], to: [88, 84], texture: [blank]}
  - {from: [90.4, 24], to: [90.4, 30], texture: [bricks]}
  - {from: [90.4, 30], to: [90.4, 34], texture: [window], u_offset_m: 0}
  - {from: [90.4, 34], to: [90.4, 40], texture: [blank_warm]}
  - {from: [90.4, 40], to: [90.4, 41], texture: [door], u_offset_m: 0}
  - {from: [90.4, 41], to: [90.4, 50], texture: [bricks]}
  - {from: [90.4, 50], to: [90.4, 51.8], texture: [notice_news], u_offset_m: 0}
  - {from: [90.4, 51.8], to: [90.4, 60], texture: [blank_warm]}
  - {from: [90.4, 60], to: [90.4, 61], texture: [bricks]}
  - {from: [90.4, 62.2], to: [90.4, 66], texture: [bricks]}
  - {from: [90.4, 66], to: [90.4, 72], texture: [bricks]}
  - {from: [90.4, 72], to: [90.4, 73.5], texture: [poster_starry], u_offset_m: 0}
  - {from: [90.4, 73.5], to: [90.4, 79], texture: [bricks]}
  - {from: [90.4, 79], to: [90.4, 80], texture: [door], u_offset_m: 0}
  - {from: [90.4, 80], to: [90.4, 84], texture: [bricks]}
  # office (x 82..88, y 40..47)
  - {polyline: [[88, 40], [82, 40], [82, 47], [88, 47]], texture: [blank, window, plaster_photo]}
  - {box: [82.5, 42.5, 83.3, 44.5], texture: [desk], height_m: 0.75}
  # kitchenette (x 90.4..96, y 60..66)
  - {polyline: [[90.4, 60], [96, 60], [96, 66], [90.4, 66]], texture: [tiles, counter, tiles]}
  - {box: [95.3, 60.5, 95.95, 65.5], texture: [counter], height_m: 0.95}
  - {box: [92.3, 62.5, 93.5, 63.7], texture: [desk], height_m: 0.75}
  # ==== library hall C (x 75..105, y 84..104): C2 enters south at x 88..90.4, C3 leaves west y 92.8..95.2
  - {from: [75, 84], to: [78, 84], texture: [panel]}
  - {from: [78, 84], to: [79.8, 84], texture: [notice], u_offset_m: 0}
  - {from: [79.8, 84], to: [88, 84], texture: [panel]}
  - {from: [90.4, 84], to: [95, 84], texture: [panel]}
  - {from: [95, 84], to: [96, 84], texture: [door], u_offset_m: 0}
  - {from: [96, 84], to: [105, 84], texture: [panel]}
  - {from: [105, 84], to: [105, 88], texture: [blank_cool]}
  - {from: [105, 88], to: [105, 100], texture: [window], u_offset_m: 0}
  - {from: [105, 100], to: [105, 104], texture: [blank_cool]}
  - {from: [75, 104], to: [98, 104], texture: [blank]}
  - {from: [98, 104], to: [99.5, 104], texture: [poster_fish], u_offset_m: 0}
  - {from: [99.5, 104], to: [105, 104], texture: [blank]}
  - {from: [75, 84], to: [75, 87], texture: [panel]}
  - {from: [75, 87], to: [75, 88.5], texture: [poster_squirrel], u_offset_m: 0}
  - {from: [75, 88.5], to: [75, 92.8], texture: [panel]}
  - {from: [75, 95.2], to: [75, 98], texture: [panel]}
  - {from: [75, 98], to: [75, 99.2], texture: [art], u_offset_m: 0}
  - {from: [75, 99.2], to: [75, 104], texture: [panel]}
  # shelves (2.2 m), a wall shelf, reading tables
  - {box: [99.5, 86.5, 104.4, 87.1], texture: [books], height_m: 2.2}
  - {box: [99.5, 90.5, 104.4, 91.1], texture: [books], height_m: 2.2}
  - {box: [99.5, 94.5, 104.4, 95.1], texture: [books], height_m: 2.2}
  - {box: [99.5, 98.5, 104.4, 99.1], texture: [books], height_m: 2.2}
  - {box: [76, 102.9, 95, 103.5], texture: [books], height_m: 2.2}
  - {box: [84, 91, 94, 92.2], texture: [desk], height_m: 0.75}
  - {box: [84, 95.5, 94, 96.7], texture: [desk], height_m: 0.75}
  # ==== corridor C3 (y 92.8..95.2, x 13.8..75): quiet-room door x 41..42 (north)
  - {from: [13.8, 95.2], to: [20, 95.2], texture: [panel]}
  - {from: [20, 95.2], to: [21.5, 95.2], texture: [poster_suzanne], u_offset_m: 0}
  - {from: [21.5, 95.2], to: [27, 95.2], texture: [blank]}
  - {from: [27, 95.2], to: [31, 95.2], texture: [window], u_offset_m: 0}
  - {from: [31, 95.2], to: [35, 95.2], texture: [panel]}
  - {from: [35, 95.2], to: [36.8, 95.2], texture: [notice_news], u_offset_m: 0}
  - {from: [36.8, 95.2], to: [40, 95.2], texture: [blank]}
  - {from: [40, 95.2], to: [41, 95.2], texture: [panel]}
  - {from: [42, 95.2], to: [47, 95.2], texture: [panel]}
  - {from: [47, 95.2], to: [52, 95.2], texture: [panel]}
  - {from: [52, 95.2], to: [53.5, 95.2], texture: [poster_apple], u_offset_m: 0}
  - {from: [53.5, 95.2], to: [60, 95.2], texture: [blank]}
  - {from: [60, 95.2], to: [61, 95.2], texture: [door], u_offset_m: 0}
  - {from: [61, 95.2], to: [68, 95.2], texture: [panel]}
  - {from: [68, 95.2], to: [69.5, 95.2], texture: [poster_smarties], u_offset_m: 0}
  - {from: [69.5, 95.2], to: [75, 95.2], texture: [blank]}
  - {from: [16.2, 92.8], to: [20, 92.8], texture: [panel]}
  - {from: [20, 92.8], to: [25, 92.8], texture: [window], u_offset_m: 0}
  - {from: [25, 92.8], to: [32, 92.8], texture: [blank]}
  - {from: [32, 92.8], to: [33.5, 92.8], texture: [poster_messi], u_offset_m: 0}
  - {from: [33.5, 92.8], to: [37, 92.8], texture: [blank_warm]}
  - {from: [37, 92.8], to: [38, 92.8], texture: [door], u_offset_m: 0}
  - {from: [38, 92.8], to: [38.5, 92.8], texture: [panel]}
  - {from: [38.5, 92.8], to: [39.5, 92.8], texture: [door], u_offset_m: 0}
  - {from: [39.5, 92.8], to: [50, 92.8], texture: [blank]}
  - {from: [50, 92.8], to: [55, 92.8], texture: [window], u_offset_m: 0}
  - {from: [55, 92.8], to: [63, 92.8], texture: [blank_warm]}
  - {from: [63, 92.8], to: [64.5, 92.8], texture: [poster_butterfly], u_offset_m: 0}
  - {from: [64.5, 92.8], to: [75, 92.8], texture: [panel]}
  # quiet room (x 40..47, y 95.2..101)
  - {polyline: [[40, 95.2], [40, 101], [47, 101], [47, 95.2]], texture: [plaster_photo, window, blank_warm]}
  - {box: [43.5, 99.8, 46.5, 100.7], texture: [bench], height_m: 0.45}
  - {box: [40.1, 97, 40.7, 99], texture: [books], height_m: 2.2}
  # ==== corridor C4 (x 13.8..16.2, y 40..95.2): office door y 61..62 (east)
  - {from: [13.8, 40], to: [13.8, 45], texture: [blank]}
  - {from: [13.8, 45], to: [13.8, 46.5], texture: [poster_blox], u_offset_m: 0}
  - {from: [13.8, 46.5], to: [13.8, 55], texture: [concrete]}
  - {from: [13.8, 55], to: [13.8, 61], texture: [window], u_offset_m: 0}
  - {from: [13.8, 61], to: [13.8, 66], texture: [blank_warm]}
  - {from: [13.8, 66], to: [13.8, 67], texture: [door_grey], u_offset_m: 0}
  - {from: [13.8, 67], to: [13.8, 76], texture: [blank]}
  - {from: [13.8, 76], to: [13.8, 77.8], texture: [notice], u_offset_m: 0}
  - {from: [13.8, 77.8], to: [13.8, 85], texture: [concrete]}
  - {from: [13.8, 85], to: [13.8, 86], texture: [door], u_offset_m: 0}
  - {from: [13.8, 86], to: [13.8, 95.2], texture: [blank_warm]}
  - {from: [16.2, 40], to: [16.2, 44], texture: [concrete]}
  - {from: [16.2, 44], to: [16.2, 45.8], texture: [notice_news], u_offset_m: 0}
  - {from: [16.2, 45.8], to: [16.2, 52], texture: [blank]}
  - {from: [16.2, 52], to: [16.2, 53.5], texture: [poster_baboon], u_offset_m: 0}
  - {from: [16.2, 53.5], to: [16.2, 60], texture: [concrete]}
  - {from: [16.2, 60], to: [16.2, 61], texture: [blank]}
  - {from: [16.2, 62], to: [16.2, 67], texture: [blank]}
  - {from: [16.2, 67], to: [16.2, 71], texture: [blank]}
  - {from: [16.2, 71], to: [16.2, 72], texture: [door], u_offset_m: 0}
  - {from: [16.2, 72], to: [16.2, 78], texture: [concrete]}
  - {from: [16.2, 78], to: [16.2, 82], texture: [window], u_offset_m: 0}
  - {from: [16.2, 82], to: [16.2, 87], texture: [blank]}
  - {from: [16.2, 87], to: [16.2, 88.5], texture: [poster_fish], u_offset_m: 0}
  - {from: [16.2, 88.5], to: [16.2, 92.8], texture: [concrete]}
  # office (x 16.2..23, y 60..67)
  - {polyline: [[16.2, 60], [23, 60], [23, 67], [16.2, 67]], texture: [blank_warm, window, plaster_photo]}
  - {box: [21.8, 61, 22.6, 63], texture: [desk], height_m: 0.75}
  - {box: [21.8, 64, 22.6, 66], texture: [desk], height_m: 0.75}
  # ==== cafeteria D (x 5..25, y 24..40): C4 enters north at x 13.8..16.2
  - {from: [5, 40], to: [8, 40], texture: [tiles]}
  - {from: [8, 40], to: [9.5, 40], texture: [poster_squirrel], u_offset_m: 0}
  - {from: [9.5, 40], to: [13.8, 40], texture: [tiles]}
  - {from: [16.2, 40], to: [19, 40], texture: [tiles]}
  - {from: [19, 40], to: [20.8, 40], texture: [notice], u_offset_m: 0}
  - {from: [20.8, 40], to: [25, 40], texture: [tiles]}
  - {from: [25, 24], to: [25, 27], texture: [blank]}
  - {from: [25, 27], to: [25, 35], texture: [window], u_offset_m: 0}
  - {from: [25, 35], to: [25, 40], texture: [blank]}
  - {from: [5, 24], to: [6, 24], texture: [tiles]}
  - {from: [6, 24], to: [7, 24], texture: [door_grey], u_offset_m: 0}
  - {from: [7, 24], to: [25, 24], texture: [tiles]}
  - {from: [5, 24], to: [5, 28], texture: [blank_warm]}
  - {from: [5, 28], to: [5, 32], texture: [mural], u_offset_m: 0}
  - {from: [5, 32], to: [5, 40], texture: [blank_warm]}
  # serving counter, tables
  - {box: [8, 24.05, 22, 24.7], texture: [counter], height_m: 0.95}
  - {box: [8.9, 35.9, 10.1, 37.1], texture: [desk], height_m: 0.75}
  - {box: [9.4, 30.4, 10.6, 31.6], texture: [desk], height_m: 0.75}
  - {box: [18.9, 35.9, 20.1, 37.1], texture: [desk], height_m: 0.75}
routes:
  # entrance hall, C1, across hall B, up the stair, along the gallery, C2, library, C3, C4, cafeteria
  - name: walk
    points: [
      [4, 1.5], [4, 12], [10, 13], [16, 12], [17, 8], [100, 8],
      [107, 12], [107, 22], [89.2, 22], [89.2, 89], [97, 89], [97, 99],
      [81, 99], [81, 94], [15, 94], [15, 35], [21, 32], [21, 27],
      [9, 27], [8, 33]]
  # turning twice on the gallery, looking over the hall
  - {name: spin, kind: spin, at: [95, 22], turns: 2, start_yaw_deg: 180}
places:
  - {name: entrance, at: [4, 1.5]}
  - {name: entrance-hall, at: [10, 8]}
  - {name: reception, at: [14.5, 3.6]}
  - {name: seminar-room, at: [38, 11.5]}
  - {name: corridor-east, at: [50, 8]}
  - {name: cloakroom, at: [58.5, 4.5]}
  - {name: gallery-hall, at: [94, 8]}
  - {name: stair, at: [107, 16]}
  - {name: gallery, at: [95, 22]}
  - {name: north-corridor, at: [89.2, 55]}
  - {name: office-north, at: [85, 44]}
  - {name: kitchenette, at: [92.5, 61.5]}
  - {name: library, at: [97, 94]}
  - {name: reading-tables, at: [89, 93.85]}
  - {name: west-corridor, at: [45, 94]}
  - {name: quiet-room, at: [43.5, 97.5]}
  - {name: south-corridor, at: [15, 70]}
  - {name: office-south, at: [19, 63.5]}
  - {name: cafeteria, at: [15, 28.5]}
  - {name: cafeteria-corner, at: [8, 33]}
