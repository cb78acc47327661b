# The moving sprung mass of Dong et al. (2023), section 3.1 (rigid suspension: a moving mass).
description: "Sprung mass Mv = 5.75 t on a rigid suspension, no wheel mass"
vehicles:
  - type: sprung_mass
    body_mass: 5750            # kg
    wheel_mass: 0              # kg
    suspension_stiffness: rigid
    suspension_damping: 0      # N s/m
