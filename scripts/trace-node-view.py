#!/usr/bin/env python3
"""How well the view against the estimated node's own tells where that node's spot is, by the
true distance to the spot: the reactive heading's error against the true bearing, and the
median and 80th percentile parallax. Reads what `BODYNAV_TRACE=1 bodynav sim run ...` prints on
stderr (its `np` and `nd` fields):
    BODYNAV_TRACE=1 bodynav sim run --world home --scenario homing --seed 103 --out /tmp/h \
        2> /tmp/h.trace
    scripts/trace-node-view.py /tmp/h.trace [MORE.trace ...]
"""
import math
import re
import sys

BIN_M = 0.25


def wrap(a):
    return (a + 180.0) % 360.0 - 180.0


def pct(values, p):
    s = sorted(values)
    return s[int(p * (len(s) - 1))]


def main():
    if len(sys.argv) < 2:
        sys.exit("usage: trace-node-view.py TRACE [TRACE ...]")
    bins = {}
    for path in sys.argv[1:]:
        spots = {}
        frames = 0
        for line in open(path, encoding="utf-8"):
            m = re.match(r"node (\d+) made at (-?[\d.]+),(-?[\d.]+)", line)
            if m:
                spots[int(m[1])] = (float(m[2]), float(m[3]))
                continue
            m = re.match(r"t \S+ pos (-?[\d.]+),(-?[\d.]+) yaw (-?\d+) \| node (\d+) .*"
                         r" np (-?[\d.]+)/(-?[\d.]+) nd (\S+) (\S+)", line)
            if not m or int(m[4]) not in spots:
                continue
            frames += 1
            x, y, yaw = float(m[1]), float(m[2]), float(m[3])
            sx, sy = spots[int(m[4])]
            d = math.hypot(sx - x, sy - y)
            b = bins.setdefault(min(int(d / BIN_M), 12), {"head": [], "par": [], "p80": []})
            if float(m[5]) >= 0:
                b["par"].append(float(m[5]))
                b["p80"].append(float(m[6]))
            if m[7] != "nan":
                true_bearing = wrap(math.degrees(math.atan2(sy - y, sx - x)) - yaw)
                b["head"].append(abs(wrap(float(m[7]) - true_bearing)))
        if frames == 0:
            sys.exit(f"{path}: no frames with the node view (was BODYNAV_TRACE=1 set?)")
    print("distance m    frames  heading err p50  share<45   parallax p50  p80 p50")
    for k in sorted(bins):
        b = bins[k]
        if not b["head"] or not b["par"]:
            continue
        head = b["head"]
        print(f"{k * BIN_M:4.2f}-{(k + 1) * BIN_M:4.2f}   {len(head):7d}  {pct(head, 0.5):13.1f}°"
              f"  {sum(h < 45 for h in head) / len(head):8.2f}   {pct(b['par'], 0.5):11.1f}°"
              f"  {pct(b['p80'], 0.5):6.1f}°")


if __name__ == "__main__":
    main()
