#include "mocomp/core/motion_compensation.h"

#include <algorithm>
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
  if (respiratory_order < 1 || respiratory_order > MotionPredictorOptions::kMaxOrder ||
      !(respiratory_step_s > 0.0 && respiratory_step_s <= 1.0)) {
    if (why) *why = "respiratory_order must be in [1, 24], respiratory_step_s in (0, 1] s";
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
  estimate_running_ = false;
  desired_ = W_T_M;
  time_s_ = 0.0;
  respiratory_started_ = false;
  last_frame_t_s_ = -1e300;
  respiratory_weight_ = 0.0;
}

Eigen::Vector3d MotionCompensator::PredictRespiratory(const TargetEstimate& target,
                                                      const Eigen::Vector3d& W_p_now,
                                                      const Eigen::Vector3d& W_v, double ahead_s) {
  const Eigen::Vector3d W_p_velocity = W_p_now + W_v * ahead_s;
  respiratory_weight_ = 0.0;
  const double period_s = target.frame_period_s;
  if (!(period_s > 0.0)) return W_p_velocity;
  // The frame's capture time on this clock.
  const double frame_t_s = time_s_ - target.age_s - target.frame_age_s;
  if (frame_t_s > last_frame_t_s_ + 1e-9) {
    if (!respiratory_started_) {
      // The cycle that first sees a frame sees it at its smallest age (the latency); on
      // average the command is half a period later. The velocity bridges the difference.
      MotionPredictorOptions o;
      o.method = PredictionMethod::kBlend;
      o.blend_least_squares = true;
      o.horizon_s = target.frame_age_s + target.age_s + 0.5 * period_s + ahead_s;
      o.order = options_.respiratory_order;
      o.stride = std::max(1, static_cast<int>(std::lround(options_.respiratory_step_s / period_s)));
      o.stride = std::min(o.stride, MotionPredictorOptions::kMaxSpan / o.order);
      // A horizon the predictor refuses (a frame age that is not finite, or seconds long)
      // leaves the velocity to predict: Step does not throw.
      if (!o.IsValid(nullptr)) return W_p_velocity;
      respiratory_ = MotionPredictor(o);
      respiratory_horizon_s_ = o.horizon_s;
      respiratory_started_ = true;
    }
    // What the velocity predicts for the same time as the model, to weigh the two by.
    const Eigen::Vector3d W_p_alternative =
        W_p_now + W_v * (frame_t_s + respiratory_horizon_s_ - time_s_);
    respiratory_.Add(frame_t_s, target.W_p_O_at_frame, &W_p_alternative);
    last_frame_t_s_ = frame_t_s;
  }
  if (!respiratory_.has_linear()) return W_p_velocity;
  // The model predicts for its newest frame + its horizon; the velocity bridges the rest, which
  // grows while frames are missing: beyond two periods the velocity alone predicts.
  const double bridge_s = time_s_ + ahead_s - (last_frame_t_s_ + respiratory_horizon_s_);
  if (bridge_s > 2.0 * period_s) return W_p_velocity;
  respiratory_weight_ = respiratory_.rls_weight();
  const Eigen::Vector3d W_p_model = respiratory_.LinearPrediction() + W_v * bridge_s;
  return respiratory_weight_ * W_p_model + (1.0 - respiratory_weight_) * W_p_velocity;
}

const Pose& MotionCompensator::Step(double dt, const TargetEstimate& target,
                                    const Pose& O_T_M_des) {
  time_s_ += dt;
  if (!target.initialised) {
    estimate_running_ = false;
    respiratory_started_ = false;
  } else {
    Pose W_T_O = target.W_T_O;
    if (options_.mode == CompensationMode::kPredictive) {
      // The estimate is age_s old; bring it to now with its own velocity.
      const Eigen::Vector3d W_p_now = W_T_O.translation() + target.W_v_O * target.age_s;
      Eigen::Vector3d W_v = target.W_v_O;
      // A jump of the estimate (a re-initialisation) would ring in the slow observers and the
      // respiratory model's steps.
      const bool jumped = !estimate_running_ ||
                          (W_p_now - last_W_p_now_).norm() > options_.supervisor.max_jump_m;
      estimate_running_ = true;
      last_W_p_now_ = W_p_now;
      if (jumped) respiratory_started_ = false;
      if (options_.adaptive_velocity) {
        if (jumped) velocity_filter_.Reset(W_p_now, target.W_v_O);
        W_v = options_.adaptive_velocity_gain * velocity_filter_.Step(dt, W_p_now, target.W_v_O);
      }
      if (options_.velocity_noise_mps > 0.0) {
        const double v2 = W_v.squaredNorm();
        W_v *= v2 / (v2 + options_.velocity_noise_mps * options_.velocity_noise_mps);
      }
      const double ahead = prediction_horizon_s();
      W_T_O.translation() = options_.respiratory_prediction
                                ? PredictRespiratory(target, W_p_now, W_v, ahead)
                                : Eigen::Vector3d(W_p_now + W_v * ahead);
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
  e.W_p_O_at_frame = ekf.W_p_O_AtLastFrame();
  e.frame_age_s = ekf.time_s() - ekf.last_fused_time_s();
  e.frame_period_s = 1.0 / ekf.options().ots.rate_hz;
  return e;
}

}  // namespace mocomp
