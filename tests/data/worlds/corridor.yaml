# A short textured corridor with a side room: small enough for an end-to-end scenario test in CI.
name: corridor
description: "18 m corridor, 2.4 m wide, varied wall textures"
ceiling: {height_m: 2.6, texture: ceiling}
floor: {texture: floor}
lighting:
  ambient: 0.6
  lights:
    - {at: [3, 1.2], intensity: 0.4, radius_m: 4}
    - {at: [10, 1.2], intensity: 0.4, radius_m: 4}
    - {at: [16, 1.2], intensity: 0.4, radius_m: 4}
textures:
  ceiling: {plain: 200, noise: 2}
  floor: {photo: board.jpg, crop: [0.1, 0.1, 0.5, 0.5], width_m: 2, contrast: 0.3, procedural: tiles}
  poster1: {photo: starry_night.jpg, width_m: 2.0, height_m: 1.6, procedural: blobs}
  poster2: {photo: building.jpg, width_m: 3.0, height_m: 2.6, procedural: bricks}
  poster3: {photo: fruits.jpg, width_m: 1.5, height_m: 1.5, procedural: blobs}
  poster4: {photo: aero1.jpg, width_m: 2.5, height_m: 2.0, procedural: stripes}
  poster5: {photo: graf1.png, width_m: 2.0, height_m: 2.0, procedural: blobs}
  poster6: {photo: baboon.jpg, width_m: 1.2, height_m: 1.2, procedural: grain}
walls:
  - {polyline: [[0, 0], [6, 0], [12, 0], [18, 0]], texture: [poster1, poster2, poster3]}
  - {polyline: [[18, 0], [18, 2.4]], texture: poster4}
  - {polyline: [[18, 2.4], [12, 2.4], [6, 2.4], [0, 2.4]], texture: [poster5, poster6, poster4]}
  - {polyline: [[0, 2.4], [0, 0]], texture: poster2}
routes:
  - {name: walk, points: [[1, 1.2], [17, 1.2]]}
  - {name: spin, kind: spin, at: [9, 1.2], turns: 2}
places:
  - {name: middle, at: [9, 1.2]}
