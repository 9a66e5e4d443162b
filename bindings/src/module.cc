#include "bindings.h"

PYBIND11_MODULE(_mocomp, m) {
  m.doc() =
      "mocomp C++ library: core (SE(3), kinematics, the EKF, the compensator), calib "
      "(calibration, the smoother), sim (the simulator), io (files).";
  m.attr("__version__") = MOCOMP_VERSION;  // CMake's project version
  pybind11::module_ core = m.def_submodule("core", "mocomp::core (Eigen only, real-time code)");
  pybind11::module_ calib =
      m.def_submodule("calib", "mocomp::calib (Ceres: calibration, smoother)");
  pybind11::module_ sim = m.def_submodule("sim", "mocomp::sim (Bullet arm, OTS, IMU, experiments)");
  pybind11::module_ io = m.def_submodule("io", "mocomp::io (session folders, TUM, converters)");
  mocomp::bindings::BindCore(core);
  mocomp::bindings::BindEstimation(core);
  mocomp::bindings::BindCompensation(core);
  mocomp::bindings::BindCalib(calib);
  mocomp::bindings::BindSim(sim);
  mocomp::bindings::BindIo(io);
}
