#include "mocomp/net/igtl_client.h"

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <stdexcept>

namespace mocomp::net {

void ParseHostPort(const std::string& text, std::string* host, int* port) {
  const size_t colon = text.rfind(':');
  *host = colon == std::string::npos || colon == 0 ? "127.0.0.1" : text.substr(0, colon);
  const std::string p = colon == std::string::npos ? text : text.substr(colon + 1);
  const bool digits =
      !p.empty() && p.size() <= 5 && p.find_first_not_of("0123456789") == std::string::npos;
  if (!digits || std::stoi(p) < 1 || std::stoi(p) > 65535) {
    throw std::invalid_argument("'" + text + "': HOST:PORT expected (a port in 1..65535)");
  }
  *port = std::stoi(p);
}

IgtlClient::IgtlClient(const std::string& host, int port, int receive_buffer_bytes) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_NUMERICSERV;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  const int rc = getaddrinfo(host.c_str(), service.c_str(), &hints, &found);
  if (rc != 0) throw std::runtime_error(host + ": " + gai_strerror(rc));
  std::string why = "no address";
  for (addrinfo* a = found; a != nullptr && fd_ < 0; a = a->ai_next) {
    const int fd = socket(a->ai_family, a->ai_socktype, a->ai_protocol);
    if (fd < 0) continue;
    if (receive_buffer_bytes > 0) {
      setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof(receive_buffer_bytes));
    }
    if (connect(fd, a->ai_addr, a->ai_addrlen) == 0) {
      fd_ = fd;
    } else {
      why = std::strerror(errno);
      close(fd);
    }
  }
  freeaddrinfo(found);
  if (fd_ < 0) throw std::runtime_error("cannot connect to " + host + ":" + service + ": " + why);
  const int one = 1;
  setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
}

IgtlClient::~IgtlClient() {
  if (fd_ >= 0) close(fd_);
}

void IgtlClient::Send(const std::vector<uint8_t>& message) {
  size_t sent = 0;
  while (sent < message.size()) {
    const ssize_t n = send(fd_, message.data() + sent, message.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      closed_ = true;
      throw std::runtime_error(std::string("the server closed the connection: ") +
                               std::strerror(errno));
    }
    sent += static_cast<size_t>(n);
  }
}

bool IgtlClient::Fill(size_t bytes, double timeout_s) {
  using Clock = std::chrono::steady_clock;
  const Clock::time_point until =
      Clock::now() + std::chrono::duration_cast<Clock::duration>(
                         std::chrono::duration<double>(timeout_s < 0 ? 0.0 : timeout_s));
  while (in_.size() < bytes) {
    int wait_ms = -1;
    if (timeout_s >= 0) {
      wait_ms = static_cast<int>(
          std::chrono::duration_cast<std::chrono::milliseconds>(until - Clock::now()).count());
      if (wait_ms < 0) return false;
    }
    pollfd p{fd_, POLLIN, 0};
    const int r = poll(&p, 1, wait_ms);
    if (r < 0 && errno == EINTR) continue;
    if (r <= 0) return false;
    uint8_t chunk[65536];
    const ssize_t n = recv(fd_, chunk, sizeof(chunk), 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      closed_ = true;
      return false;
    }
    in_.insert(in_.end(), chunk, chunk + n);
  }
  return true;
}

bool IgtlClient::Receive(double timeout_s, DecodedMessage* out) {
  if (closed_ || !Fill(kHeaderBytes, timeout_s)) return false;
  const MessageHeader h = ParseHeader(in_.data());
  if (h.body_bytes > kMaxBodyBytes) {
    closed_ = true;
    return false;
  }
  const size_t whole = kHeaderBytes + static_cast<size_t>(h.body_bytes);
  if (!Fill(whole, timeout_s)) return false;
  *out = DecodeMessage(h, in_.data() + kHeaderBytes, static_cast<size_t>(h.body_bytes));
  in_.erase(in_.begin(), in_.begin() + static_cast<std::ptrdiff_t>(whole));
  return true;
}

}  // namespace mocomp::net
