#include "teleop/frame_parser.h"

#include <algorithm>
#include <cstring>

namespace alphred::teleop {
namespace {

constexpr std::uint8_t kMagicBytes[4] = {static_cast<std::uint8_t>(kFrameMagic), static_cast<std::uint8_t>(kFrameMagic >> 8),
                                         static_cast<std::uint8_t>(kFrameMagic >> 16), static_cast<std::uint8_t>(kFrameMagic >> 24)};

// Where the magic (or, at the end, a prefix of it) starts in [p, end); end if nowhere.
const std::uint8_t* FindMagic(const std::uint8_t* p, const std::uint8_t* end) {
  for (; p < end; ++p) {
    const std::size_t n = std::min<std::size_t>(4, static_cast<std::size_t>(end - p));
    if (std::memcmp(p, kMagicBytes, n) == 0) return p;
  }
  return end;
}

}  // namespace

std::size_t FrameParser::Append(const std::uint8_t* bytes, std::size_t n) {
  if (begin_ > 0) {   // compact: the unread bytes to the front
    std::memmove(buf_.data(), buf_.data() + begin_, end_ - begin_);
    end_ -= begin_;
    begin_ = 0;
  }
  const std::size_t take = std::min(n, kCapacity - end_);
  std::memcpy(buf_.data() + end_, bytes, take);
  end_ += take;
  return take;
}

void FrameParser::Bad(DecodeStatus s) {
  last_error_ = s;
  if (!resyncing_) ++malformed_;
  resyncing_ = true;
}

bool FrameParser::Next(TeleopFrame* out) {
  while (end_ - begin_ >= 4) {
    const std::uint8_t* p = buf_.data() + begin_;
    const std::uint8_t* end = buf_.data() + end_;
    if (std::memcmp(p, kMagicBytes, 4) != 0) {
      Bad(DecodeStatus::kBadMagic);
      begin_ = static_cast<std::size_t>(FindMagic(p + 1, end) - buf_.data());
      continue;
    }
    if (end_ - begin_ < kFrameBytes) return false;   // wait for the rest
    const DecodeStatus s = Decode(p, out);
    if (s == DecodeStatus::kOk) {
      begin_ += kFrameBytes;
      resyncing_ = false;
      return true;
    }
    if (s == DecodeStatus::kBadReserved) {   // a whole, well-delimited frame with bad contents
      last_error_ = s;
      ++malformed_;
      resyncing_ = false;
      begin_ += kFrameBytes;
      continue;
    }
    Bad(s);   // not a frame after all: look for the next magic after this one
    begin_ = static_cast<std::size_t>(FindMagic(p + 1, end) - buf_.data());
  }
  // Fewer than 4 bytes: keep them only if they can begin a frame.
  if (end_ > begin_ && FindMagic(buf_.data() + begin_, buf_.data() + end_) != buf_.data() + begin_) {
    Bad(DecodeStatus::kBadMagic);
    begin_ = static_cast<std::size_t>(FindMagic(buf_.data() + begin_ + 1, buf_.data() + end_) - buf_.data());
  }
  return false;
}

}  // namespace alphred::teleop
