# Warnings and sanitizers for every mocomp target, through one interface target.
include(GNUInstallDirs)
set(MOCOMP_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/mocomp)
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
  # Under ASan, Eigen switches to its hand-made aligned allocator (Memory.h tests
  # __SANITIZE_ADDRESS__), while Debian's libceres was built with malloc: a matrix allocated on
  # one side and freed on the other is "free on address which was not malloc()-ed". One
  # allocator for every Eigen instantiation: glibc's malloc, 16-byte aligned on x86-64.
  target_compile_definitions(mocomp_compile_options INTERFACE EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(MOCOMP_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "MOCOMP_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Coverage for libFuzzer in every mocomp library; the fuzz targets link -fsanitize=fuzzer.
  target_compile_options(mocomp_compile_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

# Adds a mocomp library with its public include/ folder and the project's warnings, and
# installs it as the package component `name` (cmake/MocompInstall.cmake): the library, its
# headers under include/mocomp/ and its exported target mocomp::name.
function(mocomp_add_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(mocomp_${name} ${ARG_SOURCES})
  add_library(mocomp::${name} ALIAS mocomp_${name})
  set_target_properties(mocomp_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(mocomp_${name} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(mocomp_${name} PUBLIC ${ARG_PUBLIC_DEPS}
    PRIVATE mocomp_compile_options ${ARG_PRIVATE_DEPS})
  install(TARGETS mocomp_${name} EXPORT mocomp_${name}_targets
    ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ${name}
    LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT ${name})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
    COMPONENT ${name})
  install(EXPORT mocomp_${name}_targets NAMESPACE mocomp:: FILE mocomp_${name}_targets.cmake
    DESTINATION ${MOCOMP_INSTALL_CMAKEDIR} COMPONENT ${name})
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
