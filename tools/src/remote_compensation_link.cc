#include "remote_compensation_link.h"

#include <stdexcept>

#include "mocomp/net/igtl_messages.h"

namespace mocomp::tools {

RemoteCompensationLink::RemoteCompensationLink(const std::string& host, int port, double timeout_s)
    : client_(host, port), timeout_s_(timeout_s) {}

void RemoteCompensationLink::Start(double t_s, const Pose& W_T_M) {
  client_.Send(net::EncodeString("Reset", t_s, "simulate --live"));
  client_.Send(net::EncodeTransform("Robot", t_s, W_T_M));
}

sim::CompensationReply RemoteCompensationLink::Imu(const ImuSample& sample) {
  client_.Send(net::EncodeImu(sample));
  sim::CompensationReply r;
  net::DecodedMessage m;
  // Target (or NoEstimate), Status when a state changed, then Command (or NoCommand) last.
  for (;;) {
    if (!client_.Receive(timeout_s_, &m)) {
      throw std::runtime_error(client_.closed()
                                   ? "simulate --live: the server closed the connection"
                                   : "simulate --live: no Command within the timeout (is the "
                                     "server running with --compensate?)");
    }
    const std::string& device = m.header.device;
    if (m.kind == net::MessageKind::kTransform && device == "Target") {
      r.has_estimate = true;
      r.W_T_O = m.pose;
    } else if (m.kind == net::MessageKind::kString && device == "Status") {
      ++status_messages_;
      static const std::string kHolding = "supervisor: holding (";
      if (m.text == "supervisor: following") {
        holding_ = false;
        hold_reason_.clear();
      } else if (m.text.compare(0, kHolding.size(), kHolding) == 0 && m.text.back() == ')') {
        holding_ = true;
        hold_reason_ = m.text.substr(kHolding.size(), m.text.size() - kHolding.size() - 1);
      }
    } else if (m.kind == net::MessageKind::kTransform && device == "Command") {
      r.has_command = true;
      r.W_T_M_cmd = m.pose;
      break;
    } else if (m.kind == net::MessageKind::kString && device == "NoCommand") {
      break;
    }
  }
  r.holding = holding_;
  r.hold_reason = hold_reason_;
  return r;
}

void RemoteCompensationLink::Frame(const OtsFrame& frame) {
  client_.Send(net::EncodeMarkers(frame));
}

}  // namespace mocomp::tools
