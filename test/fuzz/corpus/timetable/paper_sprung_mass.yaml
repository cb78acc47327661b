# One passage of the paper's sprung mass, 1 s after the scheduler starts (simulated time).
passages:
  - {train: paper_sprung_mass, speed: 27.78, time: 1.0}   # speed m/s, time s
