# mocomp::calib: core + Ceres + OpenCV. Robot-world/hand-eye calibration, the windowed smoother
# and its cross-check of the EKF.
mocomp_add_library(calib
  SOURCES
    src/imu_preintegration.cc
    src/pose_pair_calibration.cc
    src/pose_suggestion.cc
    src/quaternion_manifold.cc
    src/rotation_spread.cc
    src/chain_covariance.cc
    src/state_normal_equations.cc
    src/cross_validation.cc
    src/tangent_covariance.cc
    src/robot_world_hand_eye.cc
    src/robot_world_hand_eye_summary.cc
    src/smoother_factors.cc
    src/target_calibration.cc
    src/target_bootstrap.cc
    src/target_calibration_problem.cc
    src/time_offset_calibration.cc
    src/tracking_cross_check.cc
    src/windowed_smoother.cc
  PUBLIC_DEPS mocomp::core mocomp::offline Ceres::ceres  # the residuals' public headers are Ceres cost functions
  PRIVATE_DEPS ${OpenCV_LIBS} Threads::Threads)
add_subdirectory(io)
