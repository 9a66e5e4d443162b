# Warnings and sanitizers for every mocomp target, through one interface target.
add_library(mocomp_compile_options INTERFACE)
target_compile_options(mocomp_compile_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Wunused -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2)
if(MOCOMP_WERROR)
  target_compile_options(mocomp_compile_options INTERFACE -Werror)
endif()
if(MOCOMP_SANITIZE)
  target_compile_options(mocomp_compile_options INTERFACE
    -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(mocomp_compile_options INTERFACE -fsanitize=address,undefined)
endif()

# Adds a mocomp library with its public include/ folder and the project's warnings.
function(mocomp_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(mocomp_${name} ${ARG_SOURCES})
  add_library(mocomp::${name} ALIAS mocomp_${name})
  target_include_directories(mocomp_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
  target_link_libraries(mocomp_${name} PUBLIC ${ARG_PUBLIC_DEPS}
    PRIVATE mocomp_compile_options ${ARG_PRIVATE_DEPS})
endfunction()

# Adds one GoogleTest executable per module and registers its tests with CTest.
function(mocomp_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} mocomp_testing GTest::gtest_main
    mocomp_compile_options)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "MOCOMP_SHARED_DIR=${MOCOMP_SHARED_DIR}")
endfunction()
