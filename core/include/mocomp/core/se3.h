#ifndef MOCOMP_CORE_SE3_H_
#define MOCOMP_CORE_SE3_H_

// SO(3) and SE(3) in the form of manif/Sophus. Tangent vectors of SE(3) are
// xi = [rho; phi] (translation part first, then rotation, rad). Perturbations are on the right:
// T * Exp(xi). All functions are allocation free and safe near zero rotation.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "mocomp/core/frames.h"

namespace mocomp {

// [w]x, the skew-symmetric matrix with Hat(w) * v = w x v.
Eigen::Matrix3d Hat(const Eigen::Vector3d& w);

// Exp(phi) = I + sin|phi|/|phi| [phi]x + (1 - cos|phi|)/|phi|^2 [phi]x^2 (Rodrigues).
Eigen::Matrix3d ExpSo3(const Eigen::Vector3d& phi);

// Log(R), the rotation vector with |phi| in [0, pi].
Eigen::Vector3d LogSo3(const Eigen::Matrix3d& R);

// Right Jacobian of SO(3): Exp(phi + dphi) ~= Exp(phi) * Exp(Jr(phi) * dphi).
Eigen::Matrix3d RightJacobianSo3(const Eigen::Vector3d& phi);

// Inverse of the right Jacobian: Log(Exp(phi) * Exp(dphi)) ~= phi + Jr^-1(phi) * dphi.
Eigen::Matrix3d RightJacobianInverseSo3(const Eigen::Vector3d& phi);

// Left Jacobian of SO(3), V in the SE(3) exponential: Jl(phi) = Jr(-phi).
Eigen::Matrix3d LeftJacobianSo3(const Eigen::Vector3d& phi);

// Exp([rho; phi]) = [Exp(phi), Jl(phi) rho; 0, 1].
Pose ExpSe3(const Vector6d& xi);

// Log(T), the inverse of ExpSe3.
Vector6d LogSe3(const Pose& T);

// The geodesic from A (s = 0) to B (s = 1): A * Exp(s * Log(A^-1 * B)).
Pose Interpolate(const Pose& A, const Pose& B, double s);

// Inverse of a rigid transform, [R^T, -R^T p; 0, 1].
Pose Inverse(const Pose& T);

// Adjoint of T, with T * Exp(xi) = Exp(Ad(T) xi) * T, for xi = [rho; phi].
Matrix6d Adjoint(const Pose& T);

// A rigid transform from a translation (m) and a rotation vector (rad).
Pose MakePose(const Eigen::Vector3d& p, const Eigen::Vector3d& phi = Eigen::Vector3d::Zero());

// Distance between two poses: translation (m) and rotation angle (rad) of A^-1 * B.
struct PoseDistance {
  double translation_m = 0.0;
  double rotation_rad = 0.0;
};
PoseDistance Distance(const Pose& A, const Pose& B);

}  // namespace mocomp

#endif  // MOCOMP_CORE_SE3_H_
