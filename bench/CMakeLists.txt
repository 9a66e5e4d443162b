# Google Benchmark programs. Speed figures come from here, never from timed unit tests.
add_executable(closed_loop_bench closed_loop_bench.cc)
target_link_libraries(closed_loop_bench PRIVATE mocomp::sim mocomp::core benchmark::benchmark
  mocomp_compile_options)

add_executable(ots_imu_ekf_bench ots_imu_ekf_bench.cc)
target_link_libraries(ots_imu_ekf_bench PRIVATE mocomp::io mocomp::offline mocomp::sim mocomp::core
  benchmark::benchmark mocomp_compile_options)

add_executable(motion_compensation_bench motion_compensation_bench.cc)
target_link_libraries(motion_compensation_bench PRIVATE mocomp::sim mocomp::core
  benchmark::benchmark mocomp_compile_options)

add_executable(calibration_bench calibration_bench.cc)
target_link_libraries(calibration_bench PRIVATE mocomp::calib mocomp::sim mocomp::core
  benchmark::benchmark mocomp_compile_options)

add_executable(smoother_bench smoother_bench.cc)
target_link_libraries(smoother_bench PRIVATE mocomp::calib mocomp::sim mocomp::core
  benchmark::benchmark mocomp_compile_options)

add_executable(live_server_bench live_server_bench.cc)
target_link_libraries(live_server_bench PRIVATE mocomp::net mocomp::sim mocomp::core
  benchmark::benchmark Threads::Threads mocomp_compile_options)

# Not a benchmark: the one-hour soak of issue 20 (build/bench/soak [--minutes 60]).
add_executable(soak soak.cc)
target_link_libraries(soak PRIVATE mocomp::sim mocomp::core mocomp_compile_options)

# Not a benchmark: the learning curves of suggested against random calibration poses (issue 23).
add_executable(pose_suggestion_study pose_suggestion_study.cc)
target_link_libraries(pose_suggestion_study PRIVATE mocomp::calib mocomp::sim mocomp::core
  mocomp_compile_options)

# Not a benchmark: the coverage of the calibrations' sigmas over seeds (issue 23).
add_executable(calibration_coverage_study calibration_coverage_study.cc)
target_link_libraries(calibration_coverage_study PRIVATE mocomp::calib mocomp::sim mocomp::core
  mocomp_compile_options)
