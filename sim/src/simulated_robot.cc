#include "mocomp/sim/simulated_robot.h"

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"
#include "mocomp/sim/kinematic_errors.h"

namespace mocomp::sim {

SimulatedRobot::SimulatedRobot(const TaskSpaceScenario& sc, TaskSpaceControllerOptions copt,
                               uint64_t world_seed, uint64_t noise_seed)
    : sc_(sc),
      dt_s_(1.0 / sc.robot_rate_hz),
      chain_true_(sc.nominal_arm.dh),
      noise_rng_(noise_seed) {
  ThrowUnlessValid(sc, "TaskSpaceScenario");
  std::mt19937_64 world_rng(world_seed);
  const ArmModel& nominal = sc.nominal_arm;
  truth_ = sc.perfect_model ? nominal : PerturbArm(nominal, sc.errors, &world_rng);
  chain_true_ = truth_.Chain();
  const SerialChain chain_nominal = nominal.Chain();
  K_nom_ = nominal.Stiffness();

  // The registration the robot knows: calibrated at the start pose, up to a small residual.
  // At rest the measured link position is off by the stiffness error times the gravity load.
  const JointVector g0 = GravityModel(truth_).Torques(sc.q_start);
  const JointVector q_hat0 =
      sc.q_start + g0.cwiseQuotient(truth_.Stiffness()) - g0.cwiseQuotient(K_nom_);
  Pose W_T_B_nom = sc.W_T_B;
  const Pose H_T_M_nom = sc.H_T_M;
  if (!sc.perfect_model) {
    const Pose W_T_M0 = sc.W_T_B * chain_true_.ForwardKinematics(sc.q_start) * sc.H_T_M;
    W_T_B_nom = W_T_M0 * Inverse(chain_nominal.ForwardKinematics(q_hat0) * H_T_M_nom);
    W_T_B_nom = PerturbPose(W_T_B_nom, sc.errors.registration_sigma_m,
                            sc.errors.registration_sigma_rad, &world_rng);
  }
  W_T_M_start_nominal_ = W_T_B_nom * chain_nominal.ForwardKinematics(q_hat0) * H_T_M_nom;

  ots_ = std::make_unique<OtsModel>(sc.ots, noise_rng_());
  arm_ = std::make_unique<SeaArm>(truth_, sc.q_start, dt_s_, sc.physics_substeps);
  joint_controller_ = std::make_unique<JointController>(
      nominal,
      JointControllerGains::Tuned(nominal, sc.joint_bandwidth_hz, sc.joint_damping_ratio,
                                  sc.joint_torque_gain, sc.joint_integral_hz),
      dt_s_);
  copt.observer.ots = sc.ots;  // the setup, not the simulator's quality model
  copt.observer.robot_rate_hz = sc.robot_rate_hz;
  controller_ =
      std::make_unique<TaskSpaceController>(chain_nominal, W_T_B_nom, H_T_M_nom, sc.q_start, copt);
  controller_->Reset(q_hat0);
  tau_meas_.resize(truth_.num_joints());
}

SimulatedRobot::~SimulatedRobot() = default;

const Pose& SimulatedRobot::Sense(double t, bool ots_lost) {
  std::normal_distribution<double> n01(0.0, 1.0);
  for (int i = 0; i < tau_meas_.size(); ++i) {
    tau_meas_[i] = arm_->tau()[i] + sc_.torque_sensor_noise_nm * n01(noise_rng_);
  }
  // eq. (8): the link-side position from motor position and joint torque.
  q_hat_ = arm_->theta() - tau_meas_.cwiseQuotient(K_nom_);
  W_T_M_true_ = sc_.W_T_B * chain_true_.ForwardKinematics(arm_->q()) * sc_.H_T_M;

  // The OTS: capture at its rate, deliver after its latency.
  if (t + 1e-12 >= next_capture_s_) {
    next_capture_s_ += 1.0 / sc_.ots.rate_hz;
    if (ots_lost) {
      ++frames_lost_;
    } else {
      ots_->Observe(sc_.robot_markers, W_T_M_true_, &observations_);
      const PointSetFitResult fit =
          FitPointSet(sc_.robot_markers, observations_.data(),
                      static_cast<int>(observations_.size()), sc_.ots.quality_min);
      if (fit.ok) {
        pending_.push_back({t + sc_.ots.latency_s, fit.W_T_body});
      } else {
        ++frames_lost_;
      }
    }
  }
  while (!pending_.empty() && pending_.front().t_rx_s <= t + 1e-12) {
    if (controller_->AddMarkerFrame(pending_.front().t_rx_s, pending_.front().W_T_M) ==
        ObservationResult::kAccepted) {
      ++frames_accepted_;
    }
    pending_.pop_front();
  }
  return W_T_M_true_;
}

const TaskSpaceController::Command& SimulatedRobot::Act(double t, const Pose& W_T_M_des) {
  const TaskSpaceController::Command& cmd = controller_->Step(t, dt_s_, q_hat_, W_T_M_des);
  arm_->Step(
      joint_controller_->Update(cmd.q_d, cmd.qd_d, arm_->theta(), arm_->theta_dot(), tau_meas_));
  return cmd;
}

}  // namespace mocomp::sim
