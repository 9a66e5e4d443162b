#include "mocomp/core/se3.h"

#include <cmath>

namespace mocomp {
namespace {

// Below this angle the closed forms lose precision; their Taylor series are used instead.
constexpr double kSmallAngle = 1e-6;

}  // namespace

Eigen::Matrix3d Hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d W;
  W << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return W;
}

Eigen::Matrix3d ExpSo3(const Eigen::Vector3d& phi) {
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  const Eigen::Matrix3d K = Hat(phi);
  double a, b;  // sin(t)/t, (1 - cos(t))/t^2
  if (theta < kSmallAngle) {
    a = 1.0 - theta2 / 6.0;
    b = 0.5 - theta2 / 24.0;
  } else {
    a = std::sin(theta) / theta;
    b = (1.0 - std::cos(theta)) / theta2;
  }
  return Eigen::Matrix3d::Identity() + a * K + b * K * K;
}

Eigen::Vector3d LogSo3(const Eigen::Matrix3d& R) {
  // The quaternion route is accurate both near 0 and near pi.
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double sin_half = q.vec().norm();
  if (sin_half < kSmallAngle) {
    // theta ~= 2 sin_half; phi = 2 * vec / w to second order.
    return 2.0 * q.vec() / q.w();
  }
  const double theta = 2.0 * std::atan2(sin_half, q.w());
  return theta / sin_half * q.vec();
}

Eigen::Matrix3d RightJacobianSo3(const Eigen::Vector3d& phi) {
  return LeftJacobianSo3(-phi);
}

Eigen::Matrix3d LeftJacobianSo3(const Eigen::Vector3d& phi) {
  // Jl = I + (1 - cos t)/t^2 [phi]x + (t - sin t)/t^3 [phi]x^2.
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  const Eigen::Matrix3d K = Hat(phi);
  double b, c;
  if (theta < kSmallAngle) {
    b = 0.5 - theta2 / 24.0;
    c = 1.0 / 6.0 - theta2 / 120.0;
  } else {
    b = (1.0 - std::cos(theta)) / theta2;
    c = (theta - std::sin(theta)) / (theta2 * theta);
  }
  return Eigen::Matrix3d::Identity() + b * K + c * K * K;
}

Eigen::Matrix3d RightJacobianInverseSo3(const Eigen::Vector3d& phi) {
  // Jr^-1 = I + 1/2 [phi]x + (1/t^2 - (1 + cos t) / (2 t sin t)) [phi]x^2.
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  const Eigen::Matrix3d K = Hat(phi);
  double c;
  if (theta < kSmallAngle) {
    c = 1.0 / 12.0 + theta2 / 720.0;
  } else {
    c = 1.0 / theta2 - (1.0 + std::cos(theta)) / (2.0 * theta * std::sin(theta));
  }
  return Eigen::Matrix3d::Identity() + 0.5 * K + c * K * K;
}

Pose ExpSe3(const Vector6d& xi) {
  const Eigen::Vector3d rho = xi.head<3>();
  const Eigen::Vector3d phi = xi.tail<3>();
  Pose T = Pose::Identity();
  T.linear() = ExpSo3(phi);
  T.translation() = LeftJacobianSo3(phi) * rho;
  return T;
}

Vector6d LogSe3(const Pose& T) {
  const Eigen::Vector3d phi = LogSo3(T.linear());
  // Jl^-1(phi) = Jr^-1(-phi).
  Vector6d xi;
  xi.head<3>() = RightJacobianInverseSo3(-phi) * T.translation();
  xi.tail<3>() = phi;
  return xi;
}

Pose Interpolate(const Pose& A, const Pose& B, double s) {
  return A * ExpSe3(s * LogSe3(Inverse(A) * B));
}

Pose Inverse(const Pose& T) {
  Pose inv = Pose::Identity();
  inv.linear() = T.linear().transpose();
  inv.translation() = -(inv.linear() * T.translation());
  return inv;
}

Matrix6d Adjoint(const Pose& T) {
  Matrix6d Ad = Matrix6d::Zero();
  const Eigen::Matrix3d& R = T.linear();
  Ad.topLeftCorner<3, 3>() = R;
  Ad.topRightCorner<3, 3>() = Hat(T.translation()) * R;
  Ad.bottomRightCorner<3, 3>() = R;
  return Ad;
}

Pose MakePose(const Eigen::Vector3d& p, const Eigen::Vector3d& phi) {
  Pose T = Pose::Identity();
  T.linear() = ExpSo3(phi);
  T.translation() = p;
  return T;
}

PoseDistance Distance(const Pose& A, const Pose& B) {
  const Pose D = Inverse(A) * B;
  return {D.translation().norm(), LogSo3(D.linear()).norm()};
}

}  // namespace mocomp
