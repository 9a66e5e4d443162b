#ifndef MOCOMP_CORE_DIFFERENTIAL_IK_H_
#define MOCOMP_CORE_DIFFERENTIAL_IK_H_

#include <string>

#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"
#include "mocomp/core/serial_chain.h"

namespace mocomp {

struct DifferentialIkOptions {
  // Fraction of the task-space error removed per step (1 = all of it, to first order).
  double task_gain = 1.0;
  // Damping of the least-squares solve, J^T (J J^T + lambda^2 I)^-1, far from singularities (m).
  double damping_min = 1e-4;
  // Damping grows to this value as the smallest singular value of J drops below
  // singular_threshold (Nakamura/Chiaverini damping).
  double damping_max = 0.05;
  double singular_threshold = 0.02;
  // Null-space posture task: rate (1/s) at which q is pulled towards the posture.
  double posture_gain_per_s = 2.0;
  // Margin (rad) inside the joint limits where a null-space push starts, and a hard clamp at
  // the limit itself.
  double limit_margin_rad = 0.1;
  // Joint speed limit (rad/s); a step that would exceed it is scaled down as a whole.
  double max_joint_speed_rad_s = 2.0;

  bool IsValid(std::string* why) const;

  // A task-space config's `ik:` section (angles in deg).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("task_gain", &task_gain);
    a->Visit("damping_min", &damping_min);
    a->Visit("damping_max", &damping_max);
    a->Visit("singular_threshold", &singular_threshold);
    a->Visit("posture_gain_per_s", &posture_gain_per_s);
    a->Visit("limit_margin_deg", &limit_margin_rad, kDegPerRad);
    a->Visit("max_joint_speed_deg_s", &max_joint_speed_rad_s, kDegPerRad);
  }
};

// What one IK step did.
struct DifferentialIkStatus {
  double position_error_m = 0.0;  // task error before the step
  double rotation_error_rad = 0.0;
  double min_singular_value = 0.0;  // of the Jacobian (position rows in m)
  bool speed_limited = false;
  bool joint_limited = false;
};

// Damped least-squares differential inverse kinematics, one step per control cycle, with a
// null-space posture task and joint limits. It integrates its own commanded joint positions q,
// which a joint controller then tracks. Step() does not allocate and does not throw.
class DifferentialIk {
 public:
  // Throws std::invalid_argument when the options are invalid.
  DifferentialIk(SerialChain chain, const DifferentialIkOptions& options);

  // Restarts from q (clamped into the limits) with zero velocity.
  void Reset(const JointVector& q);

  // One cycle of dt_s towards the hand pose Bk_T_H_des, with q_posture as the null-space goal.
  DifferentialIkStatus Step(const Pose& Bk_T_H_des, const JointVector& q_posture, double dt_s);

  const JointVector& q() const { return q_; }
  const JointVector& qdot() const { return qdot_; }
  const SerialChain& chain() const { return chain_; }

 private:
  SerialChain chain_;
  DifferentialIkOptions options_;
  JointVector q_;
  JointVector qdot_;
  JointVector q_min_, q_max_;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_DIFFERENTIAL_IK_H_
