#include "mocomp/sim/simulate_overrides.h"

#include "mocomp/core/check.h"

namespace mocomp::sim {
namespace {

void ApplyFilter(const SimulateOverrides& o, TrackingScenario* target) {
  MOCOMP_THROW_UNLESS(
      o.jerk_density >= 0.0 && o.snap_density >= 0.0 && o.accel_noise_density >= 0.0 &&
          !(o.process_noise_time_constant_s < 0.0),
      "jerk_density, snap_density, accel_noise_density and process_noise_time_constant_s must "
      "be >= 0");
  if (!o.acceleration_model.empty()) {
    MOCOMP_THROW_UNLESS(
        ParseAccelerationModel(o.acceleration_model, &target->filter_motion.acceleration_model),
        "unknown acceleration model '" << o.acceleration_model << "' (" << AccelerationModelNames()
                                       << ")");
  }
  if (o.jerk_density > 0.0) target->filter_motion.jerk_density = o.jerk_density;
  if (o.snap_density > 0.0) target->filter_motion.snap_density = o.snap_density;
  if (!o.motion_bank.empty()) {
    std::string bad;
    MOCOMP_THROW_UNLESS(ParseMotionBank(o.motion_bank, &target->filter_motion.motion_bank, &bad),
                        "unknown motion prior '" << bad << "' (" << kMotionPriorNames << ")");
  }
  if (o.accel_noise_density > 0.0) target->imu.accel_noise_density = o.accel_noise_density;
  if (!std::isnan(o.process_noise_time_constant_s)) {
    target->filter_motion.process_noise.time_constant_s = o.process_noise_time_constant_s;
  }
}

}  // namespace

void SimulateOverrides::ApplyTo(TrackingScenario* target) const {
  ApplyFilter(*this, target);
  if (!std::isnan(ots_latency_s)) target->ots.latency_s = ots_latency_s;
}

void SimulateOverrides::ApplyTo(MotionCompensationScenario* scenario) const {
  ApplyFilter(*this, &scenario->target);
  if (!std::isnan(ots_latency_s)) scenario->robot.ots.latency_s = ots_latency_s;
}

}  // namespace mocomp::sim
