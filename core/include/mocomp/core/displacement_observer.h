#ifndef MOCOMP_CORE_DISPLACEMENT_OBSERVER_H_
#define MOCOMP_CORE_DISPLACEMENT_OBSERVER_H_

#include <cstdint>
#include <string>

#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"
#include "mocomp/core/ots_setup.h"
#include "mocomp/core/robot_state_history.h"
#include "mocomp/core/se3_lowpass.h"
#include "mocomp/core/serial_chain.h"

namespace mocomp {

struct DisplacementObserverOptions {
  // Cutoff of the correction low-pass at rest, eq. (11). The paper uses 0.5 Hz.
  double cutoff_hz = 0.5;
  // Speed scheduling (not in the paper): the correction B_T_Bk only changes when the arm moves,
  // so the cutoff rises with the hand's speed, f_c = cutoff_hz + speed_gain * v, up to
  // max_cutoff_hz. At rest the filter is as quiet as the paper's; during a move it lags less,
  // but lets more of the OTS noise through, and a robot that follows a moving target never
  // rests: 5 Hz per m/s (1 Hz at 0.1 m/s) halves the settling after a move and keeps motion
  // compensation quieter than 20 did (README). 0 gives the paper's fixed low-pass.
  double speed_gain_hz_per_mps = 5.0;
  double max_cutoff_hz = 4.0;
  // 1: the paper's first-order low-pass (eq. 11). 2 (not in the paper): two poles at twice the
  // cutoff, which delay a ramp as much as one pole at the cutoff and pass as much noise, but
  // whose output moves without a velocity step when a frame comes: one pole jumps in slope at
  // every frame, and the joint controller's acceleration feed-forward, the second difference of
  // the command, had to be low-passed at 5 Hz to stay quiet, which delayed it.
  int lowpass_poles = 2;
  // Converts the hand's angular speed into a speed (m/s) for the scheduling.
  double characteristic_length_m = 0.1;
  // The OTS that sees the robot's marker body: its latency (>= 0 here) sets the physical time
  // of a frame (eq. 7, OtsSetup::CaptureTime) and the span of the history.
  OtsSetup ots;
  // Length of the robot-state history (s), at least: it always spans the latency and 0.1 s more
  // (HistorySpan(), latency_span.h), as the EKF's buffer does. The robot rate fills it.
  double history_s = 0.25;
  double robot_rate_hz = 3000.0;
  // An observation further than this from the current correction is rejected as implausible
  // (a swapped marker body, a reflection).
  double max_jump_m = 0.010;
  double max_jump_rad = 0.1;
  // Without an accepted frame for this long the observer reports that it holds its correction.
  double hold_after_s = 0.1;

  // The span (s) of the robot-state history: LatencySpan(ots.latency_s, history_s).
  double HistorySpan() const;
  bool IsValid(std::string* why) const;

  // A task-space config's `observer:` section: the observer's own tuning (max_jump in deg). The
  // OTS and the robot rate are the setup's and come from their own sections.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("cutoff_hz", &cutoff_hz);
    a->Visit("speed_gain_hz_per_mps", &speed_gain_hz_per_mps);
    a->Visit("max_cutoff_hz", &max_cutoff_hz);
    a->Visit("lowpass_poles", &lowpass_poles);
    a->Visit("characteristic_length_m", &characteristic_length_m);
    a->Visit("history_s", &history_s);
    a->Visit("max_jump_m", &max_jump_m);
    a->Visit("max_jump_deg", &max_jump_rad, kDegPerRad);
    a->Visit("hold_after_s", &hold_after_s);
  }
};

enum class ObservationResult {
  kAccepted,
  kNotFinite,       // NaN or Inf in the measured pose or time
  kOutsideHistory,  // physical time older than the history or newer than the latest robot state
  kImplausibleJump,
};

struct DisplacementObserverCounters {
  int64_t accepted = 0;
  int64_t not_finite = 0;
  int64_t outside_history = 0;
  int64_t implausible_jump = 0;
  int64_t robot_states_rejected = 0;
};

// The Cartesian displacement observer (paper III.C). It keeps a short history of the robot's
// link-side joint positions; each OTS frame of the robot's marker body is compared with the
// nominal kinematics at the frame's physical time (eq. 10), the observed correction B_T_Bk is
// low-passed at the robot rate (eq. 11) and corrects the IK target (eq. 12, DESIGN.md form).
// Between OTS frames the low-pass keeps converging to the last observation; when no frame has
// come for hold_after_s (a marker blackout) it holds the correction it has.
//
// AddRobotState, AddMarkerFrame and Step do not allocate and do not throw.
class DisplacementObserver {
 public:
  // nominal: the kinematic model. W_T_B, H_T_M: the registration the robot knows.
  // Throws std::invalid_argument for invalid options.
  DisplacementObserver(SerialChain nominal, const Pose& W_T_B, const Pose& H_T_M,
                       const DisplacementObserverOptions& options);

  // Records the link-side q at time t_s (call once per robot cycle). False when rejected.
  bool AddRobotState(double t_s, const JointVector& q);

  // An OTS frame of the robot's marker body, received at t_rx_s.
  ObservationResult AddMarkerFrame(double t_rx_s, const Pose& W_T_M);

  // Advances the low-pass by dt_s at time t_s (call once per robot cycle).
  void Step(double t_s, double dt_s);

  // The filtered correction B_T_Bk* (eq. 11; the second pole's output with two poles).
  const Pose& B_T_Bk() const { return lowpass_.value(); }
  // The latest accepted raw observation B_T_Bk[i] (eq. 10).
  const Pose& last_observation() const { return observation_; }

  // Eq. (12): the hand pose for the IK, Bk_T_H_des = B_T_Bk*^-1 W_T_B^-1 W_T_M_des H_T_M^-1.
  Pose HandTarget(const Pose& W_T_M_des) const;

  // True when no frame was accepted within hold_after_s before t_s.
  bool Holding(double t_s) const;
  double current_cutoff_hz() const { return cutoff_hz_; }
  const DisplacementObserverCounters& counters() const { return counters_; }
  const DisplacementObserverOptions& options() const { return options_; }

 private:
  SerialChain nominal_;
  Pose W_T_B_, H_T_M_, B_T_W_, M_T_H_;
  DisplacementObserverOptions options_;
  RobotStateHistory history_;
  Se3LowPassCascade lowpass_;
  Pose observation_ = Pose::Identity();
  bool has_observation_ = false;
  double last_accept_t_ = -1e300;  // physical time of the last accepted frame
  Pose last_Bk_T_H_ = Pose::Identity();
  double cutoff_hz_;
  DisplacementObserverCounters counters_;
};

// Eq. (12) with a given correction: Bk_T_H_des = B_T_Bk^-1 W_T_B^-1 W_T_M_des H_T_M^-1.
Pose HandTargetFromMarkerTarget(const Pose& W_T_B, const Pose& B_T_Bk, const Pose& W_T_M_des,
                                const Pose& H_T_M);

}  // namespace mocomp

#endif  // MOCOMP_CORE_DISPLACEMENT_OBSERVER_H_
