# The pybind11 extension mocomp._mocomp behind the Python package in python/mocomp.
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(_mocomp NO_EXTRAS src/module.cc src/core_bindings.cc
  src/estimation_bindings.cc src/compensation_bindings.cc src/calib_bindings.cc src/sim_bindings.cc src/io_bindings.cc)
target_compile_definitions(_mocomp PRIVATE MOCOMP_VERSION="${PROJECT_VERSION}")
target_link_libraries(_mocomp PRIVATE mocomp::sim_config mocomp::calib_io mocomp::io mocomp::offline
  mocomp::calib mocomp::sim mocomp::core
  mocomp_compile_options)
# In the CMake build the extension lands inside the package source folder, so that
# PYTHONPATH=python works from the source tree; `pip install .` (scikit-build-core, SKBUILD set)
# installs it into the wheel beside the package's Python files instead.
if(NOT SKBUILD)
  set_target_properties(_mocomp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_SOURCE_DIR}/python/mocomp)
endif()
# The extension is installed by `pip install .` only (into the wheel), not by `cmake --install`.
if(SKBUILD)
  install(TARGETS _mocomp LIBRARY DESTINATION mocomp COMPONENT python)
endif()
