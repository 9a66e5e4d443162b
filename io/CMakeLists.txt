# mocomp::io: the file formats (YAML configs, CSV, JSON summaries) in one place, for the tools
# and the bindings. Never used by core's real-time code.
mocomp_add_library(io
  SOURCES
    src/calibration_io.cc
    src/csv_writer.cc
    src/diodem.cc
    src/estimate_writer.cc
    src/euroc.cc
    src/scenario_config.cc
    src/session_io.cc
    src/tabb.cc
    src/text_writer.cc
    src/yaml_config.cc
  PUBLIC_DEPS mocomp::calib mocomp::sim mocomp::core
  PRIVATE_DEPS yaml-cpp Threads::Threads)
