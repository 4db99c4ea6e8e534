#!/usr/bin/env bash
# The outcome of one test that ran inside the emulated machine (tests/hil/run-vm.sh WORK).
set -u
work="$1" name="$2"
if [ ! -f "$work/results/$name.rc" ]; then
  if [ -f "$work/skipped" ]; then
    echo "skipped: $(cat "$work/skipped")"
    exit 77
  fi
  echo "no result for '$name' in $work/results (did hil.vm run and boot?)"
  [ -f "$work/console.txt" ] && tail -n 40 "$work/console.txt"
  exit 1
fi
cat "$work/results/$name.log" 2>/dev/null
exit "$(cat "$work/results/$name.rc")"
