#include "mocomp/core/differential_ik.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"

namespace mocomp {

bool DifferentialIkOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(task_gain > 0.0 && task_gain <= 1.0)) return fail("task_gain must be in (0, 1]");
  if (!(damping_min >= 0.0 && damping_max >= damping_min)) {
    return fail("0 <= damping_min <= damping_max required");
  }
  if (!(singular_threshold > 0.0)) return fail("singular_threshold must be positive");
  if (!(posture_gain_per_s >= 0.0)) return fail("posture_gain_per_s must be >= 0");
  if (!(limit_margin_rad >= 0.0)) return fail("limit_margin_rad must be >= 0");
  if (!(max_joint_speed_rad_s > 0.0)) return fail("max_joint_speed_rad_s must be positive");
  return true;
}

DifferentialIk::DifferentialIk(SerialChain chain, const DifferentialIkOptions& options)
    : chain_(std::move(chain)), options_(options) {
  ThrowUnlessValid(options_, "DifferentialIkOptions");
  q_min_ = chain_.q_min();
  q_max_ = chain_.q_max();
  Reset(0.5 * (q_min_ + q_max_));
}

void DifferentialIk::Reset(const JointVector& q) {
  q_ = q.cwiseMax(q_min_).cwiseMin(q_max_);
  qdot_ = JointVector::Zero(chain_.num_joints());
}

DifferentialIkStatus DifferentialIk::Step(const Pose& Bk_T_H_des, const JointVector& q_posture,
                                          double dt_s) {
  DifferentialIkStatus status;
  const int n = chain_.num_joints();
  if (!(dt_s > 0.0) || !Bk_T_H_des.matrix().allFinite()) {
    // Nothing sensible to do: hold.
    qdot_.setZero(n);
    status.joint_limited = true;
    return status;
  }
  const Pose Bk_T_H = chain_.ForwardKinematics(q_);
  Vector6d e;
  e.head<3>() = Bk_T_H_des.translation() - Bk_T_H.translation();
  // Spatial rotation error: R_des = Exp(e_w) * R.
  e.tail<3>() = LogSo3(Bk_T_H_des.linear() * Bk_T_H.linear().transpose());
  status.position_error_m = e.head<3>().norm();
  status.rotation_error_rad = e.tail<3>().norm();

  Jacobian J;
  chain_.GeometricJacobian(q_, &J);
  const Matrix6d JJt = J * J.transpose();
  // The smallest singular value of J from the eigenvalues of J J^T (6x6, cheap, no alloc).
  const Eigen::SelfAdjointEigenSolver<Matrix6d> eig(JJt, Eigen::EigenvaluesOnly);
  const double s_min = std::sqrt(std::max(0.0, eig.eigenvalues()(0)));
  status.min_singular_value = s_min;
  double lambda = options_.damping_min;
  if (s_min < options_.singular_threshold) {
    const double r = s_min / options_.singular_threshold;
    lambda = std::max(lambda, options_.damping_max * std::sqrt(1.0 - r * r));
  }
  const Eigen::LDLT<Matrix6d> solver(JJt + lambda * lambda * Matrix6d::Identity());
  JointVector dq = J.transpose() * solver.solve(options_.task_gain * e);

  // Null space: posture, plus a push away from limits inside the margin.
  JointVector grad = options_.posture_gain_per_s * dt_s * (q_posture - q_);
  const double m = options_.limit_margin_rad;
  if (m > 0.0) {
    for (int i = 0; i < n; ++i) {
      const double lo = q_min_[i] + m - q_[i];
      const double hi = q_[i] - (q_max_[i] - m);
      if (lo > 0.0) grad[i] += lo * options_.max_joint_speed_rad_s * dt_s / m;
      if (hi > 0.0) grad[i] -= hi * options_.max_joint_speed_rad_s * dt_s / m;
    }
  }
  // N = I - J^+ J with the same damped pseudo-inverse.
  const JointVector Jg = J.transpose() * solver.solve(J * grad);
  dq += grad - Jg;

  const double max_step = options_.max_joint_speed_rad_s * dt_s;
  const double largest = dq.cwiseAbs().maxCoeff();
  if (largest > max_step) {
    dq *= max_step / largest;
    status.speed_limited = true;
  }
  JointVector q_new = q_ + dq;
  for (int i = 0; i < n; ++i) {
    if (q_new[i] < q_min_[i] || q_new[i] > q_max_[i]) {
      status.joint_limited = true;
      q_new[i] = std::clamp(q_new[i], q_min_[i], q_max_[i]);
    }
  }
  qdot_ = (q_new - q_) / dt_s;
  q_ = q_new;
  return status;
}

}  // namespace mocomp
