# Fault in the closed loop (issue 20): the IMU stream stops for 500 ms, 6 s into 12 s of hand-held motion
# without occlusions. tools: mocomp simulate --scenario config/scenarios/faults/imu_dropout_500ms.yaml
description: "fault: the IMU stream stops for 500 ms"
scenario:
  duration_s: 12
  motion: hand-held
  occlusions: []
  faults:
    - {kind: imu-dropout, start_s: 6, duration_s: 0.5}
filter:
  acceleration_model: jerk-state
  snap_density: 3
