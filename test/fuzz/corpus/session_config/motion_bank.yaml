bodies:
  target:
    markers:
      - [0.05, 0, 0]
      - [-0.03, 0.06, 0]
      - [-0.04, -0.05, 0.01]
      - [0, 0.01, 0.07]
ots:
  rate_hz: 60
  latency_s: 0
  quality_min: 0.5
  noise_lateral: 0.000103552846058
  noise_along: 0.000290002147874
  cameras:
    - [-0.7, 0, 0]
    - [0.7, 0, 0]
imu:
  rate_hz: 500
  gyro_noise_density: 0.00087
  accel_noise_density: 0.02
  gyro_bias_walk: 3.5e-05
  accel_bias_walk: 0.0002
filter:
  acceleration_model: jerk-state
  jerk_density: 0.5
  snap_density: 3
  motion_bank: [imu-input, acceleration-state:30, jerk-state:3]
  bank_switch_probability: 0.05
W_g: [-0.959479320397, 9.16723199755, 3.35817762139]
O_T_U: {translation: [0.01, -0.02, -0.015], rotation_xyzw: [0, 0, 0.707106781187, 0.707106781187]}
