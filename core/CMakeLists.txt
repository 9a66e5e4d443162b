# mocomp::core: Eigen only. Real-time code: no I/O, no allocation per step.
mocomp_add_library(core
  SOURCES
    src/adaptive_velocity_filter.cc
    src/arm_model.cc
    src/delayed_state_buffer.cc
    src/differential_ik.cc
    src/displacement_observer.cc
    src/ekf_model.cc
    src/marker_noise_model.cc
    src/imu_rate_compensator.cc
    src/motion_compensation.cc
    src/motion_bank.cc
    src/motion_predictor.cc
    src/ots_imu_ekf.cc
    src/point_set_fit.cc
    src/process_noise_scale.cc
    src/pose_trajectory.cc
    src/repeated_stamps.cc
    src/robot_state_history.cc
    src/safety_supervisor.cc
    src/se3.cc
    src/se3_lowpass.cc
    src/serial_chain.cc
    src/task_space_controller.cc
    src/tracking_estimate.cc
    src/tracking_session.cc
  PUBLIC_DEPS Eigen3::Eigen)
