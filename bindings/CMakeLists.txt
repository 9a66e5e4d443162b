# The pybind11 extension mocomp._mocomp behind the Python package in python/mocomp.
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(_mocomp NO_EXTRAS src/module.cc src/core_bindings.cc src/sim_bindings.cc)
target_link_libraries(_mocomp PRIVATE mocomp::sim mocomp::core mocomp_compile_options)
# The extension lands inside the package source folder so that PYTHONPATH=python works from a
# build tree; `pip install .` installs it with the package instead.
set_target_properties(_mocomp PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_SOURCE_DIR}/python/mocomp)
install(TARGETS _mocomp LIBRARY DESTINATION mocomp)
