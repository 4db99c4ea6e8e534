# A simulated board for the scenario test: four 320×240 cameras.
name: sim-320
clock: sim
cameras:
  backend: sim
  devices:
    - {name: front, width: 320, height: 240, yaw_deg: 0, hfov_deg: 90, height_m: 1.45}
    - {name: left, width: 320, height: 240, yaw_deg: 90, hfov_deg: 90, height_m: 1.45}
    - {name: back, width: 320, height: 240, yaw_deg: 180, hfov_deg: 90, height_m: 1.45}
    - {name: right, width: 320, height: 240, yaw_deg: -90, hfov_deg: 90, height_m: 1.45}
belt: {backend: sim, motors: 8}
buttons: {backend: sim, names: [record, mark, home]}
audio: {backend: sim}
sim:
  world: home
  seed: 1
  rate_hz: 10
