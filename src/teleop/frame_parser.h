// FrameParser: TeleopFrames out of one TCP connection's byte stream. TCP keeps no message
// boundaries, and a bad client may send anything: the parser finds frames by their magic,
// checks each (teleop_frame.h Decode) and skips what is not a frame, counting each run of
// bad bytes between two good frames once (a corrupted frame followed by a good one is one
// malformed event however its bytes fall). A frame whose envelope and CRC are good but whose
// reserved or request bytes are not is dropped whole and counted too.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "teleop/teleop_frame.h"

namespace alphred::teleop {

class FrameParser {
 public:
  static constexpr std::size_t kCapacity = 4096;

  // Copies up to n bytes into the buffer; returns how many it took (less when it is full:
  // call Next() until it returns false, then append the rest).
  std::size_t Append(const std::uint8_t* bytes, std::size_t n);
  // The next whole, valid frame; false when the buffer holds no more.
  bool Next(TeleopFrame* out);
  std::uint64_t malformed() const { return malformed_; }
  DecodeStatus last_error() const { return last_error_; }

 private:
  void Bad(DecodeStatus s);
  std::array<std::uint8_t, kCapacity> buf_{};
  std::size_t begin_ = 0, end_ = 0;
  bool resyncing_ = false;
  std::uint64_t malformed_ = 0;
  DecodeStatus last_error_ = DecodeStatus::kOk;
};

}  // namespace alphred::teleop
