# Installation (issue 25): `cmake --install build --prefix P` gives P/lib/libmocomp_*.a, the
# headers under P/include/mocomp/, P/bin/mocomp, the relocatable CMake package
# P/lib/cmake/mocomp (components core, io, net, calib, calib_io, sim, sim_config) and
# P/lib/pkgconfig/mocomp-core.pc. The libraries are static and position-independent: mocomp
# has no stable ABI yet (0.x), a robot controller links what it uses into one binary that needs
# no library path at run time, and the Python extension is built from the same objects.
include(CMakePackageConfigHelpers)

# The static libraries name these in their link interface (link-only): they go with core and sim.
install(TARGETS mocomp_compile_options EXPORT mocomp_core_targets)
install(TARGETS mocomp_bullet EXPORT mocomp_sim_targets)
install(TARGETS mocomp_openigtlink EXPORT mocomp_net_targets)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/mocompConfig.cmake.in
  ${CMAKE_BINARY_DIR}/mocompConfig.cmake INSTALL_DESTINATION ${MOCOMP_INSTALL_CMAKEDIR})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/mocompConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/mocompConfig.cmake ${CMAKE_BINARY_DIR}/mocompConfigVersion.cmake
  DESTINATION ${MOCOMP_INSTALL_CMAKEDIR} COMPONENT core)

configure_file(${CMAKE_CURRENT_LIST_DIR}/mocomp-core.pc.in ${CMAKE_BINARY_DIR}/mocomp-core.pc @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/mocomp-core.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig
  COMPONENT core)

# A Debian package of all of it (`cpack -G DEB` in the build folder). The run-time libraries
# come from dpkg-shlibdeps; the -dev packages are what the CMake package's find_dependency needs.
set(CPACK_PACKAGE_NAME mocomp)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_CONTACT "mocomp developers <mocomp@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "Accurate robotic motion compensation: OTS/IMU tracking, calibration, control (C++ library and tool)")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libeigen3-dev (>= 3.4), libyaml-cpp-dev, libfast-float-dev, libceres-dev (>= 2.1), libopencv-dev (>= 4.6), libbullet-dev (>= 3.24), libbullet-extras-dev, libopenigtlink-dev, pkg-config")
set(CPACK_GENERATOR DEB)
include(CPack)
