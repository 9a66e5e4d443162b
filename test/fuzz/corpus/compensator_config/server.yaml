bodies:
  target:
    markers:
      - [0.05, 0, 0]
      - [-0.03, 0.06, 0]
      - [-0.04, -0.05, 0.01]
      - [0, 0.01, 0.07]
ots:
  rate_hz: 60
  latency_s: 0.03
  quality_min: 0.5
  noise_lateral: 0.000100270702136
  noise_along: 0.000330244232441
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
W_g: [-0.959479320397, 9.16723199755, 3.35817762139]
O_T_U: {translation: [0.01, -0.02, -0.015], rotation_xyzw: [0, 0, 0.707106781187, 0.707106781187]}
compensator:
  mode: predictive
  command_cutoff_hz: 10
  predictive_cutoff_hz: 4
  arm_delay_s: 0
  adaptive_velocity: true
  adaptive_velocity_gain: 0.95
  velocity_noise_mps: 0.006
supervisor:
  max_time_without_frame_s: 0.25
  max_sigma_p_m: 0.002
  max_jump_m: 0.005
  workspace_center_m: [-0.543397162346, 0.698318548931, 1.95150008564]
  workspace_half_extent_m: [1000, 1000, 1000]
  max_speed_mps: 0.5
  max_accel_mps2: 5
  max_rate_radps: 2
  max_angular_accel_radps2: 20
  resume_after_s: 0.2
O_T_M_des: {translation: [0, 0, 0.15], rotation_xyzw: [0, 0, 0, 1]}
