#ifndef MOCOMP_CORE_FRAMES_H_
#define MOCOMP_CORE_FRAMES_H_

// The frames of mocomp, listed once (DESIGN.md section 2). A pose `A_T_B` is the pose of frame B
// in frame A, so that `A_p = A_T_B * B_p` and adjacent letters cancel:
// `W_T_M = W_T_B * B_T_Bk * Bk_T_H(q) * H_T_M` (paper eq. 5).
//
//   W    OTS world (not gravity aligned: gravity W_g is calibrated)
//   B    robot base as registered in W (W_T_B)
//   Bk   robot base as the kinematic model places it (the paper's B'); B_T_Bk is the
//        correction matrix that the displacement observer estimates
//   H    hand / flange, the frame after the last DH transform
//   M    robot marker body, rigidly on the hand (H_T_M)
//   O    target object (marker body of the target)
//   U    IMU frame, rigidly on the target (O_T_U)
//   C1.. OTS cameras
//
// Units are SI inside the library (m, rad, s, N*m); non-SI values carry a suffix (_mm, _deg).
// Times are double seconds of one physical clock; files carry integer nanoseconds.

#include <Eigen/Geometry>

namespace mocomp {

using Pose = Eigen::Isometry3d;
using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

// The largest serial chain the real-time code handles without allocating.
inline constexpr int kMaxJoints = 12;
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
using JointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;
using Jacobian = Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>;

}  // namespace mocomp

#endif  // MOCOMP_CORE_FRAMES_H_
