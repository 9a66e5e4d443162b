# GoogleTest suites, one executable per module, and the end-to-end tests of the CLI.
add_library(mocomp_testing STATIC testing/mocomp_testing.cc)
target_include_directories(mocomp_testing PUBLIC testing)
target_link_libraries(mocomp_testing PUBLIC mocomp::core GTest::gtest PRIVATE mocomp_compile_options)

file(GLOB MOCOMP_CORE_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/core/test/*_test.cc)
mocomp_add_test(core_test SOURCES ${MOCOMP_CORE_TESTS} DEPS mocomp::core)

file(GLOB MOCOMP_SIM_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/sim/test/*_test.cc)
mocomp_add_test(sim_test SOURCES ${MOCOMP_SIM_TESTS} DEPS mocomp::sim)

file(GLOB MOCOMP_IO_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/io/test/*_test.cc)
mocomp_add_test(io_test SOURCES ${MOCOMP_IO_TESTS} DEPS mocomp::io)
target_compile_definitions(io_test PRIVATE MOCOMP_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The pytest suite (bindings, plots, end-to-end CLI) runs as one CTest test.
if(Python3_Interpreter_FOUND)
  add_test(NAME pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -rs ${CMAKE_SOURCE_DIR}/test/python)
  set_tests_properties(pytest PROPERTIES
    ENVIRONMENT "MOCOMP_BIN=$<TARGET_FILE:mocomp>;MOCOMP_SHARED_DIR=${MOCOMP_SHARED_DIR};PYTHONPATH=${CMAKE_SOURCE_DIR}/python"
    TIMEOUT 900)
endif()

file(GLOB MOCOMP_CALIB_TESTS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/calib/test/*_test.cc)
mocomp_add_test(calib_test SOURCES ${MOCOMP_CALIB_TESTS} DEPS mocomp::calib mocomp::sim Ceres::ceres)
