#ifndef MOCOMP_SIM_SIMULATE_OVERRIDES_H_
#define MOCOMP_SIM_SIMULATE_OVERRIDES_H_

#include <cmath>
#include <string>
#include <vector>

#include "mocomp/sim/motion_compensation_experiment.h"
#include "mocomp/sim/tracking_experiment.h"

namespace mocomp::sim {

// The settings of `mocomp simulate` over a scenario's sensors and filter model, for sensitivity
// studies: the command line's options and the sweep's parameters (mocomp.sweep), one code. The
// filter models the sensors as they are (TargetSensors::FilterOptions). Each unset value keeps
// the scenario's.
struct SimulateOverrides {
  std::string acceleration_model;        // imu-input, acceleration-state, jerk-state; "": unset
  double jerk_density = 0.0;             // m/s^3/sqrt(Hz); 0: unset
  double snap_density = 0.0;             // m/s^4/sqrt(Hz); 0: unset
  std::vector<std::string> motion_bank;  // names (ParseMotionPrior); empty: unset
  double accel_noise_density = 0.0;      // the target IMU's, m/s^2/sqrt(Hz); 0: unset
  // ProcessNoiseScaleOptions::time_constant_s, s (0: no adaptation); NaN: unset
  double process_noise_time_constant_s = std::nan("");
  double ots_latency_s = std::nan("");  // s; NaN: unset

  // Throws std::invalid_argument for an unknown acceleration model or a negative density.
  void ApplyTo(TrackingScenario* target) const;
  // The same for the main job, where one OTS sees the target and the robot's markers: the
  // latency is the robot OTS's (MotionCompensationScenario::Target).
  void ApplyTo(MotionCompensationScenario* scenario) const;
};

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_SIMULATE_OVERRIDES_H_
