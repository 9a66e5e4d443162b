# mocomp::io: the file formats of sessions and recordings (session folders, YAML, CSV, TUM,
# EuRoC, DIODEM, respiratory traces, arm models) over core only, so that reading a real session
# needs neither the simulator (Bullet) nor the solvers (Ceres, OpenCV). The experiments' configs
# are in sim/config, the calibration formats in calib/io. Never used by core's real-time code.
mocomp_add_library(io
  SOURCES
    src/arm_model_io.cc
    src/calibration_session_io.cc
    src/compensator_config.cc
    src/csv_writer.cc
    src/diodem.cc
    src/estimate_writer.cc
    src/euroc.cc
    src/respiratory_trace.cc
    src/session_io.cc
    src/text_writer.cc
  PUBLIC_DEPS mocomp::core yaml-cpp
  PRIVATE_DEPS Threads::Threads)
