#include "mocomp/core/ots_setup.h"

#include <cmath>

namespace mocomp {

bool OtsSetup::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(rate_hz > 0.0)) return fail("rate_hz must be positive");
  if (!(std::abs(latency_s) <= 10.0)) return fail("latency_s must be finite (|.| <= 10 s)");
  if (!(noise_lateral_m >= 0.0 && noise_along_m >= 0.0)) return fail("noise must be >= 0");
  if (!(quality_min >= 0.0 && quality_min <= 1.0)) return fail("quality_min must be in [0, 1]");
  for (const Eigen::Vector3d& c : W_cameras) {
    if (!c.allFinite()) return fail("camera centres must be finite");
  }
  return true;
}

}  // namespace mocomp
