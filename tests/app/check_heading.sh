#!/usr/bin/env bash
# check_heading.sh BODYNAV WORLD BOARD OUT: the open-loop reactive-heading probe (sim run
# --scenario heading) and its report: every estimator's bins are there, and under the true
# rotation the cone leads from a metre off a node's spot toward the spot.
set -euo pipefail
bin="$1" world="$2" board="$3" out="$4"
rm -rf "$out"
"$bin" sim run --world "$world" --board "$board" --scenario heading --seed 7 --starts 10 --out "$out" --quiet
python3 - "$out/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
problems = []
for k in ["world", "scenario", "seed", "probes", "gamma_error_deg", "pairwise", "cone",
          "cone_true_gamma", "cone_gamma_3_off"]:
    if k not in r: problems.append(f"report lacks {k}")
if problems:
    print("FAILED: " + "; ".join(problems)); sys.exit(1)
if r["probes"] < 50: problems.append(f"only {r['probes']} probes")
for est in ["pairwise", "cone", "cone_true_gamma", "cone_gamma_3_off"]:
    bins = r[est]
    if len(bins) != 6: problems.append(f"{est}: {len(bins)} bins, not 6")
    if sum(b["probes"] for b in bins.values()) != r["probes"]:
        problems.append(f"{est}: its bins do not add up to the probes")
near = r["cone_true_gamma"]["open 0-1 m"]
if near["valid"] < 0.8 * near["probes"]: problems.append(f"cone, true rotation, 0-1 m: {near}")
if near["within_45"] < 0.85 or near["error_deg"]["median"] > 10:
    problems.append(f"cone, true rotation, 0-1 m: the heading misses the spot: {near}")
print(json.dumps(r))
if problems:
    print("FAILED: " + "; ".join(problems)); sys.exit(1)
print("heading probe ok")
PY
