#include "mocomp/sim/tracking_experiment.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"

namespace mocomp::sim {

TrackingScenario TrackingScenario::Default() {
  TrackingScenario s;
  s.target.markers = {{0.05, 0.0, 0.0}, {-0.03, 0.06, 0.0}, {-0.04, -0.05, 0.01}, {0.0, 0.01, 0.07}};
  s.O_T_U = MakePose({0.01, -0.02, -0.015}, {0.0, 0.0, M_PI / 2});
  // The OTS world is not level: gravity is tilted by 20 deg and points mostly along +y (down
  // in the camera image).
  s.W_g = ExpSo3({0.35, 0.0, 0.1}) * Eigen::Vector3d(0.0, 9.81, 0.0);
  s.hand_held.W_T_O0 = MakePose({0.0, 0.05, 1.9}, {M_PI, 0.0, 0.0});
  s.hand_held.translation_amplitude_m = 0.06;
  s.hand_held.rotation_amplitude_rad = 0.2;
  s.breathing_motion.W_T_O0 = s.hand_held.W_T_O0;
  s.phases = {{8.0, 12.0, {0, 1}}, {15.0, 18.0, {2}}, {21.0, 21.4, {}}, {25.0, 27.0, {1, 3}}};
  return s;
}

bool TrackingScenario::IsValid(std::string* why) const {
  auto fail = [why](const std::string& m) {
    if (why) *why = m;
    return false;
  };
  if (!(duration_s > 0.0)) return fail("duration_s must be positive");
  if (target.markers.size() < 3 || target.markers.size() > 16) {
    return fail("the target needs 3 to 16 markers");
  }
  std::string inner;
  if (!imu.IsValid(&inner)) return fail("imu: " + inner);
  if (!ots.IsValid(&inner)) return fail("ots: " + inner);
  if (!(ots_rate_hz > 0.0 && ots_latency_s >= 0.0)) return fail("ots rate/latency invalid");
  if (!(std::abs(W_g.norm() - 9.81) < 0.1)) return fail("|W_g| must be about 9.81 m/s^2");
  for (const OcclusionPhase& p : phases) {
    if (!(p.end_s > p.start_s)) return fail("an occlusion phase must end after it starts");
    for (int j : p.visible) {
      if (j < 0 || j >= static_cast<int>(target.markers.size())) {
        return fail("an occlusion phase names a marker the target does not have");
      }
    }
  }
  return true;
}

TrackingSession SimulateTrackingSession(const TrackingScenario& sc) {
  ThrowUnlessValid(sc, "TrackingScenario");
  std::unique_ptr<TargetMotion> motion;
  if (sc.breathing) {
    motion = std::make_unique<BreathingMotion>(sc.breathing_motion);
  } else {
    HandHeldMotionOptions h = sc.hand_held;
    h.seed = sc.seed;
    motion = std::make_unique<HandHeldMotion>(h);
  }
  ImuModel imu(sc.imu, sc.O_T_U, sc.W_g, sc.seed * 7919u + 1u);
  StereoOts ots(sc.ots, sc.seed * 104729u + 3u);

  TrackingSession session;
  OtsImuEkfOptions& f = session.filter;
  f.gyro_noise_density = sc.imu.gyro_noise_density;
  f.accel_noise_density = sc.imu.accel_noise_density;
  f.gyro_bias_walk = sc.imu.gyro_bias_walk;
  f.accel_bias_walk = sc.imu.accel_bias_walk;
  f.imu_rate_hz = sc.imu.rate_hz;
  f.ots_latency_s = sc.ots_latency_s;
  f.quality_min = sc.quality_min;
  const Eigen::Vector2d noise = ots.NoiseAt(motion->W_T_O(0.0).translation());
  f.noise_lateral_m = noise.x();
  f.noise_along_m = noise.y();
  f.W_cameras = ots.CameraCentres();
  f.target = sc.target;
  f.O_T_U = sc.O_T_U;
  f.W_g = sc.W_g;
  session.ots_rate_hz = sc.ots_rate_hz;

  const double imu_dt = 1.0 / sc.imu.rate_hz;
  const int64_t n_imu = static_cast<int64_t>(std::floor(sc.duration_s / imu_dt));
  session.imu.reserve(n_imu + 1);
  session.truth_W_T_O.reserve(n_imu + 1);
  for (int64_t k = 0; k <= n_imu; ++k) {
    const double t = k * imu_dt;
    session.imu.push_back(imu.Sample(*motion, t));
    session.truth_W_T_O.push_back({t, motion->W_T_O(t)});
  }

  const double ots_dt = 1.0 / sc.ots_rate_hz;
  std::vector<MarkerObservation> seen;
  for (int64_t i = 0;; ++i) {
    const double t = i * ots_dt;  // capture time
    if (t + sc.ots_latency_s > sc.duration_s) break;
    const Pose W_T_O = motion->W_T_O(t);
    std::vector<Occluder> occluders;
    for (const OcclusionPhase& p : sc.phases) {
      if (t < p.start_s || t >= p.end_s) continue;
      for (int j = 0; j < static_cast<int>(sc.target.markers.size()); ++j) {
        if (std::find(p.visible.begin(), p.visible.end(), j) != p.visible.end()) continue;
        const Eigen::Vector3d W_p = W_T_O * sc.target.markers[j];
        for (const Eigen::Vector3d& c : ots.CameraCentres()) {
          occluders.push_back({W_p + 0.03 * (c - W_p).normalized(), Eigen::Vector3d::Constant(0.005)});
        }
      }
    }
    ots.SetOccluders(occluders);
    ots.Observe(sc.target, W_T_O, &seen);
    OtsFrame frame;
    frame.t_rx_s = t + sc.ots_latency_s;
    for (const MarkerObservation& o : seen) frame.Add(o);
    session.ots.push_back(frame);
  }
  return session;
}

}  // namespace mocomp::sim
