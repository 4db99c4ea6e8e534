# atrium: an open hall x 0..30, y 0..24, ceiling 8 m. Walls are mostly plain; the few textured
# patches are a banner (north), a mural (east), an information board and glass doors (south), lift
# doors and a short side corridor (west). Eight 0.6 m pillars in two rows (y = 8, 16), benches, a
# planter in the middle and a reception desk. Route `crossing` wanders between the pillars.
name: atrium
description: "a large open hall with two rows of pillars, benches and sparse wall texture"
ceiling: {height_m: 8, texture: [ceiling]}
floor: {texture: [stone]}
lighting:
  ambient: 0.6
  lights:
    - {at: [8, 6], intensity: 0.5, radius_m: 8}
    - {at: [22, 6], intensity: 0.5, radius_m: 8}
    - {at: [8, 18], intensity: 0.5, radius_m: 8}
    - {at: [22, 18], intensity: 0.5, radius_m: 8}
    - {at: [15, 12], intensity: 0.4, radius_m: 6}
    - {at: [-3, 11.2], intensity: 0.35, radius_m: 3}
textures:
  ceiling:       {plain: 212, noise: 2, procedural: grain}
  # floor: a low-contrast pavement crop
  stone:         {photo: leuvenB.jpg, crop: [0, 0.8, 0.5, 0.2], width_m: 4, height_m: 2, contrast: 0.15, procedural: tiles}
  # nearly blank walls
  plain:         {plain: 196, noise: 2, procedural: grain}
  plain_dark:    {plain: 178, noise: 3, procedural: grain}
  plain_lowc:    {photo: building.jpg, crop: [0, 0.6, 0.4, 0.4], width_m: 6, height_m: 8, contrast: 0.12, procedural: grain}
  # the few textured patches
  banner:        {photo: starry_night.jpg, width_m: 6, height_m: 5, procedural: blobs}
  mural:         {photo: graf1.png, width_m: 4, height_m: 3.2, procedural: blobs}
  info_board:    {photo: sudoku.png, width_m: 2, height_m: 2, contrast: 0.8, procedural: tiles}
  glass:         {plain: 150, noise: 2, width_m: 2, height_m: 8, procedural: grain}
  lift:          {plain: 120, noise: 2, width_m: 1.2, height_m: 8, procedural: stripes}
  door:          {plain: 80, noise: 4, width_m: 1.2, height_m: 8, procedural: stripes}
  corridor_wall: {photo: leuvenA.jpg, crop: [0.55, 0, 0.4, 0.3], width_m: 3, height_m: 8, contrast: 0.2, procedural: bricks}
  # pillars: a concrete crop, darkened
  pillar:        {photo: building.jpg, crop: [0.05, 0.55, 0.2, 0.4], width_m: 0.6, height_m: 2, contrast: 0.3, brightness: 0.75, procedural: grain}
  bench:         {photo: rubberwhale1.png, crop: [0, 0, 0.55, 0.3], width_m: 1.8, height_m: 0.45, contrast: 0.6, procedural: stripes}
  planter:       {photo: aloeL.jpg, crop: [0.2, 0.2, 0.6, 0.6], width_m: 2, height_m: 1, procedural: blobs}
  desk:          {photo: stuff.jpg, crop: [0, 0.5, 1, 0.5], width_m: 2, height_m: 1.1, contrast: 0.5, procedural: tiles}
walls:
  # outer walls: south with glass entrance doors x 14..16 and an information board
  - {from: [0, 0], to: [5, 0], texture: [plain]}
  - {from: [5, 0], to: [7, 0], texture: [info_board], u_offset_m: 0}
  - {from: [7, 0], to: [14, 0], texture: [plain]}
  - {from: [14, 0], to: [16, 0], texture: [glass], u_offset_m: 0}
  - {from: [16, 0], to: [30, 0], texture: [plain_lowc]}
  # east: mural y 9..13
  - {from: [30, 0], to: [30, 9], texture: [plain]}
  - {from: [30, 9], to: [30, 13], texture: [mural], u_offset_m: 0}
  - {from: [30, 13], to: [30, 24], texture: [plain_dark]}
  # north: banner x 12..18
  - {from: [30, 24], to: [18, 24], texture: [plain]}
  - {from: [18, 24], to: [12, 24], texture: [banner], u_offset_m: 0}
  - {from: [12, 24], to: [0, 24], texture: [plain_lowc]}
  # west: lift doors at y 17..18.2 and 19..20.2, side corridor y 10..12.4 ending in a door
  - {from: [0, 24], to: [0, 20.2], texture: [plain]}
  - {from: [0, 20.2], to: [0, 19], texture: [lift], u_offset_m: 0}
  - {from: [0, 19], to: [0, 18.2], texture: [plain]}
  - {from: [0, 18.2], to: [0, 17], texture: [lift], u_offset_m: 0}
  - {from: [0, 17], to: [0, 12.4], texture: [plain_dark]}
  - {polyline: [[0, 12.4], [-6, 12.4]], texture: [corridor_wall]}
  - {from: [-6, 12.4], to: [-6, 10], texture: [door], u_offset_m: 0}
  - {polyline: [[-6, 10], [0, 10]], texture: [corridor_wall]}
  - {from: [0, 10], to: [0, 0], texture: [plain]}
  # pillars, full height
  - {box: [5.7, 7.7, 6.3, 8.3], texture: [pillar]}
  - {box: [11.7, 7.7, 12.3, 8.3], texture: [pillar]}
  - {box: [17.7, 7.7, 18.3, 8.3], texture: [pillar]}
  - {box: [23.7, 7.7, 24.3, 8.3], texture: [pillar]}
  - {box: [5.7, 15.7, 6.3, 16.3], texture: [pillar]}
  - {box: [11.7, 15.7, 12.3, 16.3], texture: [pillar]}
  - {box: [17.7, 15.7, 18.3, 16.3], texture: [pillar]}
  - {box: [23.7, 15.7, 24.3, 16.3], texture: [pillar]}
  # benches (0.45 m), planter (1 m), reception desk (1.1 m)
  - {box: [8.1, 3.75, 9.9, 4.25], texture: [bench], height_m: 0.45}
  - {box: [20.1, 3.75, 21.9, 4.25], texture: [bench], height_m: 0.45}
  - {box: [8.1, 22.25, 9.9, 22.75], texture: [bench], height_m: 0.45}
  - {box: [20.1, 22.25, 21.9, 22.75], texture: [bench], height_m: 0.45}
  - {box: [3, 14.75, 3.5, 16.55], texture: [bench], height_m: 0.45}
  - {polygon: [[16.109, 12.459], [15.459, 13.109], [14.541, 13.109], [13.891, 12.459], [13.891, 11.541], [14.541, 10.891], [15.459, 10.891], [16.109, 11.541]], texture: [planter], height_m: 1}
  - {polygon: [[27, 14], [29.95, 14], [29.95, 18], [29.3, 18], [29.3, 14.7], [27, 14.7]], texture: [desk], height_m: 1.1}
routes:
  # from the entrance, weaving between the pillars, to the reception side
  - name: crossing
    points: [
      [15, 1.2], [15, 4.5], [9, 6], [9, 10], [4, 12], [4, 18.5],
      [10, 20.5], [15, 18], [21, 18], [21, 12], [27, 10], [27, 5],
      [24, 2.5]]
  # turning twice between the middle pillars
  - {name: spin, kind: spin, at: [15, 8], turns: 2, start_yaw_deg: 90}
places:
  - {name: entrance, at: [15, 1.2]}
  - {name: info-board, at: [6, 1.2]}
  - {name: side-corridor, at: [-2.5, 11.2]}
  - {name: lifts, at: [1.5, 18.6]}
  - {name: banner, at: [15, 22.5]}
  - {name: planter, at: [15, 14]}
  - {name: reception, at: [26.2, 16]}
  - {name: mural, at: [28.5, 11]}
  - {name: bench-south, at: [21, 5.2]}
