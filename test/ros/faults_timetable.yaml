# Passages of the paper's sprung mass every 20 s (simulated): each has 12 s of free decay and its
# 10 s window ends before the next train enters, so every one can be analysed.
passages:
  - {train: paper_sprung_mass, speed: 27.78, time: 1.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 21.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 41.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 61.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 81.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 101.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 121.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 141.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 161.0}
  - {train: paper_sprung_mass, speed: 27.78, time: 181.0}
