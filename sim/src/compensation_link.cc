#include "mocomp/sim/compensation_link.h"

namespace mocomp::sim {

InProcessCompensationLink::InProcessCompensationLink(const OtsImuEkfOptions& filter,
                                                     const MotionCompensatorOptions& compensator,
                                                     const Pose& O_T_M_des)
    : ekf_(filter), compensator_(compensator), O_T_M_des_(O_T_M_des) {}

void InProcessCompensationLink::Start(double t_s, const Pose& W_T_M) {
  compensator_.Reset(t_s, W_T_M);
}

CompensationReply InProcessCompensationLink::Imu(const ImuSample& sample) {
  CompensationReply r;
  const bool accepted = ekf_.AddImu(sample);
  r.has_estimate = accepted && ekf_.initialised();
  if (r.has_estimate) r.W_T_O = ekf_.W_T_O();
  r.has_command = compensator_.started();
  r.W_T_M_cmd = compensator_.Step(sample.t_s, ekf_, O_T_M_des_);
  const SafetySupervisor& sup = compensator_.compensator().supervisor();
  r.holding = sup.holding();
  if (r.holding) r.hold_reason = HoldReasonName(sup.reason());
  return r;
}

void InProcessCompensationLink::Frame(const OtsFrame& frame) { ekf_.AddOtsFrame(frame); }

}  // namespace mocomp::sim
