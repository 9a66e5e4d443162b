# Fault in the closed loop (issue 20): a 0.2 s burst of NaN markers, 6 s into 12 s of hand-held motion
# without occlusions. tools: mocomp simulate --scenario config/scenarios/faults/ots_nan.yaml
description: "fault: a 0.2 s burst of NaN markers"
scenario:
  duration_s: 12
  motion: hand-held
  occlusions: []
  faults:
    - {kind: ots-nan, start_s: 6, duration_s: 0.2}
filter:
  acceleration_model: jerk-state
  snap_density: 3
