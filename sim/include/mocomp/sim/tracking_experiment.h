#ifndef MOCOMP_SIM_TRACKING_EXPERIMENT_H_
#define MOCOMP_SIM_TRACKING_EXPERIMENT_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "mocomp/core/point_set_fit.h"
#include "mocomp/core/tracking_session.h"
#include "mocomp/sim/imu_model.h"
#include "mocomp/sim/stereo_ots.h"
#include "mocomp/sim/target_motion.h"

namespace mocomp::sim {

// In [start_s, end_s) only the markers in `visible` can be seen: the others are hidden by small
// obstacles on their lines of sight (ray tests in Bullet).
struct OcclusionPhase {
  double start_s = 0.0;
  double end_s = 0.0;
  std::vector<int> visible;

  // A scenario's `occlusions: [{start_s, end_s, visible: [markers]}, ...]`.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("start_s", &start_s);
    a->Visit("end_s", &end_s);
    a->Visit("visible", &visible);
  }
  // It ends after it starts, and the visible markers are indices of a frame's markers
  // (0 .. OtsFrame::kMaxMarkers - 1; TrackingScenario checks them against its target).
  bool IsValid(std::string* why) const;
};

// A simulated target-tracking session (paper IV): the target platform with 4 markers and an
// IMU, moved by hand or by breathing, seen by a stereo OTS with latency and occlusions.
struct TrackingScenario {
  double duration_s = 30.0;
  bool breathing = false;  // false: hand-held motion (unless a trace is given)
  HandHeldMotionOptions hand_held;
  BreathingMotionOptions breathing_motion;
  // A recorded trace (times s, displacements m in W) replaces the motion models when given;
  // it starts at trace_start_s from hand_held.W_T_O0.
  std::vector<double> trace_t_s;
  std::vector<Eigen::Vector3d> trace_W_displacement_m;
  double trace_start_s = 0.0;
  MarkerBody target;              // in O
  Pose O_T_U = Pose::Identity();  // the IMU on the platform
  Eigen::Vector3d W_g{0.0, 0.0, -9.81};
  ImuModelOptions imu;
  StereoOtsOptions ots = StereoOtsOptions::Default();  // with the frames' rate and latency
  std::vector<OcclusionPhase> phases;
  uint64_t seed = 1;
  // The filter's model of the motion (OtsImuEkfOptions). The acceleration and the jerk as
  // states with a white-snap prior of 3 m/s^4/sqrt(Hz) suit hand-held motion: 0.297 mm RMS on
  // the default tracking session against 0.322 mm with a white-jerk prior of 0.5 and 0.37 mm
  // with the paper's IMU input (README); other motion takes other densities (scenario files).
  MotionModelOptions filter_motion = HandHeldMotionModel();
  static MotionModelOptions HandHeldMotionModel() {
    MotionModelOptions m;
    m.acceleration_model = AccelerationModel::kStateWithSnapPrior;
    m.snap_density = 3.0;
    return m;
  }

  // 30 s of hand-held motion 1.9 m in front of the OTS in a tilted world, with phases of two
  // markers (8-12 s), one marker (15-18 s), a total blackout (21.0-21.4 s) and two markers
  // again (25-27 s).
  static TrackingScenario Default();
  bool IsValid(std::string* why) const;
};

// The target's sensors of a scenario, sampled on demand: its motion, the IMU on it and the
// stereo OTS with the scenario's occlusion phases.
class TargetSensors {
 public:
  // Throws std::invalid_argument for an invalid scenario.
  explicit TargetSensors(const TrackingScenario& scenario);
  ~TargetSensors();

  const TargetMotion& motion() const { return *motion_; }
  // The IMU sample at t_s (call in increasing time at the IMU rate).
  ImuSample Imu(double t_s) { return imu_.Sample(*motion_, t_s); }
  // The target's frame captured at t_capture_s, stamped with its receive time. extra_occluders
  // (the robot, say) block lines of sight too.
  OtsFrame Frame(double t_capture_s, const std::vector<Occluder>& extra_occluders = {});
  // The filter setup that a config.yaml would carry (noise from the stereo geometry at the
  // target's start position).
  OtsImuEkfOptions FilterOptions() const;
  StereoOts& ots() { return ots_; }

 private:
  TrackingScenario sc_;
  std::unique_ptr<TargetMotion> motion_;
  ImuModel imu_;
  StereoOts ots_;
  std::vector<MarkerObservation> seen_;
};

// The session the sensors record, with the truth at the IMU rate.
TrackingSession SimulateTrackingSession(const TrackingScenario& scenario);

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_TRACKING_EXPERIMENT_H_
