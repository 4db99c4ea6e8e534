#!/usr/bin/env bash
# check_loop.sh BODYNAV WORLD BOARD OUT: a recording that goes round a loop one and a half times,
# then (1) homing, checked for loop closure against ground truth and for taking the short way round,
# and (2) kidnapped starts on the same map, checked for relocalization.
set -euo pipefail
bin="$1" world="$2" board="$3" out="$4"
rm -rf "$out"
"$bin" sim run --world "$world" --board "$board" --scenario homing --seed 7 --out "$out/homing" --quiet
"$bin" sim run --world "$world" --board "$board" --scenario relocalize --starts 4 --seed 7 \
  --out "$out/relocalize" --quiet
python3 - "$out/homing/report.json" "$out/relocalize/report.json" <<'PY'
import json, sys
h = json.load(open(sys.argv[1]))
r = json.load(open(sys.argv[2]))
problems = []
lc = h["loop_closure"]
if lc["true_revisits"] < 5: problems.append(f"only {lc['true_revisits']} true revisits: the route does not revisit")
if lc["false_merges"] != 0: problems.append(f"{lc['false_merges']} false merges")
if lc["merged"] < 0.8 * lc["true_revisits"]: problems.append(f"merged {lc['merged']} of {lc['true_revisits']} revisits")
if lc["nodes_after"] >= lc["nodes_before"]: problems.append("no node merged")
if not h["success"]: problems.append(f"homing failed ({h['final_distance_m']:.1f} m from the goal)")
if h["path_length_m"] > 0.6 * h["taught_length_m"]:
    problems.append(f"homing walked {h['path_length_m']:.0f} m of a {h['taught_length_m']:.0f} m taught way back: not across the loop")
rl = r["relocalize"]
if rl["starts"] != 4: problems.append("relocalize report lacks its starts")
if rl["within_3s"] < 3: problems.append(f"relocalized within 3 s in {rl['within_3s']} of {rl['starts']} starts")
print(json.dumps({"homing": h, "relocalize": r}))
if problems:
    print("FAILED: " + "; ".join(problems)); sys.exit(1)
print("loop scenario ok")
PY
