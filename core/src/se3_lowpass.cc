#include "mocomp/core/se3_lowpass.h"

#include <cmath>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"

namespace mocomp {

double LowPassAlpha(double cutoff_hz, double dt_s) {
  return 1.0 - std::exp(-2.0 * M_PI * cutoff_hz * dt_s);
}

const Pose& Se3LowPass::Step(const Pose& Z, double cutoff_hz, double dt_s) {
  const double alpha = LowPassAlpha(cutoff_hz, dt_s);
  // eq. (11): X <- X * Exp(alpha * Log(X^-1 * Z)).
  X_ = X_ * ExpSe3(alpha * LogSe3(Inverse(X_) * Z));
  // Re-orthonormalise so that rounding does not accumulate over hours at 3 kHz.
  const Eigen::Quaterniond q(X_.linear());
  X_.linear() = q.normalized().toRotationMatrix();
  return X_;
}

Se3LowPassCascade::Se3LowPassCascade(int poles, const Pose& initial)
    : poles_(poles), first_(initial), last_(initial) {
  MOCOMP_THROW_UNLESS(poles == 1 || poles == 2, "Se3LowPassCascade: poles must be 1 or 2");
}

void Se3LowPassCascade::Reset(const Pose& X) {
  first_.Reset(X);
  last_.Reset(X);
}

const Pose& Se3LowPassCascade::Step(const Pose& Z, double cutoff_hz, double dt_s) {
  if (poles_ == 1) {
    last_.Reset(first_.Step(Z, cutoff_hz, dt_s));
  } else {
    last_.Step(first_.Step(Z, 2.0 * cutoff_hz, dt_s), 2.0 * cutoff_hz, dt_s);
  }
  return last_.value();
}

}  // namespace mocomp
