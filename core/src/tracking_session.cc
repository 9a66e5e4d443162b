#include "mocomp/core/tracking_session.h"

#include <algorithm>
#include <cmath>

#include "mocomp/core/se3.h"

namespace mocomp {

bool TruthAt(const std::vector<StampedPose>& truth, double t, Pose* T, double max_gap_s) {
  if (truth.empty() || t < truth.front().t_s || t > truth.back().t_s) return false;
  auto it = std::lower_bound(truth.begin(), truth.end(), t,
                             [](const StampedPose& a, double x) { return a.t_s < x; });
  if (it == truth.begin()) {
    *T = it->T;
    return true;
  }
  const StampedPose& b = *it;
  const StampedPose& a = *(it - 1);
  if (std::abs(b.t_s - t) < 1e-12) {
    *T = b.T;
    return true;
  }
  if (b.t_s - a.t_s > max_gap_s) return false;  // a gap in the truth
  *T = Interpolate(a.T, b.T, (t - a.t_s) / (b.t_s - a.t_s));
  return true;
}

}  // namespace mocomp
