# GoogleTest suites, one executable per module, and the end-to-end tests of the CLI.
add_library(mocomp_testing STATIC testing/mocomp_testing.cc)
target_include_directories(mocomp_testing PUBLIC testing)
target_link_libraries(mocomp_testing PUBLIC mocomp::core GTest::gtest PRIVATE mocomp_compile_options)

file(GLOB MOCOMP_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/test/*_test.cc)
mocomp_add_test(core_test SOURCES ${MOCOMP_CORE_TESTS} DEPS mocomp::core)

file(GLOB MOCOMP_OFFLINE_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/offline/test/*_test.cc)
mocomp_add_test(offline_test SOURCES ${MOCOMP_OFFLINE_TESTS} DEPS mocomp::offline)

file(GLOB MOCOMP_SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim/test/*_test.cc)
mocomp_add_test(sim_test SOURCES ${MOCOMP_SIM_TESTS} DEPS mocomp::sim mocomp::offline)

file(GLOB MOCOMP_IO_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/io/test/*_test.cc)
mocomp_add_test(io_test SOURCES ${MOCOMP_IO_TESTS} DEPS mocomp::io mocomp::offline)
target_compile_definitions(io_test PRIVATE MOCOMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# Reading a session needs neither the simulator nor the solvers: io_test, which reads and writes
# session folders, must not load Bullet, Ceres or OpenCV.
add_test(NAME io_links_core_only
  COMMAND ${CMAKE_COMMAND} -DBINARY=$<TARGET_FILE:io_test> -P ${CMAKE_SOURCE_DIR}/cmake/CheckNoSolverLibraries.cmake)

# The README's picture of the targets is CMake's (generated; it must not drift from the build).
if(Python3_Interpreter_FOUND)
  add_test(NAME readme_target_graph
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/docs/target_graph.py
      --configure ${CMAKE_SOURCE_DIR} --check ${CMAKE_SOURCE_DIR}/README.md)
endif()

file(GLOB MOCOMP_NET_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/net/test/*_test.cc)
mocomp_add_test(net_test SOURCES ${MOCOMP_NET_TESTS} DEPS mocomp::net mocomp::offline)

file(GLOB MOCOMP_SIM_CONFIG_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim/config/test/*_test.cc)
mocomp_add_test(sim_config_test SOURCES ${MOCOMP_SIM_CONFIG_TESTS} DEPS mocomp::sim_config)
target_compile_definitions(sim_config_test PRIVATE MOCOMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

file(GLOB MOCOMP_CALIB_IO_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/calib/io/test/*_test.cc)
mocomp_add_test(calib_io_test SOURCES ${MOCOMP_CALIB_IO_TESTS} DEPS mocomp::calib_io)
target_compile_definitions(calib_io_test PRIVATE MOCOMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The installed package as another project uses it (issue 25).
if(TARGET mocomp)
  add_test(NAME install_and_consume
    COMMAND bash ${CMAKE_SOURCE_DIR}/test/install/check_install.sh ${CMAKE_BINARY_DIR}
      ${CMAKE_SOURCE_DIR})
  # The two longest tests start first, so that the short ones fill the other core beside them.
  set_tests_properties(install_and_consume PROPERTIES TIMEOUT 600 COST 500)
endif()

# The pytest suite (bindings, plots, end-to-end CLI) runs as one CTest test: 4-5 min on the
# development machine, 13.5 min on a day its host ran 3.7 times slower; the timeout is for hangs.
if(Python3_Interpreter_FOUND AND TARGET mocomp AND TARGET _mocomp)
  add_test(NAME pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs ${CMAKE_SOURCE_DIR}/test/python)
  set_tests_properties(pytest PROPERTIES
    ENVIRONMENT "MOCOMP_BIN=$<TARGET_FILE:mocomp>;MOCOMP_SHARED_DIR=${MOCOMP_SHARED_DIR};PYTHONPATH=${CMAKE_SOURCE_DIR}/python"
    TIMEOUT 1800 COST 1000)
endif()

file(GLOB MOCOMP_CALIB_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/calib/test/*_test.cc)
mocomp_add_test(calib_test SOURCES ${MOCOMP_CALIB_TESTS} DEPS mocomp::calib mocomp::sim Ceres::ceres)
add_subdirectory(fuzz)
