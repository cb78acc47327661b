# The moving suspended rigid bar of Dong et al. (2023), section 3.2.
description: "Rigid bar Mv = 540 t, Iv = 13 800 t m^2, two wheels 17.5 m apart, rigid suspensions"
vehicles:
  - type: rigid_bar
    body_mass: 540000          # kg
    pitch_inertia: 1.38e7      # kg m^2
    wheel_mass: 0              # kg
    axle_spacing: 17.5         # m
    suspension_stiffness: rigid
    suspension_damping: 0
