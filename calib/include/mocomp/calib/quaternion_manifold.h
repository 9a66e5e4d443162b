#ifndef MOCOMP_CALIB_QUATERNION_MANIFOLD_H_
#define MOCOMP_CALIB_QUATERNION_MANIFOLD_H_

#include <ceres/manifold.h>

namespace mocomp::calib {

// The unit quaternion (Eigen's x, y, z, w order) with the project's one convention, a right
// perturbation by the full rotation vector: q [+] dtheta = q Exp(dtheta), y [-] x = Log(x^-1 y)
// (rad). The EKF's BoxPlus and the smoother's PoseManifold are the same operation, so every
// covariance in mocomp is of rotations about the axes of the rotated (child) frame, in radians.
// Ceres's EigenQuaternionManifold differs in both: on the left, and by half the angle.
class QuaternionManifold : public ceres::Manifold {
 public:
  int AmbientSize() const override { return 4; }
  int TangentSize() const override { return 3; }
  bool Plus(const double* x, const double* delta, double* x_plus_delta) const override;
  // d(q Exp(dtheta))/d dtheta at 0, 4 x 3 row-major.
  bool PlusJacobian(const double* x, double* jacobian) const override;
  bool Minus(const double* y, const double* x, double* y_minus_x) const override;
  // The left inverse of PlusJacobian, 3 x 4 row-major.
  bool MinusJacobian(const double* x, double* jacobian) const override;
};

}  // namespace mocomp::calib

#endif  // MOCOMP_CALIB_QUATERNION_MANIFOLD_H_
