# The `mocomp` command: one executable with subcommands (CLI11).
add_executable(mocomp
  src/calibrate_command.cc
  src/live_commands.cc
  src/live_simulate_report.cc
  src/main.cc
  src/motion_compensation_report.cc
  src/predict_command.cc
  src/remote_compensation_link.cc
  src/report_util.cc
  src/simulate_command.cc
  src/subprocess.cc
  src/suggest_poses.cc
  src/task_space_report.cc
  src/tracking_commands.cc
  src/tracking_report.cc)
target_include_directories(mocomp PRIVATE src)
target_link_libraries(mocomp PRIVATE mocomp::sim_config mocomp::calib_io mocomp::io mocomp::offline mocomp::calib
  mocomp::sim mocomp::net mocomp::core CLI11::CLI11
  nlohmann_json::nlohmann_json mocomp_compile_options)
target_compile_definitions(mocomp PRIVATE
  MOCOMP_PYTHON_EXECUTABLE="${Python3_EXECUTABLE}"
  MOCOMP_PYTHON_DIR="${CMAKE_SOURCE_DIR}/python"
  MOCOMP_VERSION="${PROJECT_VERSION}")
install(TARGETS mocomp RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT tools)
