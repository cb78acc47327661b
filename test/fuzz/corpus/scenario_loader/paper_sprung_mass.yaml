# Dong et al. (2023), section 3.1: a moving sprung mass on a simply supported beam.
# kv "infinite" and Mw = 0 make it an equivalent moving mass, as in the paper's analytical
# (first-mode) solution. Runs from the vehicle's entry until it has left the beam.
name: paper_sprung_mass
description: "Sprung mass (Mv = 5.75 t, rigid suspension) at 27.78 m/s over a 25 m simply supported beam"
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
  - {name: midspan, line: beam, x: 12.5}
