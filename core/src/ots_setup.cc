#include "mocomp/core/ots_setup.h"

namespace mocomp {

bool OtsSetup::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!OtsStream::IsValid(why)) return false;
  if (!(noise_lateral_m >= 0.0 && noise_along_m >= 0.0)) return fail("noise must be >= 0");
  for (const Eigen::Vector3d& c : W_cameras) {
    if (!c.allFinite()) return fail("camera centres must be finite");
  }
  return true;
}

}  // namespace mocomp
