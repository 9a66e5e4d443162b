#include "mocomp/core/task_space_controller.h"

#include "mocomp/core/check.h"

namespace mocomp {

bool TaskSpaceControllerOptions::IsValid(std::string* why) const {
  return NestedIsValid(observer, "observer", why) && NestedIsValid(ik, "ik", why);
}

TaskSpaceController::TaskSpaceController(SerialChain nominal, const Pose& W_T_B, const Pose& H_T_M,
                                         const JointVector& q_posture,
                                         const TaskSpaceControllerOptions& options)
    : options_(options),
      W_T_B_(W_T_B),
      H_T_M_(H_T_M),
      q_posture_(q_posture),
      observer_(nominal, W_T_B, H_T_M, options.observer),
      ik_(nominal, options.ik) {
  ThrowUnlessValid(options_, "TaskSpaceControllerOptions");
  MOCOMP_THROW_UNLESS(q_posture.size() == nominal.num_joints(),
                      "TaskSpaceController: posture needs " << nominal.num_joints() << " entries");
  Reset(q_posture);
}

void TaskSpaceController::Reset(const JointVector& q) {
  ik_.Reset(q);
  command_.q_d = ik_.q();
  command_.qd_d = ik_.qdot();
}

Pose TaskSpaceController::B_T_Bk_in_use() const {
  return options_.use_observer ? observer_.B_T_Bk() : Pose::Identity();
}

const TaskSpaceController::Command& TaskSpaceController::Step(double t_s, double dt_s,
                                                              const JointVector& q_measured,
                                                              const Pose& W_T_M_des) {
  observer_.AddRobotState(t_s, q_measured);
  observer_.Step(t_s, dt_s);
  // eq. (12) with the correction in use.
  const Pose Bk_T_H_des = HandTargetFromMarkerTarget(W_T_B_, B_T_Bk_in_use(), W_T_M_des, H_T_M_);
  command_.ik = ik_.Step(Bk_T_H_des, q_posture_, dt_s);
  command_.q_d = ik_.q();
  command_.qd_d = ik_.qdot();
  command_.observer_holding = observer_.Holding(t_s);
  return command_;
}

}  // namespace mocomp
