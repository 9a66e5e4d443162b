arm:
  dh:
  - {a_m: 0, alpha_deg: 90, d_m: 0.3105, q_max_deg: 170, q_min_deg: -170, theta_offset_deg: 0}
  - {a_m: 0, alpha_deg: -90, d_m: 0, q_max_deg: 120, q_min_deg: -120, theta_offset_deg: 0}
  - {a_m: 0, alpha_deg: -90, d_m: 0.4, q_max_deg: 170, q_min_deg: -170, theta_offset_deg: 0}
  - {a_m: 0, alpha_deg: 90, d_m: 0, q_max_deg: 120, q_min_deg: -120, theta_offset_deg: 0}
  - {a_m: 0, alpha_deg: 90, d_m: 0.39, q_max_deg: 170, q_min_deg: -170, theta_offset_deg: 0}
  - {a_m: 0, alpha_deg: -90, d_m: 0, q_max_deg: 120, q_min_deg: -120, theta_offset_deg: 0}
  - {a_m: 0, alpha_deg: 0, d_m: 0.078, q_max_deg: 170, q_min_deg: -170, theta_offset_deg: 0}
  gravity_mps2: [0, 0, -9.81]
  links:
  - com_m: [0, 0, 0.2]
    inertia_kgm2: [0.018, 0.018, 0.018]
    mass_kg: 2
  - com_m: [0, 0.1, 0]
    inertia_kgm2: [0.009666666667, 0.009666666667, 0.009666666667]
    mass_kg: 2
  - com_m: [0, 0, 0.22]
    inertia_kgm2: [0.0267, 0.0267, 0.0267]
    mass_kg: 1.8
  - com_m: [0, -0.1, 0]
    inertia_kgm2: [0.007733333333, 0.007733333333, 0.007733333333]
    mass_kg: 1.6
  - com_m: [0, 0, 0.2]
    inertia_kgm2: [0.01701, 0.01701, 0.01701]
    mass_kg: 1.2
  - com_m: [0, 0.03, 0]
    inertia_kgm2: [0.001866666667, 0.001866666667, 0.001866666667]
    mass_kg: 0.8
  - com_m: [0, 0, 0.1]
    inertia_kgm2: [0.0029, 0.0029, 0.0029]
    mass_kg: 0.6
  motor_inertia_kgm2: [0.6, 0.6, 0.3, 0.3, 0.15, 0.1, 0.1]
  spring_damping_nms_per_rad: [5, 5, 5, 5, 5, 5, 5]
  stiffness_nm_per_rad: [15000, 15000, 10000, 10000, 8000, 5000, 5000]
