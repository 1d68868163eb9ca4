// A blocking TCP client on 127.0.0.1 for the teleop server's tests.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <vector>

#include "teleop/teleop_frame.h"

namespace alphred::teleop::testing {

class Client {
 public:
  explicit Client(int port, double recv_timeout_s = 3.0) {
    fd_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a = {};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0) {
      close(fd_);
      fd_ = -1;
      return;
    }
    timeval tv = {static_cast<long>(recv_timeout_s), static_cast<long>((recv_timeout_s - static_cast<long>(recv_timeout_s)) * 1e6)};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof(tv));
    const int one = 1;
    setsockopt(fd_, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
  }
  ~Client() {
    if (fd_ >= 0) close(fd_);
  }
  Client(const Client&) = delete;
  Client& operator=(const Client&) = delete;
  bool ok() const { return fd_ >= 0; }

  bool Send(const std::uint8_t* p, std::size_t n) {
    while (n > 0) {
      const ssize_t k = send(fd_, p, n, MSG_NOSIGNAL);
      if (k <= 0) return false;
      p += k;
      n -= static_cast<std::size_t>(k);
    }
    return true;
  }
  bool Send(const std::vector<std::uint8_t>& b) { return Send(b.data(), b.size()); }
  bool Send(const TeleopFrame& f) {
    const FrameBytes b = Encode(f);
    return Send(b.data(), b.size());
  }
  // The next whole reply; false on a timeout, a closed connection or a reply that does not decode.
  bool Receive(TeleopReply* r) {
    std::uint8_t b[kReplyBytes];
    std::size_t got = 0;
    while (got < kReplyBytes) {
      const ssize_t k = recv(fd_, b + got, kReplyBytes - got, 0);
      if (k <= 0) return false;
      got += static_cast<std::size_t>(k);
    }
    return Decode(b, r) == DecodeStatus::kOk;
  }
  // True once the server has closed the connection (recv returns 0), false on a timeout.
  bool ClosedByServer() {
    std::uint8_t b[256];
    for (;;) {
      const ssize_t k = recv(fd_, b, sizeof(b), 0);
      if (k == 0) return true;
      if (k < 0) return false;
    }
  }

 private:
  int fd_ = -1;
};

}  // namespace alphred::teleop::testing
