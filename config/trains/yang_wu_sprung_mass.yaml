# Yang & Wu (2001): a sprung mass on a finite suspension (Mv = 5.75 t, kv = 1595 kN/m).
description: "Sprung mass Mv = 5.75 t, kv = 1.595e6 N/m, no damping"
vehicles:
  - type: sprung_mass
    body_mass: 5750
    wheel_mass: 0
    suspension_stiffness: 1.595e6   # N/m
    suspension_damping: 0
