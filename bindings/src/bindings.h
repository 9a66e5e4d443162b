#ifndef MOCOMP_BINDINGS_BINDINGS_H_
#define MOCOMP_BINDINGS_BINDINGS_H_

#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <Eigen/Core>

#include "mocomp/core/frames.h"
#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/tracking_session.h"
#include "mocomp/offline/tracking_replay.h"

namespace mocomp::bindings {

// Poses cross the boundary as 4x4 numpy arrays and batches of them as N x 4 x 4 arrays; other
// per-sample data as N x k arrays, copied once per call (no per-sample Python loop).

// A 4x4 numpy array (or nested list) to a pose; ValueError if it is not a rigid transform.
Pose PoseFromMatrix(const Eigen::Matrix4d& M);
// N x 4 x 4 <-> poses; ValueError on a wrong shape or a pose that is not rigid.
pybind11::array_t<double> PosesToArray(const std::vector<Pose>& poses);
std::vector<Pose> PosesFromArray(const pybind11::array_t<double>& a);
// N x 6 x 6 covariances.
pybind11::array_t<double> Matrices6ToArray(const std::vector<Matrix6d>& m);
// A copy as a numpy vector.
inline Eigen::VectorXd ToVector(const std::vector<double>& v) {
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}
// N x 3 rows <-> vectors (ValueError naming `what` for another shape).
pybind11::array_t<double> VectorsToArray(const std::vector<Eigen::Vector3d>& v);
std::vector<Eigen::Vector3d> RowsToVectors(const Eigen::MatrixXd& a, const char* what);
// "imu-input", "acceleration-state" or "jerk-state"; ValueError for another name.
AccelerationModel AccelerationModelFromName(const std::string& name);

// f() with the GIL released, for a long computation that touches no Python object.
template <class F>
auto WithoutGil(F f) {
  pybind11::gil_scoped_release release;
  return f();
}

// copy.copy and copy.deepcopy of a value type (an options struct, a session): the copy a
// script varies while the original stays as it was. This and DefOptions take and return the
// class_ (a handle), so that its .def chain goes on.
template <class Class>
Class DefCopy(Class c) {
  using T = typename Class::type;
  c.def(
      "__copy__", [](const T& o) { return o; }, "A copy.");
  c.def(
      "__deepcopy__", [](const T& o, pybind11::dict) { return o; }, "A copy.");
  return c;
}

// An options struct's IsValid(std::string* why) as IsValid() -> (ok, why), and its copies.
template <class Class>
Class DefOptions(Class c) {
  using T = typename Class::type;
  c.def(
      "IsValid",
      [](const T& o) {
        std::string why;
        const bool ok = o.IsValid(&why);
        return pybind11::make_tuple(ok, why);
      },
      "(ok, why)");
  return DefCopy(c);
}

// The compensator, its supervisor, trajectories and the adaptive velocity filter.
void BindCompensation(pybind11::module_& core);

// The filter's estimate as a Python object with numpy properties.
void BindTrackingTypes(pybind11::module_& core);

void BindCore(pybind11::module_& m);
void BindEstimation(pybind11::module_& m);  // EKF, sessions, replay, evaluation, compensator
void BindCalib(pybind11::module_& m);
void BindSim(pybind11::module_& m);
void BindIo(pybind11::module_& m);

}  // namespace mocomp::bindings

#endif  // MOCOMP_BINDINGS_BINDINGS_H_
