#include "mocomp/sim/tracking_experiment.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <string>

#include "mocomp/core/check.h"
#include "mocomp/core/se3.h"
#include "mocomp/sim/trace_motion.h"

namespace mocomp::sim {

bool OcclusionPhase::IsValid(std::string* why) const {
  if (!(end_s > start_s)) {
    if (why) *why = "an occlusion phase must end after it starts";
    return false;
  }
  for (int m : visible) {
    if (m < 0 || m >= OtsFrame::kMaxMarkers) {
      if (why) {
        *why = "visible: marker indices in [0, " + std::to_string(OtsFrame::kMaxMarkers - 1) +
               "] expected, not " + std::to_string(m);
      }
      return false;
    }
  }
  return true;
}

TrackingScenario TrackingScenario::Default() {
  TrackingScenario s;
  s.target.markers = {
      {0.05, 0.0, 0.0}, {-0.03, 0.06, 0.0}, {-0.04, -0.05, 0.01}, {0.0, 0.01, 0.07}};
  s.O_T_U = MakePose({0.01, -0.02, -0.015}, {0.0, 0.0, M_PI / 2});
  // The OTS world is not level: gravity is tilted by 20 deg and points mostly along +y (down
  // in the camera image).
  s.W_g = ExpSo3({0.35, 0.0, 0.1}) * Eigen::Vector3d(0.0, 9.81, 0.0);
  s.hand_held.W_T_O0 = MakePose({0.0, 0.05, 1.9}, {M_PI, 0.0, 0.0});
  s.hand_held.translation_amplitude_m = Eigen::Vector3d::Constant(0.06);
  s.hand_held.rotation_amplitude_rad = Eigen::Vector3d::Constant(0.2);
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
  if (!NestedIsValid(imu, "imu", why) || !NestedIsValid(ots, "ots", why) ||
      !NestedIsValid(hand_held, "hand_held", why) || !NestedIsValid(filter_motion, "filter", why)) {
    return false;
  }
  if (!(std::abs(W_g.norm() - 9.81) < 0.1)) return fail("|W_g| must be about 9.81 m/s^2");
  for (const OcclusionPhase& p : phases) {
    if (!p.IsValid(why)) return false;
    for (int j : p.visible) {
      if (j < 0 || j >= static_cast<int>(target.markers.size())) {
        return fail("an occlusion phase names a marker the target does not have");
      }
    }
  }
  return true;
}

namespace {
std::unique_ptr<TargetMotion> MakeMotion(const TrackingScenario& sc) {
  ThrowUnlessValid(sc, "TrackingScenario");
  if (!sc.trace_t_s.empty()) {
    return std::make_unique<TraceMotion>(sc.hand_held.W_T_O0, sc.trace_t_s,
                                         sc.trace_W_displacement_m, sc.trace_start_s);
  }
  if (sc.breathing) return std::make_unique<BreathingMotion>(sc.breathing_motion);
  HandHeldMotionOptions h = sc.hand_held;
  h.seed = sc.seed;
  return std::make_unique<HandHeldMotion>(h);
}
}  // namespace

TargetSensors::TargetSensors(const TrackingScenario& sc)
    : sc_(sc),
      motion_(MakeMotion(sc)),
      imu_(sc.imu, sc.O_T_U, sc.W_g, sc.seed * 7919u + 1u),
      ots_(sc.ots, sc.seed * 104729u + 3u) {}

TargetSensors::~TargetSensors() = default;

OtsImuEkfOptions TargetSensors::FilterOptions() const {
  OtsImuEkfOptions f;
  f.imu = sc_.imu;  // the setup; the initial biases stay the simulator's
  static_cast<OtsStream&>(f.ots) = sc_.ots;
  const Eigen::Vector2d noise = ots_.NoiseAt(motion_->W_T_O(0.0).translation());
  f.ots.noise_lateral_m = noise.x();
  f.ots.noise_along_m = noise.y();
  f.ots.W_cameras = ots_.CameraCentres();
  f.target = sc_.target;
  f.O_T_U = sc_.O_T_U;
  f.W_g = sc_.W_g;
  static_cast<MotionModelOptions&>(f) = sc_.filter_motion;
  return f;
}

OtsFrame TargetSensors::Frame(double t, const std::vector<Occluder>& extra) {
  const Pose W_T_O = motion_->W_T_O(t);
  std::vector<Occluder> occluders = extra;
  for (const OcclusionPhase& p : sc_.phases) {
    if (t < p.start_s || t >= p.end_s) continue;
    for (int j = 0; j < static_cast<int>(sc_.target.markers.size()); ++j) {
      if (std::find(p.visible.begin(), p.visible.end(), j) != p.visible.end()) continue;
      const Eigen::Vector3d W_p = W_T_O * sc_.target.markers[j];
      for (const Eigen::Vector3d& c : ots_.CameraCentres()) {
        occluders.push_back(
            {W_p + 0.03 * (c - W_p).normalized(), Eigen::Vector3d::Constant(0.005)});
      }
    }
  }
  ots_.SetOccluders(occluders);
  ots_.Observe(sc_.target, W_T_O, &seen_);
  OtsFrame frame;
  frame.t_rx_s = sc_.ots.ReceiveTime(t);
  for (const MarkerObservation& o : seen_) frame.Add(o);
  return frame;
}

TrackingSession SimulateTrackingSession(const TrackingScenario& sc) {
  TargetSensors sensors(sc);
  TrackingSession session;
  session.filter = sensors.FilterOptions();
  const double imu_dt = 1.0 / sc.imu.rate_hz;
  const int64_t n_imu = static_cast<int64_t>(std::floor(sc.duration_s / imu_dt));
  session.imu.reserve(n_imu + 1);
  session.truth_W_T_O.reserve(n_imu + 1);
  for (int64_t k = 0; k <= n_imu; ++k) {
    const double t = k * imu_dt;
    session.imu.push_back(sensors.Imu(t));
    session.truth_W_T_O.push_back({t, sensors.motion().W_T_O(t)});
  }
  const double ots_dt = 1.0 / sc.ots.rate_hz;
  for (int64_t i = 0;; ++i) {
    const double t = i * ots_dt;  // capture time
    const double t_rx = sc.ots.ReceiveTime(t);
    if (t_rx > sc.duration_s) break;
    if (t_rx < 0.0) continue;  // stamped before the session's clock starts
    session.ots.push_back(sensors.Frame(t));
  }
  return session;
}

}  // namespace mocomp::sim
