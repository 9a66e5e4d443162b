#include "mocomp/core/imu_rate_compensator.h"

#include "mocomp/core/se3.h"

namespace mocomp {

ImuRateCompensator::ImuRateCompensator(const MotionCompensatorOptions& options)
    : compensator_(options) {}

void ImuRateCompensator::Reset(double t_s, const Pose& W_T_M) {
  compensator_.Reset(W_T_M);
  started_ = true;
  last_t_s_ = t_s;
}

const Pose& ImuRateCompensator::Step(double t_s, const OtsImuEkf& ekf, const Pose& O_T_M_des) {
  const double dt_s = t_s - last_t_s_;
  if (!started_ || !(dt_s > 0.0)) return command();
  last_t_s_ = t_s;
  TargetEstimate estimate = TargetEstimateFromEkf(ekf);
  // The filter's time is the newest accepted sample's: 0 unless this sample was rejected.
  estimate.age_s = ekf.initialised() ? t_s - ekf.time_s() : 0.0;
  return compensator_.Step(dt_s, estimate, O_T_M_des);
}

Pose ExtrapolateCommand(const Pose& W_T_prev, double t_prev_s, const Pose& W_T_last,
                        double t_last_s, double t_s) {
  const double span_s = t_last_s - t_prev_s;
  if (!(span_s > 0.0) || !(t_s > t_last_s)) return W_T_last;
  return W_T_last * ExpSe3(LogSe3(Inverse(W_T_prev) * W_T_last) * ((t_s - t_last_s) / span_s));
}

}  // namespace mocomp
