// TeleopClient: the operator's end of the TCP link (docs/teleop.md): connects (retrying while
// the server is not up yet), sends frames with increasing sequence numbers, and reads the
// robot's replies without blocking. One connection; Reconnect() starts a new one (sequence
// numbers start again at 1).
#pragma once

#include <cstdint>
#include <string>
#include <utility>

#include "teleop/teleop_frame.h"

namespace alphred::teleop {

class TeleopClient {
 public:
  TeleopClient(std::string host, int port) : host_(std::move(host)), port_(port) {}
  ~TeleopClient();
  TeleopClient(const TeleopClient&) = delete;
  TeleopClient& operator=(const TeleopClient&) = delete;

  // Tries to connect until timeout_s; false (and error() says why) when it cannot.
  bool Connect(double timeout_s);
  bool connected() const { return fd_ >= 0; }
  // Sends f with the next sequence number; false (and disconnected) on a broken connection.
  bool Send(TeleopFrame f);
  // Reads what arrived; true when at least one new reply was decoded (the newest in *latest).
  // A closed connection disconnects.
  bool Receive(TeleopReply* latest);
  void Disconnect();

  int fd() const { return fd_; }
  std::uint32_t sequence() const { return sequence_; }
  std::uint64_t replies() const { return replies_; }
  std::uint64_t bad_replies() const { return bad_replies_; }
  const std::string& error() const { return error_; }

 private:
  std::string host_;
  int port_;
  int fd_ = -1;
  std::uint32_t sequence_ = 0;
  std::uint8_t buf_[4 * kReplyBytes] = {};
  std::size_t len_ = 0;
  std::uint64_t replies_ = 0, bad_replies_ = 0;
  std::string error_;
};

}  // namespace alphred::teleop
