#include "mocomp/sim/trace_motion.h"

#include <algorithm>
#include <cmath>

#include "mocomp/core/check.h"

namespace mocomp::sim {

TraceMotion::TraceMotion(const Pose& W_T_O0, std::vector<double> t, std::vector<Eigen::Vector3d> y,
                         double start_s)
    : W_T_O0_(W_T_O0), t_(std::move(t)), y_(std::move(y)) {
  const size_t n = t_.size();
  MOCOMP_THROW_UNLESS(n >= 4 && y_.size() == n, "TraceMotion: 4 or more samples needed");
  const Eigen::Vector3d y0 = y_[0];
  const double t0 = t_[0];
  for (size_t i = 0; i < n; ++i) {
    MOCOMP_THROW_UNLESS(std::isfinite(t_[i]) && y_[i].allFinite(),
                        "TraceMotion: sample " << i << " is not finite");
    MOCOMP_THROW_UNLESS(i == 0 || t_[i] > t_[i - 1],
                        "TraceMotion: time must increase (sample " << i << ")");
    t_[i] += start_s - t0;
    y_[i] -= y0;
  }
  // Natural cubic spline: tridiagonal system for the second derivatives (Thomas algorithm).
  m_.assign(n, Eigen::Vector3d::Zero());
  std::vector<double> c(n, 0.0);
  std::vector<Eigen::Vector3d> d(n, Eigen::Vector3d::Zero());
  for (size_t i = 1; i + 1 < n; ++i) {
    const double h0 = t_[i] - t_[i - 1], h1 = t_[i + 1] - t_[i];
    const double a = h0, b = 2.0 * (h0 + h1), cc = h1;
    const Eigen::Vector3d r = 6.0 * ((y_[i + 1] - y_[i]) / h1 - (y_[i] - y_[i - 1]) / h0);
    const double denom = b - a * c[i - 1];
    c[i] = cc / denom;
    d[i] = (r - a * d[i - 1]) / denom;
  }
  for (size_t i = n - 2; i >= 1; --i) {
    m_[i] = d[i] - c[i] * m_[i + 1];
    if (i == 1) break;
  }
}

Pose TraceMotion::W_T_O(double t) const {
  Pose T = W_T_O0_;
  if (t <= t_.front()) return T;
  if (t >= t_.back()) {
    T.translation() += y_.back();
    return T;
  }
  const size_t i = static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  const double h = t_[i + 1] - t_[i];
  const double a = (t_[i + 1] - t) / h, b = (t - t_[i]) / h;
  T.translation() += a * y_[i] + b * y_[i + 1] +
                     ((a * a * a - a) * m_[i] + (b * b * b - b) * m_[i + 1]) * (h * h) / 6.0;
  return T;
}

}  // namespace mocomp::sim
