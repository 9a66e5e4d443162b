# The shipped default of `mocomp simulate --experiment task-space`: the MIRO-like arm of
# DESIGN.md section 6, the paper's rates and noise. Every key is optional in a file of your own;
# `mocomp config` prints this, `mocomp simulate --config FILE` reads one.
robot: default
arm:
  dh:
    - {a_m: 0, alpha_deg: 90, d_m: 0.3105, theta_offset_deg: 0, q_min_deg: -170, q_max_deg: 170}
    - {a_m: 0, alpha_deg: -90, d_m: 0, theta_offset_deg: 0, q_min_deg: -120, q_max_deg: 120}
    - {a_m: 0, alpha_deg: -90, d_m: 0.4, theta_offset_deg: 0, q_min_deg: -170, q_max_deg: 170}
    - {a_m: 0, alpha_deg: 90, d_m: 0, theta_offset_deg: 0, q_min_deg: -120, q_max_deg: 120}
    - {a_m: 0, alpha_deg: 90, d_m: 0.39, theta_offset_deg: 0, q_min_deg: -170, q_max_deg: 170}
    - {a_m: 0, alpha_deg: -90, d_m: 0, theta_offset_deg: 0, q_min_deg: -120, q_max_deg: 120}
    - {a_m: 0, alpha_deg: 0, d_m: 0.078, theta_offset_deg: 0, q_min_deg: -170, q_max_deg: 170}
  links:
    - {mass_kg: 2, com_m: [0, 0, 0.2], inertia_kgm2: [0.018, 0.018, 0.018]}
    - {mass_kg: 2, com_m: [0, 0.1, 0], inertia_kgm2: [0.009666666667, 0.009666666667, 0.009666666667]}
    - {mass_kg: 1.8, com_m: [0, 0, 0.22], inertia_kgm2: [0.0267, 0.0267, 0.0267]}
    - {mass_kg: 1.6, com_m: [0, -0.1, 0], inertia_kgm2: [0.007733333333, 0.007733333333, 0.007733333333]}
    - {mass_kg: 1.2, com_m: [0, 0, 0.2], inertia_kgm2: [0.01701, 0.01701, 0.01701]}
    - {mass_kg: 0.8, com_m: [0, 0.03, 0], inertia_kgm2: [0.001866666667, 0.001866666667, 0.001866666667]}
    - {mass_kg: 0.6, com_m: [0, 0, 0.1], inertia_kgm2: [0.0029, 0.0029, 0.0029]}
  stiffness_nm_per_rad: [15000, 15000, 10000, 10000, 8000, 5000, 5000]
  spring_damping_nms_per_rad: [5, 5, 5, 5, 5, 5, 5]
  motor_inertia_kgm2: [0.6, 0.6, 0.3, 0.3, 0.15, 0.1, 0.1]
  gravity_mps2: [0, 0, -9.81]
controller:
  rate_hz: 3000
  physics_substeps: 2
  bandwidth_hz: 8
  damping_ratio: 0.9
  torque_gain: 1
  integral_hz: 0.5
  torque_sensor_noise_nm: 0.02
ots:
  rate_hz: 60
  latency_s: 0.03
  quality_min: 0.5
  quality_low: 0.8
  noise_lateral: 0.0001
  noise_along: 0.0003
  cameras:
    - [-0.25, 0, 0]
    - [0.25, 0, 0]
bodies:
  robot:
    markers:
      - [0, 0, 0]
      - [0.06, 0, 0]
      - [0, 0.08, 0]
      - [-0.05, -0.04, 0.02]
W_T_B: {translation: [0.15, 0.55, 1.9], rotation_xyzw: [-0.7576301063, -0.113228578, 0.09501005807, 0.6357271428]}
H_T_M: {translation: [0, 0, 0.1], rotation_xyzw: [0, 0, 0, 1]}
q_start_deg: [10, 35, 0, -75, 0, 60, 0]
kinematic_errors:
  perfect_model: false
  dh_length_sigma_m: 0.0005
  dh_angle_sigma_deg: 0.1
  joint_offset_sigma_deg: 0.15
  stiffness_rel_sigma: 0.05
  registration_sigma_m: 0.0002
  registration_sigma_deg: 0.02
observer:
  cutoff_hz: 0.5
  speed_gain_hz_per_mps: 5
  max_cutoff_hz: 4
  lowpass_poles: 2
  characteristic_length_m: 0.1
  history_s: 0.25
  max_jump_m: 0.01
  max_jump_deg: 5.729577951
  hold_after_s: 0.1
ik:
  task_gain: 1
  damping_min: 0.0001
  damping_max: 0.05
  singular_threshold: 0.02
  posture_gain_per_s: 2
  limit_margin_deg: 5.729577951
  max_joint_speed_deg_s: 114.591559
task_space:
  distance_m: 0.1
  direction: [0, 1, 0]
  slow_speed_mps: 0.01
  fast_speed_mps: 0.1
  accel_mps2: 1
  settle_before_s: 2
  hold_after_s: 3
  steady_window_s: 1
  settle_threshold_m: 0.0001
  dropout_start_s: -1
  dropout_duration_s: 0
  log_rate_hz: 300
seed: 1
