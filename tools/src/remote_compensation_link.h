#ifndef MOCOMP_TOOLS_REMOTE_COMPENSATION_LINK_H_
#define MOCOMP_TOOLS_REMOTE_COMPENSATION_LINK_H_

#include <string>

#include "mocomp/net/igtl_client.h"
#include "mocomp/sim/compensation_link.h"

namespace mocomp::tools {

// The target side of `mocomp simulate --live`: a `mocomp serve --compensate` over OpenIGTLink,
// in lockstep (each IMU sample waits for its Command). Start sends Reset and the robot's pose.
// Throws std::runtime_error when the server closes or does not answer within timeout_s.
class RemoteCompensationLink final : public sim::CompensationLink {
 public:
  RemoteCompensationLink(const std::string& host, int port, double timeout_s = 10.0);
  void Start(double t_s, const Pose& W_T_M) override;
  sim::CompensationReply Imu(const ImuSample& sample) override;
  void Frame(const OtsFrame& frame) override;

  int64_t status_messages() const { return status_messages_; }

 private:
  net::IgtlClient client_;
  double timeout_s_;
  // The supervisor's state as the server last told it; it persists between answers.
  bool holding_ = true;
  std::string hold_reason_ = "not initialised";
  int64_t status_messages_ = 0;
};

}  // namespace mocomp::tools

#endif  // MOCOMP_TOOLS_REMOTE_COMPENSATION_LINK_H_
