#!/usr/bin/env bash
# check_unit.sh UNIT BINARY MAX_EXPOSURE [EXPECT_FAILURE_REGEX]: checks a systemd unit without a running systemd.
#  - `systemd-analyze verify` prints nothing at all (it only warns, exit 0, on unknown keys or bad
#    values, so any output line fails the check);
#  - `systemd-analyze security --offline=yes` exposure is at most MAX_EXPOSURE (e.g. 2.5).
# verify needs ExecStart's binary to exist: the unit names where the package installs it
# (/usr/bin/bodynav), so a copy of the unit with that path replaced by BINARY is verified.
# With EXPECT_FAILURE_REGEX the unit must fail the checks with a message matching it (so the checks
# are shown to catch what they are for). Exit 77 (skipped) where systemd-analyze is not installed.
set -euo pipefail
unit="$1" bin="$2" max="$3" expect="${4:-}"
if [ -n "$expect" ]; then
  out=$("$0" "$unit" "$bin" "$max" 2>&1) && rc=0 || rc=$?
  echo "$out"
  [ $rc -eq 77 ] && exit 77
  [ $rc -ne 0 ] || { echo "expected the unit to fail the checks"; exit 1; }
  echo "$out" | grep -Eq -- "$expect" || { echo "failed, but not with /$expect/"; exit 1; }
  echo "rejected as expected"
  exit 0
fi
command -v systemd-analyze >/dev/null || { echo "systemd-analyze not installed: skipped"; exit 77; }
[ -x "$bin" ] || { echo "$bin: not an executable"; exit 1; }
grep -q '^ExecStart=/usr/bin/bodynav ' "$unit" || { echo "$unit: ExecStart is not /usr/bin/bodynav"; exit 1; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
name=$(basename "$unit")
sed "s|^ExecStart=/usr/bin/bodynav |ExecStart=$bin |" "$unit" >"$tmp/$name"
cd "$tmp"
out=$(systemd-analyze verify "./$name" 2>&1 | cat) || { echo "verify failed:"; echo "$out"; exit 1; }
if [ -n "$out" ]; then echo "verify warnings:"; echo "$out"; exit 1; fi
echo "verify: no warnings"
# --threshold is in tenths of the 0-10 exposure scale.
threshold=$(awk -v m="$max" 'BEGIN { printf "%d", m * 10 + 0.5 }')
sec=$(systemd-analyze security --offline=yes --threshold="$threshold" "./$name" 2>&1) && rc=0 || rc=$?
echo "$sec" | grep -E '^✗' || true
echo "$sec" | tail -1
[ $rc -eq 0 ] || { echo "exposure above $max"; exit 1; }
echo "unit ok"
