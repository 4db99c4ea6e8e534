# The simulated board: the same navigator runs on it as on a real unit, with every device backed
# by a rendered world (src/sim). Four 90° cameras around the body, an 8-motor belt, three buttons.
name: sim
description: Simulated wearable unit in a rendered building
clock: sim
cameras:
  backend: sim
  devices:
    - {name: front, width: 640, height: 480, yaw_deg: 0, hfov_deg: 500, height_m: 1.45}
    - {name: left, width: 640, height: 480, yaw_deg: 90, hfov_deg: 90, height_m: 1.45}
    - {name: back, width: 640, height: 480, yaw_deg: 180, hfov_deg: 90, height_m: 1.45}
    - {name: right, width: 640, height: 480, yaw_deg: -90, hfov_deg: 90, height_m: 1.45}
belt:
  backend: sim
  motors: 8            # evenly spaced from straight ahead, counter-clockwise
buttons:
  backend: sim
  names: [record, mark, home]
  long_press_ms: 800
audio:
  backend: sim
storage:
  map_dir: /tmp/bodynav-sim
sim:
  world: office-loop
  seed: 1
  rate_hz: 10
  noise_sigma: 2.0             # sensor read noise, grey levels
  exposure_drift_per_s: 0.04   # auto-exposure wander
  motion_blur: false
  rig_perturbation:            # the true rig is drawn around the nominal one, per seed
    {yaw_deg: 4, pitch_deg: 3, roll_deg: 2, hfov_frac: 0.05, height_m: 0.04}
  script: []                   # scripted button presses: [{t_s: 3.0, button: mark}]
