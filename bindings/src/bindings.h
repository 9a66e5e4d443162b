#ifndef MOCOMP_BINDINGS_BINDINGS_H_
#define MOCOMP_BINDINGS_BINDINGS_H_

#include <pybind11/pybind11.h>

#include "mocomp/core/frames.h"

namespace mocomp::bindings {

// A 4x4 numpy array (or nested list) to a pose; ValueError if it is not a rigid transform.
Pose PoseFromMatrix(const Eigen::Matrix4d& M);

void BindCore(pybind11::module_& m);
void BindSim(pybind11::module_& m);

}  // namespace mocomp::bindings

#endif  // MOCOMP_BINDINGS_BINDINGS_H_
