# All third-party packages come from Debian (see scripts/setup.sh).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres 2.1 REQUIRED)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core calib3d)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)

# Bullet in double precision: Debian ships the *-float64 libraries with their own .pc file.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET_F64 REQUIRED IMPORTED_TARGET bullet-float64)
add_library(mocomp_bullet INTERFACE)
target_link_libraries(mocomp_bullet INTERFACE PkgConfig::BULLET_F64)
target_compile_definitions(mocomp_bullet INTERFACE BT_USE_DOUBLE_PRECISION)

# OpenIGTLink 1.11 from Debian (the live server, net/): an old-style config file without targets,
# wrapped here in one.
# (no version file: the version is checked from the variables it sets).
find_package(OpenIGTLink REQUIRED HINTS /usr/lib/openigtlink)
if(OpenIGTLink_VERSION_MAJOR LESS 1 OR
   (OpenIGTLink_VERSION_MAJOR EQUAL 1 AND OpenIGTLink_VERSION_MINOR LESS 11))
  message(FATAL_ERROR "OpenIGTLink 1.11 or later needed, found "
    "${OpenIGTLink_VERSION_MAJOR}.${OpenIGTLink_VERSION_MINOR}")
endif()
add_library(mocomp_openigtlink INTERFACE)
find_library(MOCOMP_OPENIGTLINK_LIBRARY NAMES OpenIGTLink HINTS ${OpenIGTLink_LIBRARY_DIRS} REQUIRED)
target_include_directories(mocomp_openigtlink SYSTEM INTERFACE ${OpenIGTLink_INCLUDE_DIRS})
target_link_libraries(mocomp_openigtlink INTERFACE ${MOCOMP_OPENIGTLINK_LIBRARY})

if(MOCOMP_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(MOCOMP_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
endif()

# The Python that runs the plots and the pytest suite: the project's venv when it exists.
if(EXISTS ${CMAKE_SOURCE_DIR}/.venv/bin/python)
  set(Python3_EXECUTABLE ${CMAKE_SOURCE_DIR}/.venv/bin/python CACHE FILEPATH "Python")
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)

# Where the shared real recordings live; tests that need them say so when it is absent.
set(MOCOMP_SHARED_DIR ${CMAKE_SOURCE_DIR}/../shared CACHE PATH "The shared/ folder with data/real")
