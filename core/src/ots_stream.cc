#include "mocomp/core/ots_stream.h"

#include <cmath>

namespace mocomp {

bool OtsStream::IsValid(std::string* why) const {
  auto fail = [why](const char* m) {
    if (why) *why = m;
    return false;
  };
  if (!(rate_hz > 0.0)) return fail("rate_hz must be positive");
  if (!(std::abs(latency_s) <= 10.0)) return fail("latency_s must be finite (|.| <= 10 s)");
  if (!(quality_min >= 0.0 && quality_min <= 1.0)) return fail("quality_min must be in [0, 1]");
  return true;
}

}  // namespace mocomp
