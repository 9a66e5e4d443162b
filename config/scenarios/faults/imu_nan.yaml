# Fault in the closed loop (issue 20): a 50 ms burst of NaN IMU samples, 6 s into 12 s of hand-held motion
# without occlusions. tools: mocomp simulate --scenario config/scenarios/faults/imu_nan.yaml
description: "fault: a 50 ms burst of NaN IMU samples"
scenario:
  duration_s: 12
  motion: hand-held
  occlusions: []
  faults:
    - {kind: imu-nan, start_s: 6, duration_s: 0.05}
filter:
  acceleration_model: jerk-state
  snap_density: 3
