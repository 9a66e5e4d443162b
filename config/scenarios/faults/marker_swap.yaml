# Fault in the closed loop (issue 20): markers 0 and 1 swapped (mislabelled) for 1 s, 6 s into 12 s of hand-held motion
# without occlusions. tools: mocomp simulate --scenario config/scenarios/faults/marker_swap.yaml
description: "fault: markers 0 and 1 swapped (mislabelled) for 1 s"
scenario:
  duration_s: 12
  motion: hand-held
  occlusions: []
  faults:
    - {kind: marker-swap, start_s: 6, duration_s: 1.0}
filter:
  acceleration_model: jerk-state
  snap_density: 3
