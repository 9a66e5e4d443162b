#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include "bindings.h"
#include "mocomp/core/check.h"
#include "mocomp/core/displacement_observer.h"
#include "mocomp/core/flexible_joint.h"
#include "mocomp/core/se3.h"
#include "mocomp/core/serial_chain.h"

namespace py = pybind11;

namespace mocomp::bindings {

Pose PoseFromMatrix(const Eigen::Matrix4d& M) {
  MOCOMP_THROW_UNLESS(M.allFinite(), "pose: non-finite entries");
  MOCOMP_THROW_UNLESS(M.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1), 1e-12),
                      "pose: the last row must be [0, 0, 0, 1]");
  const Eigen::Matrix3d R = M.topLeftCorner<3, 3>();
  MOCOMP_THROW_UNLESS((R * R.transpose() - Eigen::Matrix3d::Identity()).norm() < 1e-6 &&
                          R.determinant() > 0.0,
                      "pose: the rotation part is not a rotation matrix");
  Pose T = Pose::Identity();
  T.matrix() = M;
  return T;
}

namespace {

Eigen::Matrix4d ToMatrix(const Pose& T) { return T.matrix(); }

JointVector ToJoints(const Eigen::VectorXd& q, int n) {
  MOCOMP_THROW_UNLESS(q.size() == n, n << " joint values expected, got " << q.size());
  MOCOMP_THROW_UNLESS(q.allFinite(), "joint values must be finite");
  return q;
}

}  // namespace

void BindCore(py::module_& m) {
  m.def("Hat", &Hat, py::arg("w"), "[w]x, the skew matrix with Hat(w) @ v = cross(w, v).");
  m.def("ExpSo3", &ExpSo3, py::arg("phi"), "Rotation matrix of a rotation vector (rad).");
  m.def("LogSo3", &LogSo3, py::arg("R"), "Rotation vector (rad, |phi| <= pi) of a rotation.");
  m.def(
      "ExpSe3", [](const Vector6d& xi) { return ToMatrix(ExpSe3(xi)); }, py::arg("xi"),
      "4x4 pose of a tangent vector xi = [rho (m); phi (rad)].");
  m.def(
      "LogSe3", [](const Eigen::Matrix4d& T) { return LogSe3(PoseFromMatrix(T)); },
      py::arg("T"), "Tangent vector [rho; phi] of a 4x4 pose.");
  m.def(
      "Interpolate",
      [](const Eigen::Matrix4d& A, const Eigen::Matrix4d& B, double s) {
        return ToMatrix(Interpolate(PoseFromMatrix(A), PoseFromMatrix(B), s));
      },
      py::arg("A"), py::arg("B"), py::arg("s"), "A * Exp(s * Log(A^-1 B)): s = 0 gives A, 1 B.");
  m.def(
      "Inverse", [](const Eigen::Matrix4d& T) { return ToMatrix(Inverse(PoseFromMatrix(T))); },
      py::arg("T"), "Inverse of a rigid transform.");
  m.def(
      "Adjoint", [](const Eigen::Matrix4d& T) { return Adjoint(PoseFromMatrix(T)); },
      py::arg("T"), "6x6 adjoint: T Exp(xi) = Exp(Adjoint(T) xi) T.");
  m.def(
      "LinkPosition",
      [](const Eigen::VectorXd& theta, const Eigen::VectorXd& tau, const Eigen::VectorXd& K) {
        MOCOMP_THROW_UNLESS(theta.size() == tau.size() && tau.size() == K.size(),
                            "theta, tau and stiffness need the same size");
        MOCOMP_THROW_UNLESS((K.array() > 0).all(), "stiffness must be positive");
        return Eigen::VectorXd(theta - tau.cwiseQuotient(K));
      },
      py::arg("theta"), py::arg("tau"), py::arg("stiffness"),
      "Link-side joint position q = theta - K^-1 tau (rad), paper eq. (8).");

  py::class_<DhJoint>(m, "DhJoint", "One joint: DH = Rz(q + theta_offset) Tz(d) Tx(a) Rx(alpha).")
      .def(py::init<>())
      .def(py::init([](double a_m, double alpha_rad, double d_m, double theta_offset_rad,
                       double q_min_rad, double q_max_rad) {
             return DhJoint{a_m, alpha_rad, d_m, theta_offset_rad, q_min_rad, q_max_rad};
           }),
           py::arg("a_m") = 0.0, py::arg("alpha_rad") = 0.0, py::arg("d_m") = 0.0,
           py::arg("theta_offset_rad") = 0.0, py::arg("q_min_rad") = -M_PI,
           py::arg("q_max_rad") = M_PI)
      .def_readwrite("a_m", &DhJoint::a_m)
      .def_readwrite("alpha_rad", &DhJoint::alpha_rad)
      .def_readwrite("d_m", &DhJoint::d_m)
      .def_readwrite("theta_offset_rad", &DhJoint::theta_offset_rad)
      .def_readwrite("q_min_rad", &DhJoint::q_min_rad)
      .def_readwrite("q_max_rad", &DhJoint::q_max_rad);

  py::class_<SerialChain>(m, "SerialChain", "Forward kinematics Bk_T_H(q) of a revolute chain.")
      .def(py::init<std::vector<DhJoint>>(), py::arg("joints"))
      .def("num_joints", &SerialChain::num_joints)
      .def(
          "ForwardKinematics",
          [](const SerialChain& c, const Eigen::VectorXd& q) {
            return ToMatrix(c.ForwardKinematics(ToJoints(q, c.num_joints())));
          },
          py::arg("q"), "4x4 pose Bk_T_H of the hand for joint angles q (rad).")
      .def(
          "GeometricJacobian",
          [](const SerialChain& c, const Eigen::VectorXd& q) {
            Jacobian J;
            c.GeometricJacobian(ToJoints(q, c.num_joints()), &J);
            return Eigen::MatrixXd(J);
          },
          py::arg("q"), "6 x n Jacobian [v; w] at the origin of H, in Bk.");

  py::class_<DisplacementObserverOptions>(m, "DisplacementObserverOptions")
      .def(py::init<>())
      .def_readwrite("cutoff_hz", &DisplacementObserverOptions::cutoff_hz)
      .def_readwrite("speed_gain_hz_per_mps", &DisplacementObserverOptions::speed_gain_hz_per_mps)
      .def_readwrite("max_cutoff_hz", &DisplacementObserverOptions::max_cutoff_hz)
      .def_readwrite("ots_latency_s", &DisplacementObserverOptions::ots_latency_s)
      .def_readwrite("history_s", &DisplacementObserverOptions::history_s)
      .def_readwrite("robot_rate_hz", &DisplacementObserverOptions::robot_rate_hz);
}

}  // namespace mocomp::bindings
