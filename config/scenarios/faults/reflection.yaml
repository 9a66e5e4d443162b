# Fault in the closed loop (issue 20): a reflection takes marker 0 20 mm off for 2 s, 6 s into 12 s of hand-held motion
# without occlusions. tools: mocomp simulate --scenario config/scenarios/faults/reflection.yaml
description: "fault: a reflection takes marker 0 20 mm off for 2 s"
scenario:
  duration_s: 12
  motion: hand-held
  occlusions: []
  faults:
    - {kind: reflection, start_s: 6, duration_s: 2.0, magnitude: 0.02}
filter:
  acceleration_model: jerk-state
  snap_density: 3
