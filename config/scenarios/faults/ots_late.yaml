# Fault in the closed loop (issue 20): OTS frames delivered twice the latency late for 2 s, 6 s into 12 s of hand-held motion
# without occlusions. tools: mocomp simulate --scenario config/scenarios/faults/ots_late.yaml
description: "fault: OTS frames delivered twice the latency late for 2 s"
scenario:
  duration_s: 12
  motion: hand-held
  occlusions: []
  faults:
    - {kind: ots-late, start_s: 6, duration_s: 2.0}
filter:
  acceleration_model: jerk-state
  snap_density: 3
