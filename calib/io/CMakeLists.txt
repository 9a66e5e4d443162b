# mocomp::calib_io: calibration sessions, pose-pair data sets and the calibration results'
# YAML, beside the solvers whose problems and summaries they read and write.
mocomp_add_library(calib_io
  SOURCES
    src/calibration_io.cc
    src/tabb.cc
  PUBLIC_DEPS mocomp::calib mocomp::io)
