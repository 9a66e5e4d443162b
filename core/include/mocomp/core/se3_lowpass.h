#ifndef MOCOMP_CORE_SE3_LOWPASS_H_
#define MOCOMP_CORE_SE3_LOWPASS_H_

#include "mocomp/core/frames.h"

namespace mocomp {

// The discrete first-order low-pass gain for a cutoff f_c (Hz) and a step dt (s):
// alpha = 1 - exp(-2 pi f_c dt). A constant input is approached as 1 - exp(-t / tau) with
// tau = 1 / (2 pi f_c), whatever dt is.
double LowPassAlpha(double cutoff_hz, double dt_s);

// First-order low-pass on SE(3) (DESIGN.md section 3, paper eq. 11):
//   X <- X * Exp(alpha * Log(X^-1 * Z)).
// Between new inputs Z it keeps converging to the last one, so it also interpolates a slow
// measurement to a fast control rate.
class Se3LowPass {
 public:
  explicit Se3LowPass(const Pose& initial = Pose::Identity()) : X_(initial) {}

  void Reset(const Pose& X) { X_ = X; }

  // One step of length dt_s towards Z with the given cutoff. Returns the new state.
  const Pose& Step(const Pose& Z, double cutoff_hz, double dt_s);

  const Pose& value() const { return X_; }

 private:
  Pose X_;
};

// One or two Se3LowPass poles in series, placed so that either delays a ramp by
// 1 / (2 pi f_c): one pole at f_c, or two at 2 f_c. Two poles pass about as much noise, but
// their output moves without a velocity step when the input steps (an OTS frame, an EKF
// update), so what differentiates it (an acceleration feed-forward, a speed bound) stays quiet.
class Se3LowPassCascade {
 public:
  // Throws std::invalid_argument unless poles is 1 or 2.
  explicit Se3LowPassCascade(int poles, const Pose& initial = Pose::Identity());

  void Reset(const Pose& X);

  // One step of length dt_s towards Z for the ramp delay of cutoff_hz. Returns the output.
  const Pose& Step(const Pose& Z, double cutoff_hz, double dt_s);

  const Pose& value() const { return last_.value(); }
  int poles() const { return poles_; }

 private:
  int poles_;
  Se3LowPass first_, last_;  // with one pole, last_ follows first_ exactly
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_SE3_LOWPASS_H_
