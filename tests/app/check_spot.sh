#!/usr/bin/env bash
# check_spot.sh BODYNAV WORLD BOARD OUT: the open-loop probe of the guide's "on the node's spot"
# test (sim run --scenario spot) and its report: every bin is there and they add up to the
# probes, and the test takes views within half a metre of a spot for it more often than views
# 2-3 m off, whose near landmarks (the parallax's 80th percentile) moved more.
set -euo pipefail
bin="$1" world="$2" board="$3" out="$4"
rm -rf "$out"
"$bin" sim run --world "$world" --board "$board" --scenario spot --seed 7 --starts 120 --out "$out" --quiet
python3 - "$out/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
problems = []
for k in ["world", "scenario", "seed", "probes", "gate_deg"]:
    if k not in r: problems.append(f"report lacks {k}")
bins = {k: v for k, v in r.items() if k.startswith(("sight ", "wall "))}
if len(bins) != 16: problems.append(f"{len(bins)} bins, not 16")
if problems:
    print("FAILED: " + "; ".join(problems)); sys.exit(1)
if r["probes"] < 100: problems.append(f"only {r['probes']} probes")
if sum(b["probes"] for b in bins.values()) != r["probes"]:
    problems.append("the bins do not add up to the probes")
near, far = r["sight 0.0-0.5 m"], r["sight 2.0-3.0 m"]
if near["probes"] < 10 or far["probes"] < 10: problems.append(f"too few probes near or far: {near} {far}")
elif near["on_spot"] <= far["on_spot"]:
    problems.append(f"on the spot within 0.5 m {near['on_spot']}, 2-3 m off {far['on_spot']}")
elif near["parallax_p80_deg"]["median"] >= far["parallax_p80_deg"]["median"]:
    problems.append("the near landmarks' parallax does not grow off the spot")
print(json.dumps(r))
if problems:
    print("FAILED: " + "; ".join(problems)); sys.exit(1)
print("spot probe ok")
PY
