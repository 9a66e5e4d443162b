#include "mocomp/core/serial_chain.h"

#include <cmath>

#include "mocomp/core/check.h"

namespace mocomp {

Pose DhTransform(const DhJoint& j, double q) {
  const double th = q + j.theta_offset_rad;
  const double ct = std::cos(th), st = std::sin(th);
  const double ca = std::cos(j.alpha_rad), sa = std::sin(j.alpha_rad);
  Pose T = Pose::Identity();
  T.linear() << ct, -st * ca, st * sa,  //
      st, ct * ca, -ct * sa,            //
      0.0, sa, ca;
  T.translation() << j.a_m * ct, j.a_m * st, j.d_m;
  return T;
}

SerialChain::SerialChain(std::vector<DhJoint> joints) : joints_(std::move(joints)) {
  MOCOMP_THROW_UNLESS(!joints_.empty() && static_cast<int>(joints_.size()) <= kMaxJoints,
                      "SerialChain: 1 to " << kMaxJoints << " joints expected, got "
                                           << joints_.size());
  for (size_t i = 0; i < joints_.size(); ++i) {
    const DhJoint& j = joints_[i];
    MOCOMP_THROW_UNLESS(std::isfinite(j.a_m) && std::isfinite(j.alpha_rad) &&
                            std::isfinite(j.d_m) && std::isfinite(j.theta_offset_rad),
                        "SerialChain: joint " << i + 1 << " has a non-finite DH parameter");
    MOCOMP_THROW_UNLESS(j.q_min_rad < j.q_max_rad,
                        "SerialChain: joint " << i + 1 << " has q_min >= q_max");
  }
}

Pose SerialChain::ForwardKinematics(const JointVector& q) const {
  Pose T = Pose::Identity();
  for (int i = 0; i < num_joints(); ++i) T = T * DhTransform(joints_[i], q[i]);
  return T;
}

void SerialChain::AllFrames(const JointVector& q, Frames* frames) const {
  (*frames)[0] = Pose::Identity();
  for (int i = 0; i < num_joints(); ++i) {
    (*frames)[i + 1] = (*frames)[i] * DhTransform(joints_[i], q[i]);
  }
}

void SerialChain::GeometricJacobian(const JointVector& q, Jacobian* J_Bk) const {
  Frames F;
  AllFrames(q, &F);
  const int n = num_joints();
  J_Bk->resize(6, n);
  const Eigen::Vector3d p_H = F[n].translation();
  for (int i = 0; i < n; ++i) {
    // Joint i+1 turns about z of frame i.
    const Eigen::Vector3d z = F[i].linear().col(2);
    J_Bk->col(i).head<3>() = z.cross(p_H - F[i].translation());
    J_Bk->col(i).tail<3>() = z;
  }
}

JointVector SerialChain::q_min() const {
  JointVector v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joints_[i].q_min_rad;
  return v;
}

JointVector SerialChain::q_max() const {
  JointVector v(num_joints());
  for (int i = 0; i < num_joints(); ++i) v[i] = joints_[i].q_max_rad;
  return v;
}

bool SerialChain::WithinLimits(const JointVector& q) const {
  for (int i = 0; i < num_joints(); ++i) {
    if (!(q[i] >= joints_[i].q_min_rad && q[i] <= joints_[i].q_max_rad)) return false;
  }
  return true;
}

}  // namespace mocomp
