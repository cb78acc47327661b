# Dong et al. (2023), section 3.2: a suspended rigid bar (bounce and pitch) on two wheels
# crossing a simply supported beam. Yang & Wu's original uses E = 29.43 GPa (f1 = 4.64 Hz);
# the paper gives 2.943 GPa (f1 = 1.47 Hz), which is what this file follows.
name: paper_rigid_bar
description: "Rigid bar (Mv = 540 t, Iv = 13800 t m^2, axle spacing 17.5 m) at 27.78 m/s over a 30 m beam"
gravity: 9.81
time:
  dt: 0.001                # s
  duration: auto           # until the rear wheel has left the beam
integrator:
  type: hht_alpha
  alpha: -0.05
solver: factor_once
eigen_analysis:
  modes: 5
structure:
  lines:
    - name: beam
      x_start: 0.0
      length: 30.0         # m
      elements: 60
      E: 2.943e9           # Pa
      I: 8.65              # m^4
      mass_per_length: 36000   # kg/m (36 t/m)
  supports:
    - {line: beam, x: 0.0, type: pinned}
    - {line: beam, x: 30.0, type: roller}
track:
  rail_line: beam
train:
  speed: 27.78             # m/s
  first_axle_x: 0.0        # m: the front wheel enters at t = 0; the rear one 17.5 m behind, on ground
  vehicles:
    - type: rigid_bar
      body_mass: 540000        # kg
      pitch_inertia: 1.38e7    # kg m^2 (13 800 t m^2)
      wheel_mass: 0            # kg
      axle_spacing: 17.5       # m
      suspension_stiffness: rigid
      suspension_damping: 0
sensors:
  - {name: midspan, line: beam, x: 15.0}
