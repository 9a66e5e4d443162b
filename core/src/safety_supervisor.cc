#include "mocomp/core/safety_supervisor.h"

#include <algorithm>
#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"

namespace mocomp {

const char* HoldReasonName(HoldReason r) {
  switch (r) {
    case HoldReason::kNone: return "none";
    case HoldReason::kNotInitialised: return "target not initialised";
    case HoldReason::kNoFrames: return "no target frame for too long";
    case HoldReason::kStaleEstimate:
      return "target estimate too old or from the future";
    case HoldReason::kCovariance: return "target uncertainty too large";
    case HoldReason::kImplausibleJump: return "implausible jump of the target";
    case HoldReason::kWorkspace: return "command outside the workspace";
  }
  return "?";
}

bool SafetySupervisorOptions::IsValid(std::string* why) const {
  const bool ok = max_time_without_frame_s > 0.0 && max_estimate_age_s > 0.0 &&
                  max_estimate_lead_s >= 0.0 && max_sigma_p_m > 0.0 && max_jump_m > 0.0 &&
                  (workspace_half_extent_m.array() > 0.0).all() && W_workspace_center.allFinite() &&
                  max_speed_mps > 0.0 && max_accel_mps2 > 0.0 && max_rate_radps > 0.0 &&
                  max_angular_accel_radps2 > 0.0 && resume_after_s >= 0.0 &&
                  follow_time_constant_s > 0.0;
  if (!ok && why) *why = "limits must be positive and the workspace box finite";
  return ok;
}

SafetySupervisor::SafetySupervisor(const SafetySupervisorOptions& options) : options_(options) {
  ThrowUnlessValid(options_, "SafetySupervisorOptions");
}

void SafetySupervisor::Reset(const Pose& W_T_M) {
  X_ = W_T_M;
  V_.setZero();
  has_last_des_ = false;
  has_last_goal_ = false;
  reason_ = HoldReason::kNotInitialised;
  ok_for_s_ = 0.0;
}

HoldReason SafetySupervisor::Check(const Pose& goal, const Pose& des,
                                   const TargetStatus& target) {
  if (!target.initialised) return HoldReason::kNotInitialised;
  if (!des.matrix().allFinite() || !goal.matrix().allFinite()) return HoldReason::kImplausibleJump;
  // The first reason in this order is the one reported: the root cause comes first (without
  // frames the uncertainty grows too).
  if (!(target.age_s <= options_.max_estimate_age_s &&
        target.age_s >= -options_.max_estimate_lead_s)) {
    return HoldReason::kStaleEstimate;
  }
  if (target.time_since_frame_s > options_.max_time_without_frame_s) return HoldReason::kNoFrames;
  if (!(target.sigma_p_m <= options_.max_sigma_p_m)) return HoldReason::kCovariance;
  if (has_last_des_ && (des.translation() - last_des_.translation()).norm() > options_.max_jump_m) {
    return HoldReason::kImplausibleJump;
  }
  const Eigen::Vector3d off = (goal.translation() - options_.W_workspace_center).cwiseAbs();
  if ((off.array() > options_.workspace_half_extent_m.array()).any()) return HoldReason::kWorkspace;
  return HoldReason::kNone;
}

void SafetySupervisor::Follow(double dt, const Pose& goal, const Vector6d& goal_twist) {
  // Per channel (translation, rotation): the goal's own velocity plus a correction of the
  // remaining error, no faster than one can still stop from with the acceleration bound, then
  // approached at that acceleration.
  const Eigen::Vector3d e_p = goal.translation() - X_.translation();
  const Eigen::Vector3d e_r = LogSo3(goal.linear() * X_.linear().transpose());
  const double k = 1.0 / options_.follow_time_constant_s;
  auto channel = [dt, k](const Eigen::Vector3d& e, const Eigen::Vector3d& v_goal,
                         Eigen::Ref<Eigen::Vector3d> v, double v_max, double a_max) {
    Eigen::Vector3d v_des = v_goal + k * e;
    const double dist = e.norm();
    const double cap = std::min(v_max, v_goal.norm() + std::sqrt(2.0 * a_max * dist));
    if (v_des.norm() > cap) v_des *= cap / v_des.norm();
    Eigen::Vector3d dv = v_des - v;
    const double dv_max = a_max * dt;
    if (dv.norm() > dv_max) dv *= dv_max / dv.norm();
    v += dv;
  };
  channel(e_p, goal_twist.head<3>(), V_.head<3>(), options_.max_speed_mps, options_.max_accel_mps2);
  channel(e_r, goal_twist.tail<3>(), V_.tail<3>(), options_.max_rate_radps,
          options_.max_angular_accel_radps2);
  X_.translation() += V_.head<3>() * dt;
  X_.linear() = ExpSo3(V_.tail<3>() * dt) * X_.linear();
}

const Pose& SafetySupervisor::Step(double dt, const Pose& goal, const Pose& des,
                                   const TargetStatus& target) {
  if (!(dt > 0.0)) return X_;
  const HoldReason r = Check(goal, des, target);
  Vector6d goal_twist = Vector6d::Zero();
  if (has_last_goal_ && goal.matrix().allFinite()) {
    goal_twist.head<3>() = (goal.translation() - last_goal_.translation()) / dt;
    goal_twist.tail<3>() = LogSo3(goal.linear() * last_goal_.linear().transpose()) / dt;
  }
  if (goal.matrix().allFinite()) {
    last_goal_ = goal;
    has_last_goal_ = true;
  }
  if (des.matrix().allFinite()) {
    last_des_ = des;
    has_last_des_ = true;
  }
  if (r != HoldReason::kNone) {
    if (reason_ == HoldReason::kNone) ++holds_;
    reason_ = r;
    ok_for_s_ = 0.0;
  } else if (reason_ != HoldReason::kNone) {
    ok_for_s_ += dt;
    if (ok_for_s_ >= options_.resume_after_s) reason_ = HoldReason::kNone;
  }
  // Holding: brake to rest where the command is; following: track the goal.
  if (holding()) {
    Follow(dt, X_, Vector6d::Zero());
  } else {
    Follow(dt, goal, goal_twist);
  }
  return X_;
}

}  // namespace mocomp
