#ifndef MOCOMP_SIM_POSE_STREAMS_H_
#define MOCOMP_SIM_POSE_STREAMS_H_

#include <cstdint>
#include <vector>

#include "mocomp/core/frames.h"
#include "mocomp/core/tracking_session.h"

namespace mocomp::sim {

// Two unsynchronised pose streams of one hand-guided motion, for the time-offset calibration:
// a hand moving smoothly for 40 s (slow sweeps and faster wobbles, so that its angular-speed
// profile has features), B_i = B(t) at 50 Hz from t = 0 and A_i = Z B(t + offset) X^-1 at 30 Hz
// from t = 0.013 s, each pose perturbed on the right by Gaussian noise of noise_m per axis
// (translation) and noise_rad per axis (rotation).
struct PoseStreams {
  std::vector<StampedPose> A, B;
  Pose X, Z;  // the truth
};

PoseStreams SimulatePoseStreams(double offset_s, double noise_m, double noise_rad, uint64_t seed);

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_POSE_STREAMS_H_
