#include "mocomp/core/motion_compensation.h"

#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"

namespace mocomp {

CompensationMode ParseCompensationMode(const std::string& name) {
  if (name == "paper") return CompensationMode::kPaper;
  if (name == "predictive") return CompensationMode::kPredictive;
  throw std::invalid_argument("unknown compensation mode '" + name + "' (paper, predictive)");
}

const char* CompensationModeName(CompensationMode mode) {
  return mode == CompensationMode::kPaper ? "paper" : "predictive";
}

bool MotionCompensatorOptions::IsValid(std::string* why) const {
  if (!(command_cutoff_hz > 0.0 && predictive_cutoff_hz > 0.0 && arm_delay_s >= 0.0)) {
    if (why) *why = "command_cutoff_hz, predictive_cutoff_hz must be positive, arm_delay_s >= 0";
    return false;
  }
  if (!(velocity_noise_mps >= 0.0)) {
    if (why) *why = "velocity_noise_mps must be >= 0";
    return false;
  }
  if (!(adaptive_velocity_gain > 0.0 && adaptive_velocity_gain <= 2.0)) {
    if (why) *why = "adaptive_velocity_gain must be in (0, 2]";
    return false;
  }
  return NestedIsValid(supervisor, "supervisor", why) &&
         NestedIsValid(velocity_filter, "velocity_filter", why);
}

MotionCompensator::MotionCompensator(const MotionCompensatorOptions& options)
    : options_(options),
      lowpass_(options.mode == CompensationMode::kPredictive ? 2 : 1),
      supervisor_(options.supervisor),
      velocity_filter_(options.velocity_filter) {
  ThrowUnlessValid(options_, "MotionCompensatorOptions");
}

void MotionCompensator::Reset(const Pose& W_T_M) {
  lowpass_.Reset(W_T_M);
  supervisor_.Reset(W_T_M);
  velocity_filter_running_ = false;
  desired_ = W_T_M;
}

const Pose& MotionCompensator::Step(double dt, const TargetEstimate& target,
                                    const Pose& O_T_M_des) {
  if (!target.initialised) {
    velocity_filter_running_ = false;
  } else {
    Pose W_T_O = target.W_T_O;
    if (options_.mode == CompensationMode::kPredictive) {
      // The estimate is age_s old; bring it to now with its own velocity.
      const Eigen::Vector3d W_p_now = W_T_O.translation() + target.W_v_O * target.age_s;
      Eigen::Vector3d W_v = target.W_v_O;
      if (options_.adaptive_velocity) {
        // A jump of the estimate (a re-initialisation) would ring in the slow observers.
        if (!velocity_filter_running_ ||
            (W_p_now - last_W_p_now_).norm() > options_.supervisor.max_jump_m) {
          velocity_filter_.Reset(W_p_now, target.W_v_O);
        }
        velocity_filter_running_ = true;
        last_W_p_now_ = W_p_now;
        W_v = options_.adaptive_velocity_gain * velocity_filter_.Step(dt, W_p_now, target.W_v_O);
      }
      if (options_.velocity_noise_mps > 0.0) {
        const double v2 = W_v.squaredNorm();
        W_v *= v2 / (v2 + options_.velocity_noise_mps * options_.velocity_noise_mps);
      }
      const double ahead = prediction_horizon_s();
      W_T_O.translation() = W_p_now + W_v * ahead;
      W_T_O.linear() = ExpSo3(target.W_w_O * (ahead + target.age_s)) * W_T_O.linear();
    }
    // Paper eq. (2): W_T_M_des = W_T_O * O_T_M_des.
    desired_ = W_T_O * O_T_M_des;
    // Two poles in kPredictive: the command's velocity does not step when the estimate does.
    lowpass_.Step(desired_,
                  options_.mode == CompensationMode::kPredictive ? options_.predictive_cutoff_hz
                                                                 : options_.command_cutoff_hz,
                  dt);
  }
  SafetySupervisor::TargetStatus status;
  status.initialised = target.initialised;
  // Both counted to now: the estimate itself is age_s old.
  status.time_since_frame_s = target.time_since_frame_s + target.age_s;
  status.age_s = target.age_s;
  status.sigma_p_m = target.sigma_p_m;
  return supervisor_.Step(dt, lowpass_.value(), desired_, status);
}

double MotionCompensator::prediction_horizon_s() const {
  if (options_.mode != CompensationMode::kPredictive) return 0.0;
  // A first-order low-pass delays a ramp by 1 / (2 pi f_c); the arm adds its own delay.
  // Two poles at 2 f_c delay a ramp by 2 / (2 pi 2 f_c) = 1 / (2 pi f_c) too.
  return 1.0 / (2.0 * M_PI * options_.predictive_cutoff_hz) + options_.arm_delay_s;
}

TargetEstimate TargetEstimateFromEkf(const OtsImuEkf& ekf) {
  TargetEstimate e;
  e.initialised = ekf.initialised();
  if (!e.initialised) return e;
  const EkfState& x = ekf.state();
  e.W_T_O = ekf.W_T_O();
  const Eigen::Vector3d W_w = x.W_q_U * ekf.AngularRate();
  e.W_w_O = W_w;
  e.W_v_O = x.W_v_U + W_w.cross(e.W_T_O.translation() - x.W_p_U);
  e.time_since_frame_s = ekf.options().ots.CaptureTime(ekf.time_s()) - ekf.last_fused_time_s();
  e.sigma_p_m = std::sqrt(ekf.covariance().topLeftCorner<3, 3>().diagonal().maxCoeff());
  return e;
}

}  // namespace mocomp
