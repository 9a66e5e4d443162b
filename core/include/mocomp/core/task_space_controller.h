#ifndef MOCOMP_CORE_TASK_SPACE_CONTROLLER_H_
#define MOCOMP_CORE_TASK_SPACE_CONTROLLER_H_

#include <string>

#include "mocomp/core/differential_ik.h"
#include "mocomp/core/displacement_observer.h"
#include "mocomp/core/frames.h"
#include "mocomp/core/serial_chain.h"

namespace mocomp {

struct TaskSpaceControllerOptions {
  // When false the observer still runs (its correction can be logged) but the IK target is the
  // uncorrected eq. (12) with B_T_Bk = I: the robot as it is without the paper's method.
  bool use_observer = true;
  DisplacementObserverOptions observer;
  DifferentialIkOptions ik;

  bool IsValid(std::string* why) const;
};

// Accurate task-space control (paper III): the displacement observer corrects the target of a
// differential IK whose joint positions the robot's own joint controller tracks. It does not
// touch that controller, so the robot keeps its dynamics.
class TaskSpaceController {
 public:
  struct Command {
    JointVector q_d;   // link-side joint position for the joint controller (rad)
    JointVector qd_d;  // and its velocity (rad/s)
    DifferentialIkStatus ik;
    bool observer_holding = true;
  };

  // Throws std::invalid_argument for invalid options or a posture of the wrong size.
  TaskSpaceController(SerialChain nominal, const Pose& W_T_B, const Pose& H_T_M,
                      const JointVector& q_posture, const TaskSpaceControllerOptions& options);

  // Restarts the IK at q (the observer's correction is kept).
  void Reset(const JointVector& q);

  // One robot cycle at time t_s: q_measured is the link-side position (eq. 8), W_T_M_des the
  // desired pose of the marker body in W. Does not allocate or throw.
  const Command& Step(double t_s, double dt_s, const JointVector& q_measured,
                      const Pose& W_T_M_des);

  // An OTS frame of the robot's marker body received at t_rx_s.
  ObservationResult AddMarkerFrame(double t_rx_s, const Pose& W_T_M) {
    return observer_.AddMarkerFrame(t_rx_s, W_T_M);
  }

  // The correction in use: the observer's, or identity when use_observer is false.
  Pose B_T_Bk_in_use() const;
  const DisplacementObserver& observer() const { return observer_; }
  const Command& last_command() const { return command_; }

 private:
  TaskSpaceControllerOptions options_;
  Pose W_T_B_, H_T_M_;
  JointVector q_posture_;
  DisplacementObserver observer_;
  DifferentialIk ik_;
  Command command_;
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_TASK_SPACE_CONTROLLER_H_
