#!/usr/bin/env bash
# eval-stromovka.sh [DATA_DIR] [COMPARE OPTIONS...]
#
# Runs `bodynav compare` on every taught/repeat pair of the stromovka-path data set (real images of
# a park path across seasons, see its README.md) and prints the error rate: an estimate is an error
# when |shift_px - dx| > 35 px (dx: season_01/displacements.txt), or when compare gives no shift.
# DATA_DIR defaults to ../shared/data/stromovka-path relative to the repository root; further
# arguments go to compare (e.g. --features sift). The binary is build/host/src/app/bodynav unless
# BODYNAV is set. Exits 0 whether or not the data set is present (it is not on a user's machine).
#
#   scripts/eval-stromovka.sh                      # default features (upright ORB)
#   scripts/eval-stromovka.sh "" --features sift   # default data folder, SIFT
#   VERBOSE=1 scripts/eval-stromovka.sh            # one line per pair
set -u
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
data="${1:-}"
[ $# -gt 0 ] && shift
[ -n "$data" ] || data="$root/../shared/data/stromovka-path"
bin="${BODYNAV:-$root/build/host/src/app/bodynav}"

truth="$data/season_01/displacements.txt"
if [ ! -f "$truth" ] || [ ! -d "$data/season_00" ]; then
  echo "stromovka data not found: skipped ($data)"
  exit 0
fi
if [ ! -x "$bin" ]; then
  echo "eval-stromovka: $bin not found (build first: cmake --build --preset host --target bodynav)" >&2
  exit 1
fi

n=0 errors=0 failed=0 total_ms=0 work_ms=0
i=0
while read -r dx _dy; do
  [ -n "$dx" ] || continue
  name=$(printf '%09d.jpg' "$i")
  i=$((i + 1))
  a="$data/season_00/$name" b="$data/season_01/$name"
  if [ ! -f "$a" ] || [ ! -f "$b" ]; then continue; fi
  t0=$(date +%s%N)
  json=$("$bin" compare "$a" "$b" "$@" 2>&1)
  rc=$?
  t1=$(date +%s%N)
  total_ms=$((total_ms + (t1 - t0) / 1000000))
  n=$((n + 1))
  if [ $rc -ne 0 ]; then
    echo "eval-stromovka: compare failed on $name: $json" >&2
    failed=$((failed + 1)) errors=$((errors + 1))
    continue
  fi
  est=$(printf '%s\n' "$json" | sed -n 's/.*"shift_px": *\([-0-9.eE+]*\|null\).*/\1/p')
  ms=$(printf '%s\n' "$json" | sed -n 's/.*"ms": *\([0-9.]*\).*/\1/p')
  work_ms=$(awk -v a="$work_ms" -v b="${ms:-0}" 'BEGIN { print a + b }')
  verdict=$(awk -v e="$est" -v t="$dx" 'BEGIN {
    if (e == "" || e == "null") { print "error none"; exit }
    d = e - t; if (d < 0) d = -d
    printf "%s %.1f\n", (d > 35 ? "error" : "ok"), d }')
  case "$verdict" in
    error*) errors=$((errors + 1)) ;;
  esac
  if [ "${VERBOSE:-0}" != 0 ]; then
    printf '%s dx=%s est=%s %s\n' "$name" "$dx" "${est:-?}" "$verdict"
  fi
done < "$truth"

if [ $n -eq 0 ]; then
  echo "stromovka data not found: skipped (no image pairs in $data)"
  exit 0
fi
opts="${*:-(default)}"
awk -v e=$errors -v n=$n -v ms=$total_ms -v w="$work_ms" -v f=$failed -v o="$opts" 'BEGIN {
  printf "stromovka-path: %d of %d pairs wrong (|error| > 35 px): %.1f %% error; options: %s\n", e, n, 100.0 * e / n, o
  printf "time per compare: %.0f ms load + features + match + vote, %.0f ms whole process%s\n",
         w / n, ms / n, (f ? sprintf("; %d compare runs failed", f) : "") }'
exit 0
