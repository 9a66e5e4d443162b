#ifndef MOCOMP_CORE_SERIAL_CHAIN_H_
#define MOCOMP_CORE_SERIAL_CHAIN_H_

#include <array>
#include <string>
#include <vector>

#include "mocomp/core/frames.h"

namespace mocomp {

// One joint of a serial chain in standard Denavit-Hartenberg form. The transform from frame
// i-1 to frame i is DH = Rz(q + theta_offset) * Tz(d) * Tx(a) * Rx(alpha); the joint turns
// about z of frame i-1.
struct DhJoint {
  double a_m = 0.0;
  double alpha_rad = 0.0;
  double d_m = 0.0;
  double theta_offset_rad = 0.0;
  double q_min_rad = -M_PI;
  double q_max_rad = M_PI;
};

// Forward kinematics and the geometric Jacobian of a chain of revolute joints. Frame 0 is the
// base as the model places it (Bk), the frame after the last joint is the hand H.
// Allocation free after construction.
class SerialChain {
 public:
  // Throws std::invalid_argument for 0 or more than kMaxJoints joints, NaN parameters or
  // empty joint ranges.
  explicit SerialChain(std::vector<DhJoint> joints);

  int num_joints() const { return static_cast<int>(joints_.size()); }
  const std::vector<DhJoint>& joints() const { return joints_; }

  // Bk_T_H(q). q must have num_joints() entries.
  Pose ForwardKinematics(const JointVector& q) const;

  // All frames: frames[0] = identity (Bk), frames[i] = Bk_T_i after joint i.
  using Frames = std::array<Pose, kMaxJoints + 1>;
  void AllFrames(const JointVector& q, Frames* frames) const;

  // The geometric Jacobian at the origin of H, in Bk: [v; w] = J * qdot (m/s, rad/s).
  void GeometricJacobian(const JointVector& q, Jacobian* J_Bk) const;

  // The joint limits as vectors.
  JointVector q_min() const;
  JointVector q_max() const;

  // True when every q_i lies within its limits (inclusive).
  bool WithinLimits(const JointVector& q) const;

 private:
  std::vector<DhJoint> joints_;
};

// The transform of one DH joint at angle q.
Pose DhTransform(const DhJoint& joint, double q);

}  // namespace mocomp

#endif  // MOCOMP_CORE_SERIAL_CHAIN_H_
