#ifndef MOCOMP_SIM_SIMULATED_ROBOT_H_
#define MOCOMP_SIM_SIMULATED_ROBOT_H_

#include <cstdint>
#include <deque>
#include <memory>
#include <random>
#include <vector>

#include "mocomp/core/arm_model.h"
#include "mocomp/core/task_space_controller.h"
#include "mocomp/sim/joint_controller.h"
#include "mocomp/sim/ots_model.h"
#include "mocomp/sim/sea_arm.h"
#include "mocomp/sim/task_space_experiment.h"

namespace mocomp::sim {

// The robot side of the paper's setup: the true flexible-joint arm (Bullet) with its own joint
// controller, its marker body seen by the OTS, and the task-space controller with the
// displacement observer that only knows the nominal model and registration. One call of Sense
// and one of Act per robot cycle.
class SimulatedRobot {
 public:
  // world_seed fixes the true arm and registration, noise_seed the sensor noise.
  SimulatedRobot(const TaskSpaceScenario& scenario, TaskSpaceControllerOptions controller,
                 uint64_t world_seed, uint64_t noise_seed);
  ~SimulatedRobot();

  // Reads the robot's sensors at time t_s (eq. 8), captures an OTS frame of the marker body
  // when one is due (lost when ots_lost is true or fewer than 3 markers fit) and delivers the
  // frames whose latency has passed to the observer. Returns the true W_T_M at t_s.
  const Pose& Sense(double t_s, bool ots_lost);

  // Runs the task-space controller towards W_T_M_des and steps the arm by one cycle.
  const TaskSpaceController::Command& Act(double t_s, const Pose& W_T_M_des);

  // What the robot believes its marker pose is at the start, W_T_B * Bk_T_H(q_hat) * H_T_M.
  const Pose& W_T_M_start_nominal() const { return W_T_M_start_nominal_; }
  const Pose& W_T_M_true() const { return W_T_M_true_; }
  const TaskSpaceController& controller() const { return *controller_; }
  const SeaArm& arm() const { return *arm_; }
  double dt_s() const { return dt_s_; }
  int64_t frames_accepted() const { return frames_accepted_; }
  int64_t frames_lost() const { return frames_lost_; }

 private:
  struct Pending {
    double t_rx_s;
    Pose W_T_M;
  };
  TaskSpaceScenario sc_;
  double dt_s_;
  ArmModel truth_;
  SerialChain chain_true_;
  JointVector K_nom_;
  Pose W_T_M_start_nominal_;
  std::mt19937_64 noise_rng_;
  std::unique_ptr<OtsModel> ots_;
  std::unique_ptr<SeaArm> arm_;
  std::unique_ptr<JointController> joint_controller_;
  std::unique_ptr<TaskSpaceController> controller_;
  std::deque<Pending> pending_;
  std::vector<MarkerObservation> observations_;
  double next_capture_s_ = 0.0;
  JointVector tau_meas_, q_hat_;
  Pose W_T_M_true_ = Pose::Identity();
  int64_t frames_accepted_ = 0, frames_lost_ = 0;
};

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_SIMULATED_ROBOT_H_
