#!/usr/bin/env bash
# Outside the emulated machine every hardware test must report "skipped" (77), never pass.
set -u
hil="$1"
status=0
for t in "v4l2-format /dev/bodynav-no-video" "v4l2-stream /dev/bodynav-no-video" \
         "v4l2-rig /dev/bodynav-no-video /dev/bodynav-no-video1" "v4l2-removal /dev/bodynav-no-video vivid.0" \
         "v4l2-by-path /dev/bodynav-no-video vivid.99" \
         "belt gpiochip99 /sys/bodynav-no-sim" "belt-watchdog gpiochip99 /sys/bodynav-no-sim" \
         "belt-sigterm gpiochip99 /sys/bodynav-no-sim" "belt-stuck gpiochip99 /sys/bodynav-no-sim" \
         "buttons gpiochip99 /sys/bodynav-no-sim" "gpio-trace-start gpiochip99" \
         "gpio-trace-check gpiochip99" "libcamera-vimc"; do
  # shellcheck disable=SC2086
  "$hil" $t >/dev/null 2>&1
  rc=$?
  if [ "$rc" -ne 77 ]; then
    echo "bodynav_hil $t exited $rc outside the VM, expected 77 (skipped)"
    status=1
  fi
done
[ "$status" -eq 0 ] && echo "all hardware tests skip (77) without their devices"
exit "$status"
