# One sprung mass over the small 3D bridge (solid_bridge.test), 1 s after the scheduler starts.
passages:
  - {train: yang_wu_sprung_mass, speed: 20.0, time: 1.0}   # speed m/s, time s
