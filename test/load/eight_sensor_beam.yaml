# Load test (scripts/load_test.sh): the paper's sprung-mass beam with eight sensors, so one
# simulator at 1 kHz publishes 8 x 2 topics = 16,000 messages per second.
name: load_eight_sensors
description: "Load test: the section 3.1 beam and sprung mass, eight sensors"
gravity: 9.81              # m/s^2
time:
  dt: 0.001                # s
  duration: auto           # until the last wheel has left the beam
integrator:
  type: hht_alpha          # the paper's ABAQUS default
  alpha: -0.05
solver: factor_once
eigen_analysis:
  modes: 5
structure:
  lines:
    - name: beam
      x_start: 0.0         # m
      length: 25.0         # m
      elements: 100
      E: 2.87e9            # Pa
      I: 2.90              # m^4
      mass_per_length: 2303  # kg/m
  supports:
    - {line: beam, x: 0.0, type: pinned}
    - {line: beam, x: 25.0, type: roller}
track:
  rail_line: beam          # the wheels run on the beam itself
train:
  speed: 27.78             # m/s (100 km/h)
  first_axle_x: 0.0        # m: the wheel enters the beam at t = 0
  vehicles:
    - type: sprung_mass
      body_mass: 5750      # kg
      wheel_mass: 0        # kg
      suspension_stiffness: rigid   # kv "infinite"
      suspension_damping: 0         # N s/m
sensors:
  - {name: s1, line: beam, x: 2.778}
  - {name: s2, line: beam, x: 5.556}
  - {name: s3, line: beam, x: 8.333}
  - {name: s4, line: beam, x: 11.111}
  - {name: s5, line: beam, x: 13.889}
  - {name: s6, line: beam, x: 16.667}
  - {name: s7, line: beam, x: 19.444}
  - {name: s8, line: beam, x: 22.222}
