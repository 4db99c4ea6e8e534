# The simulated board for `bodynav run` tests: the body walks the world's route by the clock while
# scripted button presses start recording, mark a place, stop, and ask for guidance home.
name: sim-run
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
  seed: 5
  motion: route
  script:
    - {t_s: 0.5, button: record}
    - {t_s: 6.0, button: mark}
    - {t_s: 15.0, button: record}
    - {t_s: 15.5, button: home}
