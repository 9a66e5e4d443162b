#ifndef MOCOMP_SIM_COMPENSATION_LINK_H_
#define MOCOMP_SIM_COMPENSATION_LINK_H_

#include <string>

#include "mocomp/core/frames.h"
#include "mocomp/core/imu_rate_compensator.h"
#include "mocomp/core/ots_imu_ekf.h"
#include "mocomp/core/sensor_samples.h"

namespace mocomp::sim {

// The answer to one IMU sample: the target estimate at the sample's time and the robot's command.
struct CompensationReply {
  bool has_estimate = false;
  Pose W_T_O = Pose::Identity();
  bool has_command = false;
  Pose W_T_M_cmd = Pose::Identity();
  bool holding = true;
  std::string hold_reason;  // HoldReasonName() while holding
};

// The target side of a run with one command per IMU sample: it takes the target's sensor samples
// and answers each IMU sample with the command. InProcessCompensationLink runs core's EKF and
// ImuRateCompensator here; `mocomp simulate --live` runs the same code in a
// `mocomp serve --compensate` over OpenIGTLink (tools). The run calls Start, then Imu and Frame in
// the order of time.
class CompensationLink {
 public:
  virtual ~CompensationLink() = default;
  // The robot's marker at rest at W_T_M at t_s.
  virtual void Start(double t_s, const Pose& W_T_M) = 0;
  virtual CompensationReply Imu(const ImuSample& sample) = 0;
  virtual void Frame(const OtsFrame& frame) = 0;
  // The filter when it runs in this process (the run checks its covariance and counters), or null.
  virtual const OtsImuEkf* filter() const { return nullptr; }
};

class InProcessCompensationLink final : public CompensationLink {
 public:
  InProcessCompensationLink(const OtsImuEkfOptions& filter,
                            const MotionCompensatorOptions& compensator, const Pose& O_T_M_des);
  void Start(double t_s, const Pose& W_T_M) override;
  CompensationReply Imu(const ImuSample& sample) override;
  void Frame(const OtsFrame& frame) override;
  const OtsImuEkf* filter() const override { return &ekf_; }

 private:
  OtsImuEkf ekf_;
  ImuRateCompensator compensator_;
  Pose O_T_M_des_;
};

}  // namespace mocomp::sim

#endif  // MOCOMP_SIM_COMPENSATION_LINK_H_
