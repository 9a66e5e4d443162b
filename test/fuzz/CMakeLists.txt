# Fuzz targets of every reader (issue 20). With MOCOMP_FUZZ=ON (clang) they are libFuzzer
# programs (scripts/fuzz.sh runs them); otherwise each replays its corpus and the inputs that
# once failed, as a CTest test of every build.
add_library(mocomp_fuzz_targets STATIC fuzz_targets.cc)
target_link_libraries(mocomp_fuzz_targets PUBLIC mocomp::io mocomp::net mocomp::sim_config
  PRIVATE mocomp_compile_options)

# One Fuzz_NAME in fuzz_targets.h for each.
set(MOCOMP_FUZZ_NAMES session_config session_imu session_ots tum euroc_imu euroc_vicon
  diodem_omc diodem_imu calibration_config calibration_samples calibration_ots scenario_yaml
  task_space_yaml arm_model_yaml respiratory_trace igtl_messages compensator_config)
set(MOCOMP_FUZZ_NAMES ${MOCOMP_FUZZ_NAMES} PARENT_SCOPE)

foreach(name ${MOCOMP_FUZZ_NAMES})
  if(MOCOMP_FUZZ)
    add_executable(fuzz_${name} fuzz_entry.cc)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
    set(replay_args -runs=0)
  else()
    add_executable(fuzz_${name} fuzz_entry.cc replay_main.cc)
    set(replay_args)
  endif()
  target_compile_definitions(fuzz_${name} PRIVATE MOCOMP_FUZZ_TARGET=${name})
  target_link_libraries(fuzz_${name} PRIVATE mocomp_fuzz_targets mocomp_compile_options)
  set(inputs ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
    list(APPEND inputs ${CMAKE_CURRENT_SOURCE_DIR}/crashes/${name})
  endif()
  add_test(NAME fuzz_replay_${name} COMMAND fuzz_${name} ${replay_args} ${inputs})
  set_tests_properties(fuzz_replay_${name} PROPERTIES TIMEOUT 120)
endforeach()
