#ifndef MOCOMP_CORE_OTS_SETUP_H_
#define MOCOMP_CORE_OTS_SETUP_H_

#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocomp/core/ots_stream.h"

namespace mocomp {

// The optical tracking system as everything downstream of it sees it (DESIGN.md section 5, a
// session's `ots:` section): one struct held by the EKF (OtsImuEkfOptions::ots), the
// displacement observer (DisplacementObserverOptions::ots), a calibration session and the
// simulator's OTS model, so that a latency or a noise figure is set in one place and copied
// whole, not field by field. Its stream (OtsStream: rate, latency, quality threshold) is
// what the target simulator's stereo rig shares with it.
struct OtsSetup : OtsStream {
  // Per-marker noise (1 sigma, m) across and along the line of sight from the mean of the
  // camera centres; without camera centres, noise_along_m in every direction.
  double noise_lateral_m = 1.0e-4;
  double noise_along_m = 3.0e-4;
  std::vector<Eigen::Vector3d> W_cameras;  // camera centres in W

  bool IsValid(std::string* why) const;

  template <class Archive>
  void Serialize(Archive* a) {
    OtsStream::Serialize(a);
    a->Visit("noise_lateral", &noise_lateral_m);
    a->Visit("noise_along", &noise_along_m);
    a->Visit("cameras", &W_cameras);
  }
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_OTS_SETUP_H_
