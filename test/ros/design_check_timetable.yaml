# One HSLM-A1 passage (a library train, config/trains/hslm_a1.yaml) at 240 km/h, 1 s after the
# scheduler starts (simulated time), for design_check.test.
passages:
  - {train: hslm_a1, speed: 66.6666666667, time: 1.0}   # speed m/s, time s
