#ifndef MOCOMP_CORE_SAFETY_SUPERVISOR_H_
#define MOCOMP_CORE_SAFETY_SUPERVISOR_H_

#include <cstdint>
#include <string>

#include <Eigen/Core>

#include "mocomp/core/frames.h"

namespace mocomp {

// Why the supervisor holds.
enum class HoldReason {
  kNone,
  kNotInitialised,   // no target estimate yet
  kNoFrames,         // no target frame fused for too long (occlusion, outliers only)
  kStaleEstimate,    // the estimate is too old (no IMU samples) or from the future (IMU clock)
  kCovariance,       // the target's position uncertainty is too large
  kImplausibleJump,  // the target estimate moved faster than a target can
  kWorkspace,        // the command left the workspace box
};
const char* HoldReasonName(HoldReason reason);

struct SafetySupervisorOptions {
  double max_time_without_frame_s = 0.25;
  // An estimate older than this is not followed: without IMU samples it does not move, and a
  // robot following it would stand still against a moving target.
  double max_estimate_age_s = 0.1;
  // Nor one stamped later than now by more than this: the IMU's clock is off.
  double max_estimate_lead_s = 0.01;
  double max_sigma_p_m = 2e-3;
  // A step of the target estimate larger than this within one cycle is a jump, not a target
  // (the EKF's updates move it by a fraction of a millimetre).
  double max_jump_m = 0.005;
  // The workspace box of the commanded marker pose, in W.
  Eigen::Vector3d W_workspace_center = Eigen::Vector3d::Zero();
  Eigen::Vector3d workspace_half_extent_m = Eigen::Vector3d::Constant(1e3);
  // Bounds of the command in every state: speed and acceleration, translation and rotation.
  double max_speed_mps = 0.5;
  double max_accel_mps2 = 5.0;
  double max_rate_radps = 2.0;
  double max_angular_accel_radps2 = 20.0;
  // How fast the command closes a gap to the goal beyond following its velocity (s).
  double follow_time_constant_s = 0.01;
  // The target must be trustworthy this long before the robot follows it again.
  double resume_after_s = 0.2;

  bool IsValid(std::string* why) const;

  // The keys of a `supervisor:` section: the limits a user sets; the estimate's age and lead
  // and the follow time constant are the design's.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("max_time_without_frame_s", &max_time_without_frame_s);
    a->Visit("max_sigma_p_m", &max_sigma_p_m);
    a->Visit("max_jump_m", &max_jump_m);
    a->Visit("workspace_center_m", &W_workspace_center);
    a->Visit("workspace_half_extent_m", &workspace_half_extent_m);
    a->Visit("max_speed_mps", &max_speed_mps);
    a->Visit("max_accel_mps2", &max_accel_mps2);
    a->Visit("max_rate_radps", &max_rate_radps);
    a->Visit("max_angular_accel_radps2", &max_angular_accel_radps2);
    a->Visit("resume_after_s", &resume_after_s);
  }
};

// The last stage before the robot: it passes the desired pose on while the target estimate is
// trustworthy and the command stays in its workspace, and otherwise holds (decelerates to rest
// at bounded acceleration). The command it gives never exceeds the speed and acceleration
// bounds, so it neither steps nor jumps, also when it resumes. Step() does not allocate or throw.
class SafetySupervisor {
 public:
  struct TargetStatus {
    bool initialised = false;
    double time_since_frame_s = 0.0;
    double sigma_p_m = 0.0;
    double age_s = 0.0;  // of the estimate at this cycle
  };

  explicit SafetySupervisor(const SafetySupervisorOptions& options);

  // Restarts at rest at W_T_M.
  void Reset(const Pose& W_T_M);

  // One robot cycle: the pose to follow (the smoothed desired marker pose), the raw desired
  // pose that the plausibility checks look at, and the target's status. Returns the command.
  const Pose& Step(double dt_s, const Pose& W_T_M_goal, const Pose& W_T_M_raw,
                   const TargetStatus& target);

  bool holding() const { return reason_ != HoldReason::kNone; }
  HoldReason reason() const { return reason_; }
  int64_t holds() const { return holds_; }  // number of times it started to hold
  const Pose& command() const { return X_; }
  const Vector6d& twist() const { return V_; }  // [v (m/s) in W; w (rad/s) in W]

 private:
  HoldReason Check(const Pose& W_T_M_goal, const Pose& W_T_M_raw, const TargetStatus& target);
  void Follow(double dt_s, const Pose& goal, const Vector6d& goal_twist);

  SafetySupervisorOptions options_;
  Pose X_ = Pose::Identity();
  Vector6d V_ = Vector6d::Zero();
  Pose last_des_ = Pose::Identity(), last_goal_ = Pose::Identity();
  bool has_last_des_ = false, has_last_goal_ = false;
  HoldReason reason_ = HoldReason::kNotInitialised;
  double ok_for_s_ = 0.0;
  int64_t holds_ = 0;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_SAFETY_SUPERVISOR_H_
