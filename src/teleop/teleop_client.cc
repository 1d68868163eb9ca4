#include "teleop/teleop_client.h"

#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>

namespace alphred::teleop {

TeleopClient::~TeleopClient() { Disconnect(); }

void TeleopClient::Disconnect() {
  if (fd_ >= 0) close(fd_);
  fd_ = -1;
  len_ = 0;
}

bool TeleopClient::Connect(double timeout_s) {
  Disconnect();
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  for (;;) {
    addrinfo hints = {};
    hints.ai_family = AF_INET;
    hints.ai_socktype = SOCK_STREAM;
    addrinfo* res = nullptr;
    const int rc = getaddrinfo(host_.c_str(), std::to_string(port_).c_str(), &hints, &res);
    if (rc != 0) {
      error_ = std::string("cannot resolve '") + host_ + "': " + gai_strerror(rc);
      return false;
    }
    const int fd = socket(res->ai_family, res->ai_socktype | SOCK_CLOEXEC, 0);
    const bool ok = fd >= 0 && connect(fd, res->ai_addr, res->ai_addrlen) == 0;
    error_ = std::string("cannot connect to ") + host_ + ":" + std::to_string(port_) + ": " + std::strerror(errno);
    freeaddrinfo(res);
    if (ok) {
      const int one = 1;
      setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
      fd_ = fd;
      sequence_ = 0;
      error_.clear();
      return true;
    }
    if (fd >= 0) close(fd);
    if (std::chrono::steady_clock::now() >= deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
}

bool TeleopClient::Send(TeleopFrame f) {
  if (fd_ < 0) return false;
  f.sequence = ++sequence_;
  const FrameBytes b = Encode(f);
  const ssize_t n = send(fd_, b.data(), b.size(), MSG_NOSIGNAL);
  if (n != static_cast<ssize_t>(b.size())) {
    error_ = n < 0 ? std::strerror(errno) : "short send";
    Disconnect();
    return false;
  }
  return true;
}

bool TeleopClient::Receive(TeleopReply* latest) {
  bool got = false;
  while (fd_ >= 0) {
    const ssize_t n = recv(fd_, buf_ + len_, sizeof(buf_) - len_, MSG_DONTWAIT);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      error_ = n == 0 ? "the robot closed the connection" : std::strerror(errno);
      Disconnect();
      break;
    }
    if (n < 0) break;
    len_ += static_cast<std::size_t>(n);
    std::size_t at = 0;
    while (len_ - at >= kReplyBytes) {
      if (Decode(buf_ + at, latest) == DecodeStatus::kOk) {
        at += kReplyBytes;
        ++replies_;
        got = true;
      } else {   // out of step: look for the next reply one byte on
        ++bad_replies_;
        ++at;
      }
    }
    std::memmove(buf_, buf_ + at, len_ - at);
    len_ -= at;
  }
  return got;
}

}  // namespace alphred::teleop
