# Fault in the closed loop (issue 20): OTS frames delivered out of order for 2 s, 6 s into 12 s of hand-held motion
# without occlusions. tools: mocomp simulate --scenario config/scenarios/faults/ots_out_of_order.yaml
description: "fault: OTS frames delivered out of order for 2 s"
scenario:
  duration_s: 12
  motion: hand-held
  occlusions: []
  faults:
    - {kind: ots-out-of-order, start_s: 6, duration_s: 2.0}
filter:
  acceleration_model: jerk-state
  snap_density: 3
