#ifndef MOCOMP_SIM_TARGET_MOTION_H_
#define MOCOMP_SIM_TARGET_MOTION_H_

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mocomp/core/fields.h"
#include "mocomp/core/frames.h"

namespace mocomp::sim {

// A smooth trajectory of the target, W_T_O(t). Velocities and accelerations come from central
// differences of the pose, so any smooth motion (analytic or a spline through a trace) works.
class TargetMotion {
 public:
  virtual ~TargetMotion() = default;
  virtual Pose W_T_O(double t_s) const = 0;

  // Body angular rate of frame X = O * O_T_X in X (rad/s) and the acceleration of its origin in
  // W (m/s^2), from central differences with step h (O(h^2) accurate).
  Eigen::Vector3d AngularRate(double t_s, const Pose& O_T_X, double h = 1e-4) const;
  Eigen::Vector3d Acceleration(double t_s, const Pose& O_T_X, double h = 1e-3) const;
  Eigen::Vector3d Velocity(double t_s, const Pose& O_T_X, double h = 1e-4) const;
};

// A target moved by hand: sums of sines with random phases on every translation and rotation
// axis, within an amplitude and a bandwidth (paper V.B: 50-150 mm and about 15 deg).
struct HandHeldMotionOptions {
  Pose W_T_O0 = Pose::Identity();  // where the motion starts (each sine starts at zero)
  Eigen::Vector3d translation_amplitude_m = Eigen::Vector3d::Constant(0.06);  // per axis, peak
  Eigen::Vector3d rotation_amplitude_rad = Eigen::Vector3d::Constant(0.15);   // per axis
  double min_frequency_hz = 0.1;
  double max_frequency_hz = 0.8;
  int sines_per_axis = 3;
  // The motion starts at start_s and fades in over ramp_s (a C2 smoothstep, so that the IMU
  // sees no step in acceleration); before start_s the target is at rest at W_T_O0. Without a
  // ramp (ramp_s 0) there is no rest: the sines pass W_T_O0 at start_s and run before it too.
  double start_s = 0.0;
  double ramp_s = 0.0;
  uint64_t seed = 1;

  bool IsValid(std::string* why) const;

  // A scenario's `hand_held:` section: the motion's shape (rotations in deg); where and when it
  // starts and its seed are the run's.
  template <class Archive>
  void Serialize(Archive* a) {
    a->Visit("translation_amplitude_m", &translation_amplitude_m);
    a->Visit("rotation_amplitude_deg", &rotation_amplitude_rad, kDegPerRad);
    a->Visit("min_frequency_hz", &min_frequency_hz);
    a->Visit("max_frequency_hz", &max_frequency_hz);
    a->Visit("sines_per_axis", &sines_per_axis);
  }
};

class HandHeldMotion : public TargetMotion {
 public:
  explicit HandHeldMotion(const HandHeldMotionOptions& options);
  Pose W_T_O(double t_s) const override;

 private:
  struct Sine {
    double amplitude, omega, phase;
  };
  double Eval(int axis, double t) const;
  HandHeldMotionOptions options_;
  std::vector<Sine> sines_[6];
};

// Breathing: a quasi-periodic motion of period period_s along a direction, with the cos^4 shape
// of Lujan et al. (long exhale pause), plus a small rotation about an axis.
struct BreathingMotionOptions {
  Pose W_T_O0 = Pose::Identity();
  Eigen::Vector3d W_direction = Eigen::Vector3d::UnitY();
  double amplitude_m = 0.012;
  double rotation_amplitude_rad = 0.02;
  double period_s = 4.0;
};

class BreathingMotion : public TargetMotion {
 public:
  explicit BreathingMotion(const BreathingMotionOptions& options) : options_(options) {}
  Pose W_T_O(double t_s) const override;

 private:
  BreathingMotionOptions options_;
};

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_TARGET_MOTION_H_
