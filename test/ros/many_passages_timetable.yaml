# 20 passages due together, far ahead: the scheduler's accounting test (bad_input.test) publishes
# them all at once, at most ~max_unanswered in flight.
passages:
  - {train: paper_sprung_mass, speed: 27.78, time: 100.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 101.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 102.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 103.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 104.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 105.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 106.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 107.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 108.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 109.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 110.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 111.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 112.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 113.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 114.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 115.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 116.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 117.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 118.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 119.0}
