#!/usr/bin/env python3
"""Generates src/sim/worlds/campus.yaml: corridors on a 4 x 3 grid round six closed blocks, and a
~950 m route that walks its loops in both directions (in the spirit of the source's CORRIDORS
walk). Deterministic; run it again only to change the layout:
    python3 scripts/gen-campus-world.py > src/sim/worlds/campus.yaml
A small variant for the loop-closure scenario test (tests/data/worlds/ring.yaml):
    python3 scripts/gen-campus-world.py ring > tests/data/worlds/ring.yaml
"""
import random
import sys

RING = len(sys.argv) > 1 and sys.argv[1] == "ring"

XS = [0.0, 12.0] if RING else [0.0, 26.0, 52.0, 78.0]
YS = [0.0, 9.0] if RING else [0.0, 20.0, 40.0]
HALF = 1.1  # half corridor width
rng = random.Random(20261214)

TEXTURES = """\
  ceiling:          {plain: 200, noise: 2, procedural: grain}
  carpet:           {photo: aero3.jpg, crop: [0.3, 0.3, 0.3, 0.3], width_m: 3, height_m: 3, contrast: 0.15, procedural: grain}
  blank:            {plain: 188, noise: 3, procedural: grain}
  blank_warm:       {plain: 172, noise: 3, procedural: grain}
  blank_cool:       {plain: 160, noise: 3, procedural: grain}
  concrete:         {photo: building.jpg, crop: [0.05, 0.55, 0.3, 0.3], width_m: 3, height_m: 2.7, contrast: 0.15, procedural: grain}
  plaster:          {photo: leuvenA.jpg, crop: [0.55, 0, 0.4, 0.3], width_m: 3, height_m: 2.7, contrast: 0.2, procedural: blobs}
  door:             {plain: 72, noise: 4, width_m: 1, height_m: 2.7, procedural: stripes}
  door_grey:        {plain: 112, noise: 3, width_m: 1, height_m: 2.7, procedural: stripes}
  notice:           {photo: notes.png, width_m: 1.8, height_m: 0.3, procedural: stripes}
  notice_news:      {photo: sudoku.png, crop: [0, 0, 1, 0.5], width_m: 1.8, height_m: 0.9, contrast: 0.8, procedural: tiles}
  mural_leuven:     {photo: leuvenB.jpg, width_m: 4, height_m: 2.7, contrast: 0.8, procedural: bricks}
  mural_building:   {photo: building.jpg, width_m: 4, height_m: 2.7, contrast: 0.8, procedural: bricks}
  mural_home:       {photo: home.jpg, width_m: 4, height_m: 2.7, contrast: 0.8, procedural: blobs}
  shelf:            {photo: box_in_scene.png, crop: [0.2, 0.05, 0.6, 0.6], width_m: 1.6, height_m: 1.8, procedural: stripes}
  counter:          {photo: stuff.jpg, crop: [0, 0.5, 1, 0.5], width_m: 1.5, height_m: 0.9, contrast: 0.8, procedural: tiles}
"""
POSTERS = [
    ("starry_night.jpg", 0.3, 0.35), ("butterfly.jpg", 0.25, 0.32), ("fruits.jpg", 0.0, 0.42),
    ("baboon.jpg", 0.3, 0.44), ("messi5.jpg", 0.35, 0.28), ("HappyFish.jpg", 0.3, 0.33),
    ("squirrel_cls.jpg", 0.3, 0.35), ("Blender_Suzanne1.jpg", 0.3, 0.33), ("aero1.jpg", 0.0, 0.33),
    ("graf1.png", 0.5, 0.36), ("smarties.png", 0.2, 0.38), ("aloeL.jpg", 0.3, 0.38),
    ("orange.jpg", 0.25, 0.44), ("pic2.png", 0.2, 0.33), ("blox.jpg", 0.3, 0.44),
    ("basketball1.png", 0.3, 0.4), ("chicky_512.png", 0.2, 0.4), ("ela_original.jpg", 0.3, 0.4), ("apple.jpg", 0.2, 0.4), ("cards.png", 0.2, 0.4), ("board.jpg", 0.2, 0.4), ("pic3.png", 0.2, 0.4),
]


def poster_textures():
    out = []
    names = []
    for i, (photo, x, w) in enumerate(POSTERS):
        for variant, dx in enumerate((0.0, 0.35)):
            cx = min(max(0.0, x + dx if x + dx + w <= 1 else x - dx), 1 - w)
            name = f"poster_{i}_{variant}"
            names.append(name)
            out.append(f"  {name}: {{photo: {photo}, crop: [{cx:.2f}, 0, {w:.2f}, 1], width_m: 1.2, "
                       f"height_m: 2.7, procedural: blobs}}")
    return out, names


def side(a, b, posters, walls):
    """Wall pieces along a→b (axis-aligned): blank stretches, posters, doors, boards."""
    (x0, y0), (x1, y1) = a, b
    length = abs(x1 - x0) + abs(y1 - y0)
    dx, dy = (x1 - x0) / length, (y1 - y0) / length
    s = 0.0
    while s < length - 1e-6:
        kind = rng.random()
        if kind < 0.30:
            tex, w = rng.choice(posters), 1.2
        elif kind < 0.45:
            tex, w = rng.choice(["door", "door_grey"]), 1.0
        elif kind < 0.55:
            tex, w = rng.choice(["notice", "notice_news", "shelf", "counter"]), 1.8
        elif kind < 0.62:
            tex, w = rng.choice(["mural_leuven", "mural_building", "mural_home"]), 4.0
        else:
            tex, w = rng.choice(["blank", "blank_warm", "blank_cool", "concrete", "plaster"]), \
                round(rng.uniform(1.0, 3.0), 1)
        w = min(w, length - s)
        p0 = (x0 + dx * s, y0 + dy * s)
        p1 = (x0 + dx * (s + w), y0 + dy * (s + w))
        off = round(rng.uniform(0, 3), 2)
        walls.append(f"  - {{from: [{p0[0]:.2f}, {p0[1]:.2f}], to: [{p1[0]:.2f}, {p1[1]:.2f}], "
                     f"texture: [{tex}], u_offset_m: {off}}}")
        s += w


def rect(x0, y0, x1, y1, posters, walls):
    side((x0, y0), (x1, y0), posters, walls)
    side((x1, y0), (x1, y1), posters, walls)
    side((x1, y1), (x0, y1), posters, walls)
    side((x0, y1), (x0, y0), posters, walls)


ROUTE = [(0, 0), (3, 0), (3, 2), (0, 2), (0, 0), (1, 0), (1, 2), (2, 2), (2, 0), (1, 0), (1, 1),
         (3, 1), (3, 2), (2, 2), (2, 1), (0, 1), (0, 0), (1, 0), (1, 1), (2, 1), (2, 0), (3, 0),
         (3, 1), (2, 1), (2, 2), (1, 2), (1, 1), (0, 1), (0, 2), (1, 2), (1, 1), (2, 1)]


if RING:  # round the block one and a half times: the second half-lap revisits the first
    ROUTE = [(0, 0), (1, 0), (1, 1), (0, 1), (0, 0), (1, 0), (1, 1)]


def main():
    ptex, pnames = poster_textures()
    walls = []
    rect(-HALF, -HALF, XS[-1] + HALF, YS[-1] + HALF, pnames, walls)
    for i in range(len(XS) - 1):
        for j in range(len(YS) - 1):
            rect(XS[i] + HALF, YS[j] + HALF, XS[i + 1] - HALF, YS[j + 1] - HALF, pnames, walls)
    length = sum(abs(XS[a[0]] - XS[b[0]]) + abs(YS[a[1]] - YS[b[1]]) for a, b in zip(ROUTE, ROUTE[1:]))
    lights = [f"    - {{at: [{x:.1f}, {y:.1f}], intensity: 0.45, radius_m: 5}}"
              for y in YS for x in [XS[0] + k * 13 for k in range(7)]]
    lights += [f"    - {{at: [{x:.1f}, {y:.1f}], intensity: 0.45, radius_m: 5}}"
               for x in XS for y in [10.0, 30.0]]
    if RING:
        print("# ring: generated by scripts/gen-campus-world.py ring — a corridor round one 9.8 x 6.8 m")
        print(f"# block; route `tour` ({length:.0f} m) goes round one and a half times (loop-closure test).")
        print("name: ring")
        print('description: "a corridor round one block"')
    else:
        print("# campus: generated by scripts/gen-campus-world.py — corridors (2.2 m) on a 4 x 3 grid")
        print("# round six closed 24 x 18 m blocks; walls carry posters, doors, boards and blank stretches.")
        print(f"# Route `tour` ({length:.0f} m) walks the loops in both directions and ends in the middle;")
        print("# homing from its end is far shorter across the closed loops than the taught way back.")
        print("name: campus")
        print('description: "a ~1 km walk through corridors round six blocks"')
    print("ceiling: {height_m: 2.7, texture: [ceiling]}")
    print("floor: {texture: [carpet]}")
    print("lighting:\n  ambient: 0.55\n  lights:")
    print("\n".join(lights))
    print("textures:")
    print(TEXTURES + "\n".join(ptex))
    print("walls:")
    print("\n".join(walls))
    pts = ", ".join(f"[{XS[a]:.0f}, {YS[b]:.0f}]" for a, b in ROUTE)
    print("routes:")
    print(f"  - {{name: tour, points: [{pts}]}}")
    print(f"  - {{name: spin, kind: spin, at: [{6 if RING else 13}, 0], turns: 2, start_yaw_deg: 0}}")
    print("places:")
    if RING:
        print("  - {name: far-corner, at: [12, 9]}")
        return
    for name, (a, b) in [("north-west", (0, 2)), ("south-east", (3, 0)), ("centre", (1, 1)),
                         ("east-middle", (3, 1))]:
        print(f"  - {{name: {name}, at: [{XS[a]:.0f}, {YS[b]:.0f}]}}")


main()
