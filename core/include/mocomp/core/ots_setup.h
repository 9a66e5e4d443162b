#ifndef MOCOMP_CORE_OTS_SETUP_H_
#define MOCOMP_CORE_OTS_SETUP_H_

#include <string>
#include <vector>

#include <Eigen/Core>

namespace mocomp {

// The optical tracking system as everything downstream of it sees it (DESIGN.md section 5, a
// session's `ots:` section): one struct held by the EKF (OtsImuEkfOptions::ots), the
// displacement observer (DisplacementObserverOptions::ots), a calibration session and the
// simulator's OTS model, so that a latency or a noise figure is set in one place and copied
// whole, not field by field.
struct OtsSetup {
  // Nominal frame rate (Hz): the spacing a gap in the frames is measured against.
  double rate_hz = 60.0;
  // A frame received at t_rx was taken at t_rx - latency_s (paper eq. 7). Either sign: negative
  // when the tracker's clock runs ahead of the receiver's. What holds a history sizes it from
  // this (LatencySpan(), latency_span.h) when its options are validated.
  double latency_s = 0.030;
  // Markers whose quality is below this are reported but not used.
  double quality_min = 0.5;
  // Per-marker noise (1 sigma, m) across and along the line of sight from the mean of the
  // camera centres; without camera centres, noise_along_m in every direction.
  double noise_lateral_m = 1.0e-4;
  double noise_along_m = 3.0e-4;
  std::vector<Eigen::Vector3d> W_cameras;  // camera centres in W

  // The physical time of a frame received at t_rx_s.
  double CaptureTime(double t_rx_s) const { return t_rx_s - latency_s; }
  bool IsValid(std::string* why) const;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rate_hz", &rate_hz);
    a->Visit("latency_s", &latency_s);
    a->Visit("quality_min", &quality_min);
    a->Visit("noise_lateral", &noise_lateral_m);
    a->Visit("noise_along", &noise_along_m);
    a->Visit("cameras", &W_cameras);
  }
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_OTS_SETUP_H_
