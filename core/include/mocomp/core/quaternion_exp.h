#ifndef MOCOMP_CORE_QUATERNION_EXP_H_
#define MOCOMP_CORE_QUATERNION_EXP_H_

#include <cmath>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace mocomp {

// The exponential and logarithm of SO(3) on unit quaternions, q = Exp(phi) with phi the rotation
// vector (rad, the full angle). Templated on the scalar so that Ceres's Jets go through them as
// well as doubles: one definition for the EKF's BoxPlus, the smoother's factors and the
// calibration's manifolds (orientation errors are right perturbations, q Exp(dtheta), throughout).
// The branches follow ceres/rotation.h: first order at zero, where the norm has no derivative.
template <typename T>
Eigen::Quaternion<T> QuatExp(const Eigen::Matrix<T, 3, 1>& phi) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const T theta_sq = phi.squaredNorm();
  if (theta_sq > T(0.0)) {
    const T theta = sqrt(theta_sq);
    const T k = sin(T(0.5) * theta) / theta;
    return Eigen::Quaternion<T>(cos(T(0.5) * theta), k * phi.x(), k * phi.y(), k * phi.z());
  }
  return Eigen::Quaternion<T>(T(1.0), T(0.5) * phi.x(), T(0.5) * phi.y(), T(0.5) * phi.z());
}

// Log(q) in (-pi, pi]: q and -q give the same rotation vector.
template <typename T>
Eigen::Matrix<T, 3, 1> QuatLog(const Eigen::Quaternion<T>& q) {
  using std::atan2;
  using std::sqrt;
  const Eigen::Matrix<T, 3, 1> v = q.vec();
  const T sin_sq = v.squaredNorm();
  if (sin_sq > T(0.0)) {
    const T sin_half = sqrt(sin_sq);
    const T cos_half = q.w();
    const T angle =
        T(2.0) * (cos_half < T(0.0) ? atan2(-sin_half, -cos_half) : atan2(sin_half, cos_half));
    return (angle / sin_half) * v;
  }
  return T(2.0) * v;
}

}  // namespace mocomp

#endif  // MOCOMP_CORE_QUATERNION_EXP_H_
