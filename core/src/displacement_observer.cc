#include "mocomp/core/displacement_observer.h"

#include <algorithm>
#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/latency_span.h"
#include "mocomp/core/se3.h"

namespace mocomp {

double DisplacementObserverOptions::HistorySpan() const {
  return LatencySpan(ots.latency_s, history_s);
}

bool DisplacementObserverOptions::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(cutoff_hz > 0.0)) return fail("cutoff_hz must be positive");
  if (!(speed_gain_hz_per_mps >= 0.0)) return fail("speed_gain_hz_per_mps must be >= 0");
  if (!(max_cutoff_hz >= cutoff_hz)) return fail("max_cutoff_hz must be >= cutoff_hz");
  if (lowpass_poles != 1 && lowpass_poles != 2) return fail("lowpass_poles must be 1 or 2");
  if (!(characteristic_length_m >= 0.0)) return fail("characteristic_length_m must be >= 0");
  if (!NestedIsValid(ots, "ots", why)) return false;
  if (!(ots.latency_s >= 0.0)) return fail("ots.latency_s must be >= 0");
  if (!(robot_rate_hz > 0.0)) return fail("robot_rate_hz must be positive");
  if (!(history_s > 0.0)) return fail("history_s must be positive");
  if (!(max_jump_m > 0.0 && max_jump_rad > 0.0)) return fail("max_jump_m/rad must be positive");
  if (!(hold_after_s > 0.0)) return fail("hold_after_s must be positive");
  return true;
}

namespace {
int HistoryCapacity(const DisplacementObserverOptions& o) {
  ThrowUnlessValid(o, "DisplacementObserverOptions");
  return std::max(2, static_cast<int>(std::ceil(o.HistorySpan() * o.robot_rate_hz)) + 2);
}
}  // namespace

DisplacementObserver::DisplacementObserver(SerialChain nominal, const Pose& W_T_B,
                                           const Pose& H_T_M,
                                           const DisplacementObserverOptions& options)
    : nominal_(std::move(nominal)),
      W_T_B_(W_T_B),
      H_T_M_(H_T_M),
      B_T_W_(Inverse(W_T_B)),
      M_T_H_(Inverse(H_T_M)),
      options_(options),
      history_(HistoryCapacity(options), nominal_.num_joints()),
      lowpass_(options.lowpass_poles),
      cutoff_hz_(options.cutoff_hz) {}

bool DisplacementObserver::AddRobotState(double t_s, const JointVector& q) {
  const bool ok = history_.Push(t_s, q);
  if (!ok) ++counters_.robot_states_rejected;
  return ok;
}

ObservationResult DisplacementObserver::AddMarkerFrame(double t_rx_s, const Pose& W_T_M) {
  if (!std::isfinite(t_rx_s) || !W_T_M.matrix().allFinite()) {
    ++counters_.not_finite;
    return ObservationResult::kNotFinite;
  }
  // eq. (7): the frame's physical time.
  double t_phys = options_.ots.CaptureTime(t_rx_s);
  // A frame up to one robot cycle newer than the newest state (clock jitter) uses that state.
  if (!history_.empty() && t_phys > history_.newest_time() &&
      t_phys <= history_.newest_time() + 1.0 / options_.robot_rate_hz) {
    t_phys = history_.newest_time();
  }
  JointVector q;
  if (!history_.Interpolate(t_phys, &q)) {
    ++counters_.outside_history;
    return ObservationResult::kOutsideHistory;
  }
  const Pose Bk_T_H = nominal_.ForwardKinematics(q);
  // eq. (10): B_T_Bk[i] = W_T_B^-1 * W_T_M[i] * H_T_M^-1 * Bk_T_H(q(phi(i)))^-1.
  const Pose Z = B_T_W_ * W_T_M * M_T_H_ * Inverse(Bk_T_H);
  const PoseDistance jump = Distance(B_T_Bk(), Z);
  if (jump.translation_m > options_.max_jump_m || jump.rotation_rad > options_.max_jump_rad) {
    ++counters_.implausible_jump;
    return ObservationResult::kImplausibleJump;
  }
  if (has_observation_ && t_phys > last_accept_t_) {
    const PoseDistance moved = Distance(last_Bk_T_H_, Bk_T_H);
    const double speed =
        (moved.translation_m + options_.characteristic_length_m * moved.rotation_rad) /
        (t_phys - last_accept_t_);
    cutoff_hz_ = std::min(options_.max_cutoff_hz,
                          options_.cutoff_hz + options_.speed_gain_hz_per_mps * speed);
  }
  observation_ = Z;
  has_observation_ = true;
  last_accept_t_ = t_phys;
  last_Bk_T_H_ = Bk_T_H;
  ++counters_.accepted;
  return ObservationResult::kAccepted;
}

void DisplacementObserver::Step(double t_s, double dt_s) {
  // Between frames the low-pass keeps converging to the last observation (eq. 11); in a
  // blackout it holds: converging further to one noisy frame would not make it better.
  if (!has_observation_ || !(dt_s > 0.0) || Holding(t_s)) return;
  lowpass_.Step(observation_, cutoff_hz_, dt_s);
}

Pose DisplacementObserver::HandTarget(const Pose& W_T_M_des) const {
  return HandTargetFromMarkerTarget(W_T_B_, B_T_Bk(), W_T_M_des, H_T_M_);
}

bool DisplacementObserver::Holding(double t_s) const {
  return options_.ots.CaptureTime(t_s) - last_accept_t_ > options_.hold_after_s;
}

Pose HandTargetFromMarkerTarget(const Pose& W_T_B, const Pose& B_T_Bk, const Pose& W_T_M_des,
                                const Pose& H_T_M) {
  return Inverse(B_T_Bk) * Inverse(W_T_B) * W_T_M_des * Inverse(H_T_M);
}

}  // namespace mocomp
