#!/usr/bin/env bash
# check_report.sh BODYNAV WORLD BOARD OUT: runs a homing scenario and checks its report.json.
set -euo pipefail
bin="$1" world="$2" board="$3" out="$4"
rm -rf "$out"
"$bin" sim run --world "$world" --board "$board" --scenario homing --seed 7 --out "$out" --quiet
python3 - "$out/report.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
need = ["world", "scenario", "seed", "success", "final_distance_m", "path_length_m", "taught_length_m",
        "duration_s", "rotation_error_deg", "guidance_error_deg", "node_accuracy", "nodes", "frames",
        "deadline_misses", "ms_per_frame"]
missing = [k for k in need if k not in r]
assert not missing, f"report lacks {missing}"
problems = []
if not r["success"]: problems.append(f"not successful ({r['final_distance_m']:.1f} m from the goal)")
if r["final_distance_m"] > 2.0: problems.append("ended more than 2 m from the goal")
if r["duration_s"] > 3 * r["taught_length_m"] / 1.0: problems.append("took more than 3x the taught time")
if not r.get("closest_to_goal_m", 1e9) <= r["final_distance_m"] + 1e-3:
    problems.append(f"closest to the goal {r.get('closest_to_goal_m')} m, yet it ended {r['final_distance_m']} m out")
seen = r.get("closest_in_sight_m")
if seen is None or "final_in_sight" not in r:
    problems.append("report lacks closest_in_sight_m or final_in_sight")
elif r["final_in_sight"] and not r["closest_to_goal_m"] - 1e-3 <= seen <= r["final_distance_m"] + 1e-3:
    problems.append(f"ended in sight of the goal {r['final_distance_m']} m out, closest in sight {seen} m")
elif seen >= 0 and seen < r["closest_to_goal_m"] - 1e-3:
    problems.append(f"closest in sight {seen} m, nearer than the closest {r['closest_to_goal_m']} m")
held, stopped = r.get("against_walls_s", -1), r.get("stopped_by_walls_s", -1)
if not 0 <= stopped <= held <= r["duration_s"] + 0.1:
    problems.append(f"time against walls {held} s, stopped by them {stopped} s, of {r['duration_s']} s")
if r["nodes"] < 4: problems.append(f"only {r['nodes']} nodes over {r['taught_length_m']} m")
if r["node_accuracy"] < 0.9: problems.append(f"node accuracy {r['node_accuracy']:.2f} < 0.9")
if r["rotation_error_deg"]["count"] == 0: problems.append("no rotation checkpoints")
if r["rig"]["antisymmetry_error_deg"] > 10 or r["rig"]["circular_error_deg"] > 3:
    problems.append(f"rig training errors {r['rig']}")
print(json.dumps(r))
if problems:
    print("FAILED: " + "; ".join(problems)); sys.exit(1)
print("scenario ok")
PY
# The recorded map it saved: as many nodes as the report, with the simulation's ground truth.
"$bin" map info "$out/map.bnm" | tee "$out/map-info.txt"
nodes=$(python3 -c 'import json,sys; print(json.load(open(sys.argv[1]))["nodes"])' "$out/report.json")
grep -Eq "^  nodes $nodes, edges" "$out/map-info.txt" || { echo "map.bnm does not hold $nodes nodes"; exit 1; }
grep -q "ground truth: $nodes node poses" "$out/map-info.txt"
"$bin" map plot "$out/map.bnm" --out "$out/map.png"
[ -s "$out/map.png" ]
