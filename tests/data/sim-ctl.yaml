# The simulated board for the service tests (control socket, watchdog): four small cameras, the body
# walks the home world's route by the clock, and a scripted press starts recording at 0.5 s so
# there are nodes to mark and guide to.
name: sim-ctl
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
  seed: 3
  motion: route
  script:
    - {t_s: 0.5, button: record}
