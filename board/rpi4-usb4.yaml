# Raspberry Pi 4 with four USB cameras (V4L2, named by the USB port they are plugged into, so a
# camera keeps its place across reboots), an 8-motor belt and three buttons on the 40-pin header
# (GPIO character device), and the headphone jack for audio cues.
name: rpi4-usb4
description: Raspberry Pi 4, four USB cameras, 8-motor GPIO belt, 3 buttons, ALSA out
clock: monotonic
cameras:
  backend: v4l2
  fps: 15
  buffers: 4
  sync_tolerance_ms: 35       # USB cameras free-run: half a frame period at 15 fps
  retry_ms: 200               # a camera that drops off the bus is retried, 200 ms doubling to 5 s
  retry_max_ms: 5000
  devices:
    - {name: front, device: /dev/v4l/by-path/platform-fd500000.pcie-pci-0000:01:00.0-usb-0:1.1:1.0-video-index0,
       format: auto, width: 640, height: 480, yaw_deg: 0, hfov_deg: 90, height_m: 1.40}
    - {name: left, device: /dev/v4l/by-path/platform-fd500000.pcie-pci-0000:01:00.0-usb-0:1.2:1.0-video-index0,
       format: auto, width: 640, height: 480, yaw_deg: 90, hfov_deg: 90, height_m: 1.40}
    - {name: back, device: /dev/v4l/by-path/platform-fd500000.pcie-pci-0000:01:00.0-usb-0:1.3:1.0-video-index0,
       format: auto, width: 640, height: 480, yaw_deg: 180, hfov_deg: 90, height_m: 1.40}
    - {name: right, device: /dev/v4l/by-path/platform-fd500000.pcie-pci-0000:01:00.0-usb-0:1.4:1.0-video-index0,
       format: auto, width: 640, height: 480, yaw_deg: -90, hfov_deg: 90, height_m: 1.40}
belt:
  backend: gpiod
  chip: gpiochip0
  motors: 8                   # evenly spaced from straight ahead, counter-clockwise
  lines: [GPIO17, GPIO27, GPIO22, GPIO23, GPIO24, GPIO25, GPIO16, GPIO26]   # through a driver board
  pwm_hz: 200
  watchdog_ms: 0              # the navigator sends a command per change of cue, not per frame
buttons:
  backend: gpiod
  chip: gpiochip0
  names: [record, mark, home]
  lines: [GPIO5, GPIO6, GPIO13]
  active_low: true            # to ground when pressed
  bias: pull-up
  debounce_ms: 30
  long_press_ms: 800
audio:
  backend: alsa
  device: default
  rate_hz: 48000
  voice: auto                 # espeak-ng when installed, else short melodies
storage:
  map_dir: /var/lib/bodynav
