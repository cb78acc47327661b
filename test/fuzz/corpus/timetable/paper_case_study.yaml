# One passage of the paper's case-study train at 60 km/h, 1 s after the scheduler starts.
passages:
  - {train: paper_case_study_train, speed_kmh: 60, time: 1.0}
