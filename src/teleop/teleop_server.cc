#include "teleop/teleop_server.h"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "teleop/monotonic_clock.h"

namespace alphred::teleop {
namespace {

void NonBlocking(int fd) { fcntl(fd, F_SETFL, fcntl(fd, F_GETFL, 0) | O_NONBLOCK); }

std::runtime_error SocketError(const TeleopServerConfig& c, const char* what) {
  return std::runtime_error("teleop server " + c.address + ":" + std::to_string(c.port) + ": " + what + ": " +
                            std::strerror(errno));
}

}  // namespace

TeleopServer::TeleopServer(const TeleopServerConfig& config) : config_(config), timing_(1.0 / config.period_s) {
  sockaddr_in addr = {};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<std::uint16_t>(config.port));
  if (config.port < 0 || config.port > 65535 || inet_pton(AF_INET, config.address.c_str(), &addr.sin_addr) != 1)
    throw std::runtime_error("teleop server: '" + config.address + ":" + std::to_string(config.port) +
                             "' is not an IPv4 address and port");
  listen_fd_ = socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (listen_fd_ < 0) throw SocketError(config, "socket");
  const int one = 1;
  setsockopt(listen_fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof(one));
  if (bind(listen_fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0 || listen(listen_fd_, 8) != 0) {
    const std::runtime_error e = SocketError(config, "cannot listen");
    close(listen_fd_);
    throw e;
  }
  NonBlocking(listen_fd_);
  socklen_t len = sizeof(addr);
  getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&addr), &len);
  port_ = ntohs(addr.sin_port);
  input_.Write(TeleopInput{}, 0.0);
  counters_out_.Write(counters_, 0.0);
}

TeleopServer::~TeleopServer() {
  Stop();
  if (conn_.fd >= 0) close(conn_.fd);
  if (listen_fd_ >= 0) close(listen_fd_);
}

void TeleopServer::Start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { Loop(); });
}

void TeleopServer::Stop() {
  if (!running_.exchange(false)) return;
  if (thread_.joinable()) thread_.join();
}

TeleopCounters TeleopServer::counters() const {
  TeleopCounters c;
  while (counters_out_.Read(&c) == ipc::ReadStatus::kBusy) {
  }
  return c;
}

void TeleopServer::Loop() {
  const double t0 = MonotonicSeconds();
  long k = 0;
  while (running_.load(std::memory_order_relaxed)) {
    const double release = t0 + k * config_.period_s;
    // Wait for the release time, serving accepts early (poll wakes on a new connection).
    for (;;) {
      const double now = MonotonicSeconds();
      if (now >= release) break;
      pollfd p = {listen_fd_, POLLIN, 0};
      const int ms = static_cast<int>(std::ceil((release - now) * 1e3));
      if (poll(&p, 1, ms) > 0) Accept(MonotonicSeconds());
    }
    const double now = MonotonicSeconds();
    timing_.Record(now, release);
    if (now > release + config_.period_s) k = static_cast<long>((now - t0) / config_.period_s);   // behind: no burst
    ++k;
    Accept(now);
    Receive(now);
    Reply();
    ++counters_.ticks;
    counters_out_.Write(counters_, now);
  }
}

void TeleopServer::Accept(double now_s) {
  for (;;) {
    const int fd = accept4(listen_fd_, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
    if (fd < 0) return;
    if (conn_.fd >= 0) {   // one operator at a time
      close(fd);
      ++counters_.refused_clients;
      refused_since_reply_ = true;
      continue;
    }
    const int one = 1;
    setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof(one));
    conn_.fd = fd;
    conn_.id = next_id_++;
    conn_.last_valid_s = now_s;
    conn_.any_frame = false;
    conn_.last_sequence = 0;
    conn_.malformed_seen = 0;
    conn_.parser = FrameParser{};
    ++counters_.connections;
    TeleopInput in;
    in.connection = conn_.id;
    input_.Write(in, now_s);
  }
}

void TeleopServer::Close(bool silent) {
  close(conn_.fd);
  conn_.fd = -1;
  if (silent) ++counters_.silent_drops;
  else ++counters_.disconnects;
  input_.Write(TeleopInput{}, MonotonicSeconds());   // connection 0: nobody
}

void TeleopServer::Receive(double now_s) {
  if (conn_.fd < 0) return;
  // A flood is read and checked to the end, up to 64 KiB a tick; more waits for the next tick.
  std::uint8_t chunk[FrameParser::kCapacity];
  TeleopFrame f, newest;
  int valid = 0;
  bool closed = false;
  for (std::size_t total = 0; total < 65536;) {
    const ssize_t n = recv(conn_.fd, chunk, sizeof(chunk), 0);
    if (n == 0 || (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR)) {
      closed = true;
      break;
    }
    if (n < 0) break;
    total += static_cast<std::size_t>(n);
    std::size_t used = 0;
    while (used < static_cast<std::size_t>(n)) {
      used += conn_.parser.Append(chunk + used, static_cast<std::size_t>(n) - used);
      while (conn_.parser.Next(&f)) {
        if (!std::isfinite(f.vx_mps) || !std::isfinite(f.vy_mps) || !std::isfinite(f.yaw_rate_radps)) {
          ++counters_.non_finite;
          continue;
        }
        if (conn_.any_frame && f.sequence <= conn_.last_sequence) {
          ++counters_.stale_sequence;
          continue;
        }
        if (!config_.limits.InRange(f.vx_mps, f.vy_mps, f.yaw_rate_radps)) ++counters_.out_of_range;
        ++counters_.frames_ok;
        conn_.any_frame = true;
        conn_.last_sequence = f.sequence;
        newest = f;
        ++valid;
      }
    }
  }
  counters_.malformed += conn_.parser.malformed() - conn_.malformed_seen;
  conn_.malformed_seen = conn_.parser.malformed();
  if (valid > 0) {
    counters_.flood_frames += static_cast<std::uint64_t>(valid - 1);
    conn_.last_valid_s = now_s;
    TeleopInput in;
    in.frame = newest;
    in.rx_s = now_s;
    in.connection = conn_.id;
    in.has_frame = true;
    input_.Write(in, now_s);
  }
  if (closed) Close(false);
  else if (now_s - conn_.last_valid_s > config_.silent_drop_s) Close(true);
}

void TeleopServer::Reply() {
  if (conn_.fd < 0 || !conn_.any_frame) return;
  TeleopReply r;
  if (state_.Read(&r) == ipc::ReadStatus::kBusy) return;
  r.last_sequence = conn_.last_sequence;
  r.server_tick = static_cast<std::uint32_t>(counters_.ticks);
  r.rejected = static_cast<std::uint32_t>(counters_.rejected());
  if (refused_since_reply_) r.flags |= kReplyRefused;
  const ReplyBytes b = Encode(r);
  const ssize_t n = send(conn_.fd, b.data(), b.size(), MSG_NOSIGNAL | MSG_DONTWAIT);
  if (n == static_cast<ssize_t>(b.size())) {
    ++counters_.replies_sent;
    refused_since_reply_ = false;
  } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
    ++counters_.replies_dropped;
  } else if (n < 0) {
    Close(false);
  } else {
    ++counters_.replies_dropped;   // a partial reply: the stream is out of step, start over
    Close(false);
  }
}

}  // namespace alphred::teleop
