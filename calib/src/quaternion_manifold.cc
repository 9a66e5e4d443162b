#include "mocomp/calib/quaternion_manifold.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mocomp/core/quaternion_exp.h"
#include "mocomp/core/se3.h"

namespace mocomp::calib {

bool QuaternionManifold::Plus(const double* x, const double* delta, double* x_plus_delta) const {
  const Eigen::Map<const Eigen::Quaterniond> q(x);
  Eigen::Map<Eigen::Quaterniond> out(x_plus_delta);
  out = (q * QuatExp<double>(Eigen::Vector3d(delta[0], delta[1], delta[2]))).normalized();
  return true;
}

bool QuaternionManifold::PlusJacobian(const double* x, double* jacobian) const {
  // q Exp(dtheta) = q (1, dtheta / 2) to first order: 1/2 [w I + [v]x; -v^T] in (x, y, z, w).
  Eigen::Map<Eigen::Matrix<double, 4, 3, Eigen::RowMajor>> J(jacobian);
  const Eigen::Vector3d v(x[0], x[1], x[2]);
  const double w = x[3];
  J.topRows<3>() = 0.5 * (w * Eigen::Matrix3d::Identity() + Hat(v));
  J.row(3) = -0.5 * v.transpose();
  return true;
}

bool QuaternionManifold::Minus(const double* y, const double* x, double* y_minus_x) const {
  const Eigen::Map<const Eigen::Quaterniond> qx(x), qy(y);
  Eigen::Map<Eigen::Vector3d> out(y_minus_x);
  out = QuatLog<double>(qx.conjugate() * qy);
  return true;
}

bool QuaternionManifold::MinusJacobian(const double* x, double* jacobian) const {
  // 2 [w I - [v]x, -v]: the rows of PlusJacobian are orthogonal with norm 1/2.
  Eigen::Map<Eigen::Matrix<double, 3, 4, Eigen::RowMajor>> J(jacobian);
  const Eigen::Vector3d v(x[0], x[1], x[2]);
  const double w = x[3];
  J.leftCols<3>() = 2.0 * (w * Eigen::Matrix3d::Identity() - Hat(v));
  J.col(3) = -2.0 * v;
  return true;
}

}  // namespace mocomp::calib
