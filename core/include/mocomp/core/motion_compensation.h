#ifndef MOCOMP_CORE_MOTION_COMPENSATION_H_
#define MOCOMP_CORE_MOTION_COMPENSATION_H_

#include <string>

#include <Eigen/Core>

#include "mocomp/core/adaptive_velocity_filter.h"
#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"
#include "mocomp/core/motion_predictor.h"
#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/safety_supervisor.h"
#include "mocomp/core/se3_lowpass.h"

namespace mocomp {

enum class CompensationMode {
  kPaper,       // paper V.B: W_T_M_des = W_T_O * O_T_M_des, low-passed, nothing added
  kPredictive,  // the same, predicted across the low-pass and arm delays with the target's motion
};
CompensationMode ParseCompensationMode(const std::string& name);  // "paper", "predictive"
const char* CompensationModeName(CompensationMode mode);

struct MotionCompensatorOptions {
  CompensationMode mode = CompensationMode::kPredictive;
  // The commanded-pose low-pass of kPaper (paper: 10 Hz, first order).
  double command_cutoff_hz = 10.0;
  // kPredictive smooths with two first-order poles at 2 x predictive_cutoff_hz, whose delay
  // (that of one pole at predictive_cutoff_hz) it predicts away. The second pole keeps the
  // command's acceleration bounded where the EKF's estimate steps at an update: 0.3 mm steps
  // at 60 Hz drove a single 10 Hz pole into the supervisor's 5 m/s^2 bound on most cycles;
  // two poles at 8 Hz stay below 3.9 m/s^2 (seeds 1-5) for 6 % more RMS error.
  double predictive_cutoff_hz = 4.0;
  // kPredictive: the delay of the arm from the IK target to the marker pose (s), added to the
  // low-pass delay 1 / (2 pi f_c) and the age of the estimate for the prediction. With the
  // joint controller's velocity and acceleration feed-forward the simulated arm has none
  // (0 gave the smallest error of 0, 4, 10 and 20 ms).
  double arm_delay_s = 0.0;
  // kPredictive: the translation is predicted with the velocity of an AdaptiveVelocityFilter on
  // the estimate's position, whose bandwidth follows the motion, instead of the EKF's noisier
  // velocity.
  bool adaptive_velocity = true;
  // The adaptive velocity is multiplied by this before the prediction. The observers that win on
  // hand-held motion (2 and 4 Hz) overstate the speed of slower motion: a zero-lag third-order
  // observer's velocity response 1 - s^3 / (s + w)^3 exceeds 1 below w (+9 % at half of w), and
  // the blend came out 4-7 % fast on the default scenario, so the tool led the target by 2-3 ms
  // (measured by regressing the tool error on the true velocity). 0.95 takes that out.
  double adaptive_velocity_gain = 0.95;
  // kPredictive: the velocity v is shrunk by |v|^2 / (|v|^2 + s^2) with s this (m/s), the
  // Wiener gain of a velocity known to s: where the target moves slower than its velocity is
  // known, predicting with it adds more noise than lag it removes (breathing: 0.298 mm RMS
  // without, 0.292, 0.287, 0.285 mm with 3, 6, 10 mm/s; hand-held motion moves at 100 mm/s and
  // does not notice, though its maximum rises from 1.16 to 1.19 and 1.25 mm). 0: off.
  double velocity_noise_mps = 0.006;
  // kPredictive: a respiratory model predicts the translation across the whole delay, from
  // the OTS latency to the arm (issue 19): recursive least squares on the motion's own past
  // (MotionPredictor), fed with the filter's position at each fused frame and blended with the
  // velocity's prediction by the weight that fitted the frames since best, so that where the
  // motion does not repeat the velocity's prediction takes over (docs/breathing.md: breathing
  // 0.254 -> 0.211 mm median RMS on 21 traces, hand-held 0.404 -> 0.308 mm; off by default,
  // since the fast scenario loses, 0.511 -> 0.526 mm).
  bool respiratory_prediction = false;
  // Its regression: on this many steps between frames respiratory_step_s apart (order 12 of
  // 0.1 s steps sees the last 1.2 s: the respiratory traces' study, docs/prediction.md).
  int respiratory_order = 12;
  double respiratory_step_s = 0.1;
  AdaptiveVelocityFilterOptions velocity_filter;
  SafetySupervisorOptions supervisor;

  bool IsValid(std::string* why) const;

  // The keys of a `compensator:` section (the supervisor has a section of its own).
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("mode", &mode);
    a->Visit("command_cutoff_hz", &command_cutoff_hz);
    a->Visit("predictive_cutoff_hz", &predictive_cutoff_hz);
    a->Visit("arm_delay_s", &arm_delay_s);
    a->Visit("adaptive_velocity", &adaptive_velocity);
    a->Visit("adaptive_velocity_gain", &adaptive_velocity_gain);
    a->Visit("velocity_noise_mps", &velocity_noise_mps);
    a->Visit("respiratory_prediction", &respiratory_prediction);
    a->Visit("respiratory_order", &respiratory_order);
    a->Visit("respiratory_step_s", &respiratory_step_s);
  }
};

template <>
struct FieldNames<CompensationMode> {
  static bool Parse(const std::string& name, CompensationMode* m) {
    if (name != "paper" && name != "predictive") return false;
    *m = ParseCompensationMode(name);
    return true;
  }
  static std::string Name(const CompensationMode& m) { return CompensationModeName(m); }
  static const char* Expected() { return "paper or predictive"; }
};

// The latency-compensated target estimate the compensator follows (from the EKF).
struct TargetEstimate {
  bool initialised = false;
  Pose W_T_O = Pose::Identity();
  Eigen::Vector3d W_v_O = Eigen::Vector3d::Zero();  // velocity of O's origin (m/s)
  Eigen::Vector3d W_w_O = Eigen::Vector3d::Zero();  // angular rate of O (rad/s), in W
  double time_since_frame_s = 0.0;
  double sigma_p_m = 0.0;
  double age_s = 0.0;  // how old the estimate is at the robot cycle (kPredictive predicts it away)
  // O's origin at the newest fused frame's capture time as the filter holds it (m, in W), how
  // long before the estimate's own time that frame was captured (s: the OTS latency and the
  // frames missed since) and the tracker's frame period (s): the respiratory model learns from
  // these, which are not predicted across the latency.
  Eigen::Vector3d W_p_O_at_frame = Eigen::Vector3d::Zero();
  double frame_age_s = 0.0;
  double frame_period_s = 0.0;
};

// Paper V.B: turns the target estimate into the command of the robot's marker body, through
// the desired relative pose O_T_M_des (a virtual tool), the commanded-pose low-pass and the
// safety supervisor. Step() does not allocate or throw.
class MotionCompensator {
 public:
  // Throws std::invalid_argument for invalid options.
  explicit MotionCompensator(const MotionCompensatorOptions& options);

  // Starts at rest with the robot's marker at W_T_M.
  void Reset(const Pose& W_T_M);

  // One robot cycle: returns the commanded W_T_M.
  const Pose& Step(double dt_s, const TargetEstimate& target, const Pose& O_T_M_des);

  // How far ahead kPredictive predicts the target (s): the delay of its low-pass and the arm's.
  // 0 for kPaper. A caller with a desired relative trajectory passes O_T_M_des this far ahead.
  double prediction_horizon_s() const;

  const SafetySupervisor& supervisor() const { return supervisor_; }
  const AdaptiveVelocityFilter& velocity_filter() const { return velocity_filter_; }
  // With respiratory_prediction: the weight of the respiratory model's prediction in the
  // command's (0 before it has learnt, or where it predicts worse than the velocity).
  double respiratory_weight() const { return respiratory_weight_; }
  // The desired pose before the low-pass and the supervisor.
  const Pose& desired() const { return desired_; }

 private:
  MotionCompensatorOptions options_;
  // kPaper: one pole at command_cutoff_hz; kPredictive: two for predictive_cutoff_hz.
  Se3LowPassCascade lowpass_;
  SafetySupervisor supervisor_;
  AdaptiveVelocityFilter velocity_filter_;
  bool estimate_running_ = false;
  Eigen::Vector3d last_W_p_now_ = Eigen::Vector3d::Zero();
  Pose desired_ = Pose::Identity();
  // The translation predicted for now + ahead_s from the velocity's prediction W_p_velocity,
  // weighed against the respiratory model; feeds the model each newly fused frame.
  Eigen::Vector3d PredictRespiratory(const TargetEstimate& target, const Eigen::Vector3d& W_p_now,
                                     const Eigen::Vector3d& W_v, double ahead_s);
  double time_s_ = 0.0;  // since Reset
  // The respiratory model, set up at the first fused frame (its horizon follows the latency).
  MotionPredictor respiratory_;
  bool respiratory_started_ = false;
  double respiratory_horizon_s_ = 0.0;
  double last_frame_t_s_ = -1e300;
  double respiratory_weight_ = 0.0;
};

// The compensator's view of the EKF's newest state.
TargetEstimate TargetEstimateFromEkf(const OtsImuEkf& ekf);

}  // namespace mocomp

#endif  // MOCOMP_CORE_MOTION_COMPENSATION_H_
