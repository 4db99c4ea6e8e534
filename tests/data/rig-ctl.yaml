# The nominal (untrained) rig of tests/data/sim-ctl.yaml: its cameras' yaws and 90° over 160 px.
# Enough for the service tests, which need a rig to record with, not accurate guidance.
format: bodynav-rig-1
antisymmetry_error_deg: 0
circular_error_deg: 0
matches_used: 0
cameras:
  - {theta_deg: 0, k_deg_per_px: -0.5625, cx_px: 80, width: 160, height: 120}
  - {theta_deg: 90, k_deg_per_px: -0.5625, cx_px: 80, width: 160, height: 120}
  - {theta_deg: 180, k_deg_per_px: -0.5625, cx_px: 80, width: 160, height: 120}
  - {theta_deg: -90, k_deg_per_px: -0.5625, cx_px: 80, width: 160, height: 120}
H_deg:   # H[i][j] = theta_j - theta_i
  - [0, 90, 180, -90]
  - [-90, 0, 90, 180]
  - [180, -90, 0, 90]
  - [90, 180, -90, 0]
