# mocomp::sim: core + Bullet (double precision) + OpenCV. The simulated arm, OTS and experiments.
mocomp_add_library(sim
  SOURCES
    src/calibration_experiment.cc
    src/compensation_link.cc
    src/joint_controller.cc
    src/kinematic_errors.cc
    src/motion_compensation_experiment.cc
    src/ots_model.cc
    src/pose_streams.cc
    src/imu_model.cc
    src/sea_arm.cc
    src/sensor_faults.cc
    src/simulate_overrides.cc
    src/simulated_robot.cc
    src/stereo_ots.cc
    src/target_motion.cc
    src/trace_motion.cc
    src/tracking_experiment.cc
    src/task_space_experiment.cc
  PUBLIC_DEPS mocomp::core
  PRIVATE_DEPS mocomp_bullet ${OpenCV_LIBS})
add_subdirectory(config)
