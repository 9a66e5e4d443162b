# mocomp::calib: core + Ceres + OpenCV. Robot-world/hand-eye calibration (issue 4).
mocomp_add_library(calib
  SOURCES
    src/pose_pair_calibration.cc
    src/robot_world_hand_eye.cc
  PUBLIC_DEPS mocomp::core
  PRIVATE_DEPS Ceres::ceres ${OpenCV_LIBS})
