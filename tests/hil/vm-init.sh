#!/bin/sh
# /init of the emulated machine (tests/hil/run-vm.sh): loads the test drivers, makes the simulated
# GPIO chips, runs each test and prints its output between HIL-BEGIN and HIL-RESULT lines.
export PATH=/bin:/sbin:/hil
mount -t proc proc /proc
mount -t sysfs sys /sys
mount -t devtmpfs dev /dev
mount -t tmpfs tmp /tmp
# The gpio trace events (what a program last drove on a line, after it has gone) and debugfs's
# GPIO summary (each chip's global GPIO numbers, which the trace events carry).
mount -t tracefs nodev /sys/kernel/tracing
mount -t debugfs nodev /sys/kernel/debug
echo "HIL-BOOT $(uname -r) after $(cut -d' ' -f1 /proc/uptime) s"

modprobe configfs && mount -t configfs none /sys/kernel/config
# Two capture-only vivid instances (webcam input): /dev/video0 and /dev/video1.
modprobe vivid n_devs=2 node_types=0x1,0x1 multiplanar=1,1
modprobe gpio-sim

# gpio-sim: an 8-line chip for the belt, a 3-line chip for the buttons.
mkchip() {
  d=/sys/kernel/config/gpio-sim/$1
  mkdir -p "$d/bank0"
  echo "$2" > "$d/bank0/num_lines"
  echo 1 > "$d/live"
}
mkchip belt 8
mkchip buttons 3
belt_chip=$(cat /sys/kernel/config/gpio-sim/belt/bank0/chip_name)
belt_sim=/sys/devices/platform/$(cat /sys/kernel/config/gpio-sim/belt/dev_name)/$belt_chip
btn_chip=$(cat /sys/kernel/config/gpio-sim/buttons/bank0/chip_name)
btn_sim=/sys/devices/platform/$(cat /sys/kernel/config/gpio-sim/buttons/dev_name)/$btn_chip
echo "HIL-SETUP belt $belt_chip ($belt_sim), buttons $btn_chip, video: $(ls /dev/video* | tr '\n' ' ')"

# hil.skip=A,B: tests that have a result from an earlier boot (tests/hil/run-vm.sh boots again
# after the machine stops); hil.crash=TEST: crash the kernel when TEST starts (tests that path).
skip=" $(sed -n 's/.*hil\.skip=\([^ ]*\).*/\1/p' /proc/cmdline | tr ',' ' ') "
crash=$(sed -n 's/.*hil\.crash=\([^ ]*\).*/\1/p' /proc/cmdline)
run() {
  name=$1
  shift
  case "$skip" in *" $name "*) return 0 ;; esac
  echo "HIL-BEGIN $name"
  if [ "$name" = "$crash" ]; then
    echo "hil.crash: crashing the kernel now"
    echo c > /proc/sysrq-trigger
  fi
  "$@" 2>&1
  rc=$?
  echo "HIL-RESULT $name $rc"
}

# `bodynav run` on a board of two vivid cameras, the gpio-sim belt and buttons.
cat > /tmp/board.yaml <<BOARD
name: vm
description: two vivid cameras, a gpio-sim belt and buttons
cameras:
  backend: v4l2
  fps: 30
  sync_tolerance_ms: 20
  devices:
    - {name: front, device: /dev/video0, format: yuyv, width: 640, height: 480, yaw_deg: 0, hfov_deg: 90}
    - {name: back, device: /dev/video1, format: grey, width: 640, height: 480, yaw_deg: 180, hfov_deg: 90}
belt:
  backend: gpiod
  chip: $belt_chip
  motors: 8
  lines: [0, 1, 2, 3, 4, 5, 6, 7]
buttons:
  backend: gpiod
  chip: $btn_chip
  lines: [0, 1, 2]
  names: [record, mark, home]
  active_low: false
audio:
  backend: null
storage:
  map_dir: /tmp/maps
BOARD
run_loop() {
  bodynav_hil gpio-trace-start "$belt_chip" || return 1
  timeout 60 bodynav run --board /tmp/board.yaml --config /hil/default.yaml --seconds 6 > /tmp/run.out 2>&1
  rc=$?
  cat /tmp/run.out
  [ $rc -eq 0 ] || { echo "bodynav run exited $rc"; return 1; }
  frames=$(sed -n 's/^run: \([0-9]*\) frames.*/\1/p' /tmp/run.out)
  [ -n "$frames" ] && [ "$frames" -ge 10 ] || { echo "bodynav run: too few frames (${frames:-none})"; return 1; }
  # (A released line reads its pull-down in sysfs whatever was driven; the trace tells.)
  for i in 0 1 2 3 4 5 6 7; do
    v=$(cat "$belt_sim/sim_gpio$i/value")
    [ "$v" = 0 ] || { echo "belt line $i is $v after bodynav run"; return 1; }
  done
  bodynav_hil gpio-trace-check "$belt_chip" || { echo "bodynav run left belt lines on"; return 1; }
  echo "bodynav run: $frames frames, belt lines all last driven low (gpio trace)"
}

# `bodynav run` killed with SIGTERM while guiding, with belt motors on: record a few places
# (button `record`), ask for the way home (button `home`), and once the belt shows a cue send
# SIGTERM. Every belt line must have been set low before the process let go of it.
cat > /tmp/rig.yaml <<RIG
format: bodynav-rig-1
cameras:
  - {theta_deg: 0, k_deg_per_px: -0.140625, cx_px: 320, width: 640, height: 480}
  - {theta_deg: 180, k_deg_per_px: -0.140625, cx_px: 320, width: 640, height: 480}
H_deg:
  - [0, 180]
  - [-180, 0]
RIG
press() {  # the buttons are active high on this board: pressed for 200 ms
  echo pull-up > "$btn_sim/sim_gpio$1/pull"
  sleep 0.2
  echo pull-down > "$btn_sim/sim_gpio$1/pull"
}
run_sigterm() {
  rm -rf /tmp/maps
  bodynav_hil gpio-trace-start "$belt_chip" || return 1
  # (busybox's timeout execs the program itself: $pid is bodynav's.)
  timeout 90 bodynav run --board /tmp/board.yaml --config /hil/default.yaml --rig /tmp/rig.yaml \
    > /tmp/run-sigterm.out 2>&1 &
  pid=$!
  # The board is open once the button lines are requested (debugfs names their consumer).
  i=0
  until sed -n "/^$btn_chip:/,/^\$/p" /sys/kernel/debug/gpio | grep -q bodynav; do
    i=$((i + 1))
    if [ $i -ge 600 ] || ! kill -0 $pid 2>/dev/null; then
      kill -TERM $pid 2>/dev/null
      wait $pid
      cat /tmp/run-sigterm.out
      echo "bodynav run did not open the board"
      return 1
    fi
    sleep 0.1
  done
  sleep 1
  press 0  # record
  sleep 3
  press 2  # home: guide back to the first place
  # Wait for a cue on the belt (gpio-sim's values are what is driven while the lines are held).
  on=""
  i=0
  while [ -z "$on" ] && [ $i -lt 200 ]; do
    for l in 0 1 2 3 4 5 6 7; do
      [ "$(cat "$belt_sim/sim_gpio$l/value")" = 1 ] && on="$on $l"
    done
    i=$((i + 1))
    [ -n "$on" ] || sleep 0.05
  done
  kill -TERM $pid
  wait $pid
  rc=$?
  cat /tmp/run-sigterm.out
  [ -n "$on" ] || { echo "no belt motor came on within 10 s of asking for the way home"; return 1; }
  echo "belt lines on at SIGTERM:$on"
  [ $rc -eq 0 ] || { echo "bodynav run exited $rc after SIGTERM"; return 1; }
  bodynav_hil gpio-trace-check "$belt_chip" || { echo "bodynav run left belt lines on"; return 1; }
  echo "bodynav run: SIGTERM while guiding, belt lines all last driven low (gpio trace)"
}
run v4l2-format timeout 180 bodynav_hil v4l2-format /dev/video0
run v4l2-stream timeout 180 bodynav_hil v4l2-stream /dev/video0
run v4l2-rig timeout 180 bodynav_hil v4l2-rig /dev/video0 /dev/video1
run run run_loop
run run-sigterm run_sigterm
run v4l2-removal timeout 180 bodynav_hil v4l2-removal /dev/video0 vivid.0
run belt timeout 180 bodynav_hil belt "$belt_chip" "$belt_sim"
run belt-watchdog timeout 180 bodynav_hil belt-watchdog "$belt_chip" "$belt_sim"
run belt-sigterm timeout 180 bodynav_hil belt-sigterm "$belt_chip" "$belt_sim"
run belt-stuck timeout 180 bodynav_hil belt-stuck "$belt_chip" "$belt_sim"
run buttons timeout 180 bodynav_hil buttons "$btn_chip" "$btn_sim"

# udevd, after the tests above (which need none): it makes the /dev/v4l/by-path links, and
# libcamera lists only devices that udev has processed.
mkdir -p /run/udev
/lib/systemd/systemd-udevd --daemon
udevadm trigger --action=add
udevadm settle --timeout=60
echo "HIL-SETUP udev: $(ls /dev/v4l/by-path 2>/dev/null | tr '\n' ' ')"
run v4l2-by-path timeout 180 bodynav_hil v4l2-by-path /dev/v4l/by-path/platform-vivid.0-video-index0 vivid.0

# libcamera on vimc.
libcamera_vimc() {
  modprobe vimc || return 1
  udevadm settle --timeout=60
  sleep 1
  timeout 240 bodynav_hil libcamera-vimc
}
if [ -f /hil/with-libcamera ]; then
  run libcamera-vimc libcamera_vimc
else
  printf 'HIL-BEGIN libcamera-vimc\nnot built with the libcamera backend\nHIL-RESULT libcamera-vimc 77\n'
fi
echo "HIL-DONE after $(cut -d' ' -f1 /proc/uptime) s"
poweroff -f
