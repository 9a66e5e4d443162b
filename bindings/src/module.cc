#include "bindings.h"

PYBIND11_MODULE(_mocomp, m) {
  m.doc() = "mocomp C++ core: SE(3), kinematics, the displacement observer, the simulator.";
  pybind11::module_ core = m.def_submodule("core", "mocomp::core (Eigen only)");
  pybind11::module_ sim = m.def_submodule("sim", "mocomp::sim (Bullet arm, OTS, experiments)");
  mocomp::bindings::BindCore(core);
  mocomp::bindings::BindSim(sim);
}
