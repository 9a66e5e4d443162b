robot: default
bodies:
  robot:
    markers:
      - [0, 0, 0]
      - [0.06, 0, 0]
      - [0, 0.08, 0]
      - [-0.05, -0.04, 0.02]
ots:
  noise_lateral: 0.0001
  noise_along: 0.0003
  quality_min: 0.5
  cameras:
    - [-0.25, 0, 0]
    - [0.25, 0, 0]
