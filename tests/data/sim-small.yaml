# A small simulated board for tests: four 160×120 cameras.
name: sim-small
clock: sim
cameras:
  backend: sim
  devices:
    - {name: front, width: 160, height: 120, yaw_deg: 0, hfov_deg: 90, height_m: 1.45}
    - {name: left, width: 160, height: 120, yaw_deg: 90, hfov_deg: 90, height_m: 1.45}
    - {name: back, width: 160, height: 120, yaw_deg: 180, hfov_deg: 90, height_m: 1.45}
    - {name: right, width: 160, height: 120, yaw_deg: -90, hfov_deg: 90, height_m: 1.45}
belt: {backend: sim, motors: 8}
buttons: {backend: sim, names: [record, mark, home]}
audio: {backend: sim}
sim:
  world: home
  seed: 1
  rate_hz: 10
