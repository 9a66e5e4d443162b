#ifndef MOCOMP_NET_IGTL_CLIENT_H_
#define MOCOMP_NET_IGTL_CLIENT_H_

#include <cstdint>
#include <string>
#include <vector>

#include "mocomp/net/igtl_messages.h"

namespace mocomp::net {

// A blocking OpenIGTLink client over TCP (`mocomp stream`, the benchmark, the tests).
class IgtlClient {
 public:
  // Connects to host:port; throws std::runtime_error when it cannot. receive_buffer_bytes > 0
  // sets the socket's SO_RCVBUF (a small one makes a slow reader in tests).
  IgtlClient(const std::string& host, int port, int receive_buffer_bytes = 0);
  ~IgtlClient();
  IgtlClient(const IgtlClient&) = delete;
  IgtlClient& operator=(const IgtlClient&) = delete;

  // Sends the whole message; throws std::runtime_error when the connection is gone.
  void Send(const std::vector<uint8_t>& message);
  // The next message, waiting at most timeout_s (< 0: for ever). False on timeout or when the
  // server closed the connection (closed() tells which); a body over kMaxBodyBytes closes it.
  bool Receive(double timeout_s, DecodedMessage* out);
  bool closed() const { return closed_; }

 private:
  bool Fill(size_t bytes, double timeout_s);

  int fd_ = -1;
  bool closed_ = false;
  std::vector<uint8_t> in_;
};

// "HOST:PORT" (or ":PORT", "PORT": loopback); throws std::invalid_argument when malformed.
void ParseHostPort(const std::string& text, std::string* host, int* port);

}  // namespace mocomp::net

#endif  // MOCOMP_NET_IGTL_CLIENT_H_
