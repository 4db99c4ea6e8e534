# Raspberry Pi 5 with two CSI cameras (libcamera: the Pi's ISP gives a YUV stream whose luma plane
# is used directly), an 8-motor belt and three buttons on the 40-pin header, ALSA out over USB audio.
# Two cameras, ahead and behind, each with a wide lens.
name: rpi5-csi
description: Raspberry Pi 5, two CSI cameras through libcamera, 8-motor GPIO belt, 3 buttons, ALSA out
clock: monotonic
cameras:
  backend: libcamera
  buffers: 4
  sync_tolerance_ms: 20
  timeout_ms: 2000
  devices:
    # libcamera ids (`cam -l` lists them); the camera's place on the body comes from its port
    - {name: front, id: "/base/axi/pcie@120000/rp1/i2c@88000/imx708@1a", width: 640, height: 480,
       yaw_deg: 0, hfov_deg: 120, height_m: 1.40}
    - {name: back, id: "/base/axi/pcie@120000/rp1/i2c@80000/imx708@1a", width: 640, height: 480,
       yaw_deg: 180, hfov_deg: 120, height_m: 1.40}
belt:
  backend: gpiod
  chip: pinctrl-rp1            # the header's GPIO controller, by label (its number varies by kernel)
  motors: 8
  lines: [GPIO17, GPIO27, GPIO22, GPIO23, GPIO24, GPIO25, GPIO16, GPIO26]
  pwm_hz: 200
  watchdog_ms: 0              # the navigator sends a command per change of cue, not per frame
buttons:
  backend: gpiod
  chip: pinctrl-rp1
  names: [record, mark, home]
  lines: [GPIO5, GPIO6, GPIO13]
  active_low: true
  bias: pull-up
  debounce_ms: 30
  long_press_ms: 800
audio:
  backend: alsa
  device: default
  voice: auto
storage:
  map_dir: /var/lib/bodynav
