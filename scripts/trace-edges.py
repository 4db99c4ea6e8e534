#!/usr/bin/env python3
"""How well the recording measured each edge's frame rotation (the rotation tracked from node to
node), against the simulation's ground truth. Reads what `BODYNAV_TRACE=1 bodynav sim run ...`
prints on stderr:
    BODYNAV_TRACE=1 bodynav sim run --world home --scenario homing --seed 100 --out /tmp/h \
        2> /tmp/h.trace
    scripts/trace-edges.py /tmp/h.trace
Only edges between consecutive nodes (the walk itself) with a measured rotation are counted.
"""
import re
import sys


def main():
    if len(sys.argv) != 2:
        sys.exit("usage: trace-edges.py TRACE")
    text = open(sys.argv[1], encoding="utf-8").read()
    yaw = {int(m[1]): float(m[2])
           for m in re.finditer(r"^node (\d+) made at \S+ yaw (-?[\d.]+)", text, re.M)}
    errs = []
    for m in re.finditer(r"^edge (\d+) -> (\d+): departure \S+ \(true \S+\), frame rotation (\S+)",
                         text, re.M):
        a, b, rot = int(m[1]), int(m[2]), m[3]
        if b != a + 1 or rot == "nan" or a not in yaw or b not in yaw:
            continue
        errs.append(abs((float(rot) - (yaw[b] - yaw[a]) + 180) % 360 - 180))
    if not errs:
        sys.exit(f"{sys.argv[1]}: no recorded edges with a measured rotation (was BODYNAV_TRACE=1 set?)")
    errs.sort()
    n = len(errs)
    print(f"{n} edges: frame rotation error mean {sum(errs) / n:.1f} deg, median {errs[n // 2]:.1f}, "
          f"p90 {errs[int(n * 0.9)]:.1f}, max {errs[-1]:.1f}")


main()
