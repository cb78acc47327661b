passages:
  - {train: paper_rigid_bar, speed: 27.78, time: 1.0}
