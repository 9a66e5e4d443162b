# Fault in the closed loop (issue 20): the IMU clock jumps 0.1 s ahead for 1 s, 6 s into 12 s of hand-held motion
# without occlusions. tools: mocomp simulate --scenario config/scenarios/faults/imu_clock_jump_plus.yaml
description: "fault: the IMU clock jumps 0.1 s ahead for 1 s"
scenario:
  duration_s: 12
  motion: hand-held
  occlusions: []
  faults:
    - {kind: imu-clock-jump, start_s: 6, duration_s: 1.0, magnitude: 0.1}
filter:
  acceleration_model: jerk-state
  snap_density: 3
