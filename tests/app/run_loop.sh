#!/usr/bin/env bash
# run_loop.sh BODYNAV BOARD OUT: records a turn in place, trains the rig, then runs the navigator
# loop on the scripted simulated board and checks that the buttons drove the modes.
set -euo pipefail
bin="$1" board="$2" out="$3"
rm -rf "$out"
"$bin" sim walk --board "$board" --world home --route spin --seed 5 --out "$out/spin" --quiet >/dev/null
"$bin" train --input "$out/spin" --out "$out/rig.yaml" --quiet
"$bin" run --board "$board" --rig "$out/rig.yaml" --seconds 25 >"$out/stdout" 2>"$out/stderr"
cat "$out/stdout" "$out/stderr"
grep -q "mode idle -> record at 0.5 s" "$out/stderr"
grep -q "mode record -> idle at 15.0 s" "$out/stderr"
grep -q "mode idle -> guide at 15.5 s" "$out/stderr"
grep -Eq "^run: 250 frames in 25.0 s, 0 deadline misses, [0-9]+ nodes, 1 marked, mode guide" "$out/stdout"
nodes=$(sed -E 's/.* ([0-9]+) nodes.*/\1/' "$out/stdout")
[ "$nodes" -ge 3 ] || { echo "only $nodes nodes"; exit 1; }
echo "run loop ok"
