# A program of another project that uses an installed mocomp (issue 25): configure it with
#   cmake -S examples/cpp -B /tmp/consumer -DCMAKE_PREFIX_PATH=/path/to/mocomp/prefix
# It needs the core and io components only, so neither Bullet nor Ceres nor OpenCV.
cmake_minimum_required(VERSION 3.22)
project(mocomp_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(mocomp 0.1 REQUIRED COMPONENTS core io)

add_executable(track_session track_session.cc)
target_link_libraries(track_session PRIVATE mocomp::core mocomp::io)
