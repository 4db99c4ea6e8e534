#!/usr/bin/env bash
# expect_error.sh REGEX COMMAND...: passes when COMMAND exits non-zero and prints exactly one line to
# stderr that matches REGEX (a clear error, not a crash or a wall of text).
regex="$1"; shift
err=$("$@" 2>&1 >/dev/null); rc=$?
if [ $rc -eq 0 ]; then echo "expected a non-zero exit, got 0"; exit 1; fi
if [ $rc -ge 128 ]; then echo "crashed with signal $((rc - 128))"; exit 1; fi
lines=$(printf '%s\n' "$err" | grep -c .)
if [ "$lines" -ne 1 ]; then echo "expected one error line, got $lines:"; printf '%s\n' "$err"; exit 1; fi
if ! printf '%s\n' "$err" | grep -Eq -- "$regex"; then echo "error line does not match /$regex/: $err"; exit 1; fi
echo "ok: $err"
