#include "mocomp/core/tracking_estimate.h"

#include <stdexcept>

namespace mocomp {

TrackingMode ParseTrackingMode(const std::string& name) {
  if (name == "tight") return TrackingMode::kTight;
  if (name == "loose") return TrackingMode::kLoose;
  if (name == "ots-only") return TrackingMode::kOtsOnly;
  throw std::invalid_argument("unknown tracking mode '" + name + "' (tight, loose, ots-only)");
}

const char* TrackingModeName(TrackingMode mode) {
  switch (mode) {
    case TrackingMode::kTight:
      return "tight";
    case TrackingMode::kLoose:
      return "loose";
    case TrackingMode::kOtsOnly:
      return "ots-only";
  }
  return "?";
}

}  // namespace mocomp
