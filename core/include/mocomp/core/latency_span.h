#ifndef MOCOMP_CORE_LATENCY_SPAN_H_
#define MOCOMP_CORE_LATENCY_SPAN_H_

#include <algorithm>
#include <cmath>

namespace mocomp {

// A delayed OTS frame is matched with what happened at its physical time (t_rx - latency,
// eq. 7), so every buffer of the past (the EKF's states, the observer's robot states) must
// reach back over the latency and a few frame intervals more (late frames, jitter). This is the
// one rule for all of them: options give the latency and, if they like, a longer span; the
// span that is used is derived when the options are validated, so a user sets the latency once.
inline constexpr double kLatencyMarginS = 0.1;

// The span (s) a buffer must cover for an OTS latency of `latency_s` (either sign: a tracker
// whose clock is ahead of the IMU's is as far off) and at least `at_least_s`.
inline double LatencySpan(double latency_s, double at_least_s) {
  return std::max(at_least_s, std::abs(latency_s) + kLatencyMarginS);
}

}  // namespace mocomp

#endif  // MOCOMP_CORE_LATENCY_SPAN_H_
