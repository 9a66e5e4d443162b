#ifndef MOCOMP_CORE_OTS_STREAM_H_
#define MOCOMP_CORE_OTS_STREAM_H_

#include <string>

namespace mocomp {

// The optical tracker's frames as they arrive, whatever made them: how often, how late and which
// markers count. The part of a tracker's description that a simulator with its own noise model
// (a stereo rig, sim::StereoOtsOptions) shares with the estimators' OtsSetup, so that the two
// are copied as one struct, never field by field.
struct OtsStream {
  // Nominal frame rate (Hz): the spacing a gap in the frames is measured against.
  double rate_hz = 60.0;
  // A frame received at t_rx was taken at t_rx - latency_s (paper eq. 7). Either sign: negative
  // when the tracker's clock runs ahead of the receiver's. What holds a history sizes it from
  // this (LatencySpan(), latency_span.h) when its options are validated.
  double latency_s = 0.030;
  // Markers whose quality is below this are reported but not used.
  double quality_min = 0.5;

  // The physical time of a frame received at t_rx_s.
  double CaptureTime(double t_rx_s) const { return t_rx_s - latency_s; }
  // The receive time of a frame taken at t_capture_s.
  double ReceiveTime(double t_capture_s) const { return t_capture_s + latency_s; }
  bool IsValid(std::string* why) const;

  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("rate_hz", &rate_hz);
    a->Visit("latency_s", &latency_s);
    a->Visit("quality_min", &quality_min);
  }
};

}  // namespace mocomp

#endif  // MOCOMP_CORE_OTS_STREAM_H_
