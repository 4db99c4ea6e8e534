#!/usr/bin/env bash
# check_place.sh BODYNAV WORLD BOARD OUT: the open-loop probe of the filter's likelihood (sim run
# --scenario place) and its report: the fields are there, the shares are shares, and the
# likelihood ranks the nearest node or a neighbour of it first well above the rate of a node of
# the window taken at random, measured in the same run.
set -euo pipefail
bin="$1" world="$2" board="$3" out="$4"
rm -rf "$out"
"$bin" sim run --world "$world" --board "$board" --scenario place --seed 7 --starts 10 --out "$out" --quiet
python3 - "$out/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
problems = []
keys = ["world", "scenario", "seed", "probes", "nearest", "nearest_or_neighbour",
        "chance_nearest_or_neighbour"]
for k in keys:
    if k not in r: problems.append(f"report lacks {k}")
if problems:
    print("FAILED: " + "; ".join(problems)); sys.exit(1)
if r["scenario"] != "place": problems.append(f"scenario {r['scenario']}")
if r["probes"] < 50: problems.append(f"only {r['probes']} probes")
for k in keys[4:]:
    if not 0 <= r[k] <= 1: problems.append(f"{k} {r[k]} is not a share")
if r["nearest"] > r["nearest_or_neighbour"]: problems.append("nearest over nearest or neighbour")
if r["nearest_or_neighbour"] < r["chance_nearest_or_neighbour"] + 0.3:
    problems.append(f"nearest or neighbour {r['nearest_or_neighbour']}, at random "
                    f"{r['chance_nearest_or_neighbour']}")
print(json.dumps(r))
if problems:
    print("FAILED: " + "; ".join(problems)); sys.exit(1)
print("place probe ok")
PY
