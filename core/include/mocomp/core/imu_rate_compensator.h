#ifndef MOCOMP_CORE_IMU_RATE_COMPENSATOR_H_
#define MOCOMP_CORE_IMU_RATE_COMPENSATOR_H_

#include "mocomp/core/frames.h"
#include "mocomp/core/motion_compensation.h"
#include "mocomp/core/ots_imu_ekf.h"

namespace mocomp {

// The motion compensator stepped once per IMU sample, on the EKF that has just taken it: the loop
// of the live service (`mocomp serve --compensate` answers every IMU sample with one command) and
// of the simulator's command-per-IMU-sample runs (`mocomp simulate --live`, and its in-process
// twin), one code for both. Between two commands a robot extrapolates (ExtrapolateCommand).
// Step() does not allocate or throw.
class ImuRateCompensator {
 public:
  // Throws std::invalid_argument for invalid options.
  explicit ImuRateCompensator(const MotionCompensatorOptions& options);

  // The robot's marker at rest at W_T_M at time t_s (s, the IMU's clock).
  void Reset(double t_s, const Pose& W_T_M);
  bool started() const { return started_; }

  // After `ekf` took the IMU sample of time t_s: the commanded W_T_M. O_T_M_des is the desired
  // relative pose at t_s + prediction_horizon_s(). A sample not later than the previous one
  // (dt <= 0) does not step: the last command again.
  const Pose& Step(double t_s, const OtsImuEkf& ekf, const Pose& O_T_M_des);

  double prediction_horizon_s() const { return compensator_.prediction_horizon_s(); }
  const MotionCompensator& compensator() const { return compensator_; }
  const Pose& command() const { return compensator_.supervisor().command(); }

 private:
  MotionCompensator compensator_;
  bool started_ = false;
  double last_t_s_ = 0.0;
};

// The command at time t_s between IMU samples, from the last two commands (W_T_prev at
// t_prev_s, W_T_last at t_last_s): continued along the same geodesic at the same rate, so a
// robot cycling faster than the IMU follows the command without the lag of a hold.
Pose ExtrapolateCommand(const Pose& W_T_prev, double t_prev_s, const Pose& W_T_last,
                        double t_last_s, double t_s);

}  // namespace mocomp

#endif  // MOCOMP_CORE_IMU_RATE_COMPENSATOR_H_
