#!/usr/bin/env bash
# run_sigterm.sh BODYNAV BOARD OUT: starts `bodynav run` on the scripted simulated board, sends
# SIGTERM while it is recording (the script stops the recording only at 15 s, so nothing has been
# saved yet), and checks that it exits cleanly having saved a map that loads; a second run loads
# it. Then damages the map and checks that the next run falls back to the backup, saying so.
set -euo pipefail
bin="$1" board="$2" out="$3"
rm -rf "$out"
mkdir -p "$out"
grep -q "button: record" "$board" || { echo "$board scripts no recording"; exit 1; }
"$bin" sim walk --board "$board" --world home --route spin --seed 5 --out "$out/spin" --quiet >/dev/null
"$bin" train --input "$out/spin" --out "$out/rig.yaml" --quiet
map="$out/maps/map.bnm"
"$bin" run --board "$board" --rig "$out/rig.yaml" --map "$map" --seconds 1000 \
  >"$out/stdout" 2>"$out/stderr" &
pid=$!
# Wait until the board's clock has passed 5 s of recording (status lines come every 5 s).
for _ in $(seq 1 600); do
  grep -q "s, mode record" "$out/stderr" 2>/dev/null && break
  kill -0 "$pid" 2>/dev/null || break
  sleep 0.1
done
grep -q "s, mode record" "$out/stderr" || { echo "never saw it recording"; cat "$out/stderr"; exit 1; }
[ ! -e "$map" ] || { echo "a map was saved before SIGTERM: the test proves nothing"; exit 1; }
kill -TERM "$pid"
rc=0; wait "$pid" || rc=$?
cat "$out/stdout" "$out/stderr"
[ "$rc" -eq 0 ] || { echo "bodynav run exited $rc after SIGTERM"; exit 1; }
grep -q "map saved to $map" "$out/stderr"
"$bin" map info "$map" | tee "$out/info"
grep -Eq "nodes [1-9][0-9]*, edges" "$out/info"
# The next start loads it.
"$bin" run --board "$board" --map "$map" --seconds 0.2 >/dev/null 2>"$out/stderr2"
cat "$out/stderr2"
grep -Eq "map loaded from $map: [1-9][0-9]* nodes" "$out/stderr2"
# A damaged map with a backup beside it: the backup is used and the run says why.
cp "$map" "$map.bak"
head -c 100 "$map.bak" >"$map"
"$bin" run --board "$board" --map "$map" --seconds 0.2 >/dev/null 2>"$out/stderr3"
cat "$out/stderr3"
grep -q "$map: truncated" "$out/stderr3"
grep -q "using the backup $map.bak" "$out/stderr3"
grep -Eq "map loaded from $map.bak: [1-9][0-9]* nodes" "$out/stderr3"
echo "sigterm save ok"
