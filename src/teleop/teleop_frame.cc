#include "teleop/teleop_frame.h"

#include <bit>
#include <cstring>

#include "record/crc32.h"

namespace alphred::teleop {
namespace {

// Little-endian field access, independent of the host's byte order.
void Put16(std::uint8_t* p, std::uint16_t v) {
  p[0] = static_cast<std::uint8_t>(v);
  p[1] = static_cast<std::uint8_t>(v >> 8);
}
void Put32(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}
void PutF(std::uint8_t* p, float v) { Put32(p, std::bit_cast<std::uint32_t>(v)); }
std::uint16_t Get16(const std::uint8_t* p) { return static_cast<std::uint16_t>(p[0] | (p[1] << 8)); }
std::uint32_t Get32(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | p[i];
  return v;
}
float GetF(const std::uint8_t* p) { return std::bit_cast<float>(Get32(p)); }

std::uint32_t Crc(const std::uint8_t* p, std::size_t n) { return record::Crc32Final(record::Crc32Update(record::Crc32Init(), p, n)); }

DecodeStatus CheckEnvelope(const std::uint8_t* b, std::uint32_t magic, std::size_t size) {
  if (Get32(b) != magic) return DecodeStatus::kBadMagic;
  if (Get16(b + 4) != kWireVersion) return DecodeStatus::kBadVersion;
  if (Get16(b + 6) != size) return DecodeStatus::kBadSize;
  if (Get32(b + size - 4) != Crc(b, size - 4)) return DecodeStatus::kBadCrc;
  return DecodeStatus::kOk;
}

}  // namespace

const char* ToString(TeleopState s) {
  switch (s) {
    case TeleopState::kNoClient: return "no_client";
    case TeleopState::kActive: return "active";
    case TeleopState::kRamping: return "ramping";
    case TeleopState::kStopped: return "stopped";
    case TeleopState::kTimedOut: return "timed_out";
    case TeleopState::kEstop: return "estop";
  }
  return "?";
}

const char* ToString(DecodeStatus s) {
  switch (s) {
    case DecodeStatus::kOk: return "ok";
    case DecodeStatus::kBadMagic: return "bad magic";
    case DecodeStatus::kBadVersion: return "bad version";
    case DecodeStatus::kBadSize: return "bad size";
    case DecodeStatus::kBadCrc: return "bad CRC";
    case DecodeStatus::kBadReserved: return "bad reserved or request byte";
  }
  return "?";
}

FrameBytes Encode(const TeleopFrame& f) {
  FrameBytes b{};
  Put32(&b[0], kFrameMagic);
  Put16(&b[4], kWireVersion);
  Put16(&b[6], kFrameBytes);
  Put32(&b[8], f.sequence);
  PutF(&b[12], f.vx_mps);
  PutF(&b[16], f.vy_mps);
  PutF(&b[20], f.yaw_rate_radps);
  b[24] = f.gait;
  b[25] = f.mode;
  b[26] = f.task;
  b[27] = f.planner;
  b[28] = f.flags;
  Put32(&b[32], f.client_time_ms);
  Put32(&b[36], Crc(b.data(), 36));
  return b;
}

DecodeStatus Decode(const std::uint8_t* b, TeleopFrame* out) {
  if (const DecodeStatus s = CheckEnvelope(b, kFrameMagic, kFrameBytes); s != DecodeStatus::kOk) return s;
  if (b[29] || b[30] || b[31] || (b[28] & ~(kFlagDeadman | kFlagEstop | kFlagReset))) return DecodeStatus::kBadReserved;
  if (b[24] > kMaxGaitByte || b[25] > kMaxModeByte || b[26] > kMaxTaskByte || b[27] > kMaxPlannerByte)
    return DecodeStatus::kBadReserved;
  out->sequence = Get32(b + 8);
  out->vx_mps = GetF(b + 12);
  out->vy_mps = GetF(b + 16);
  out->yaw_rate_radps = GetF(b + 20);
  out->gait = b[24];
  out->mode = b[25];
  out->task = b[26];
  out->planner = b[27];
  out->flags = b[28];
  out->client_time_ms = Get32(b + 32);
  return DecodeStatus::kOk;
}

ReplyBytes Encode(const TeleopReply& r) {
  ReplyBytes b{};
  Put32(&b[0], kReplyMagic);
  Put16(&b[4], kWireVersion);
  Put16(&b[6], kReplyBytes);
  Put32(&b[8], r.last_sequence);
  Put32(&b[12], r.server_tick);
  PutF(&b[16], r.t_s);
  PutF(&b[20], r.x_m);
  PutF(&b[24], r.y_m);
  PutF(&b[28], r.z_m);
  PutF(&b[32], r.yaw_rad);
  PutF(&b[36], r.vx_mps);
  PutF(&b[40], r.vy_mps);
  PutF(&b[44], r.yaw_rate_radps);
  b[48] = static_cast<std::uint8_t>(r.state);
  b[49] = r.gait;
  b[50] = r.mode;
  b[51] = r.flags;
  PutF(&b[52], r.commanded_vx_mps);
  Put32(&b[56], r.rejected);
  Put32(&b[60], Crc(b.data(), 60));
  return b;
}

DecodeStatus Decode(const std::uint8_t* b, TeleopReply* out) {
  if (const DecodeStatus s = CheckEnvelope(b, kReplyMagic, kReplyBytes); s != DecodeStatus::kOk) return s;
  if (b[48] > static_cast<std::uint8_t>(TeleopState::kEstop)) return DecodeStatus::kBadReserved;
  out->last_sequence = Get32(b + 8);
  out->server_tick = Get32(b + 12);
  out->t_s = GetF(b + 16);
  out->x_m = GetF(b + 20);
  out->y_m = GetF(b + 24);
  out->z_m = GetF(b + 28);
  out->yaw_rad = GetF(b + 32);
  out->vx_mps = GetF(b + 36);
  out->vy_mps = GetF(b + 40);
  out->yaw_rate_radps = GetF(b + 44);
  out->state = static_cast<TeleopState>(b[48]);
  out->gait = b[49];
  out->mode = b[50];
  out->flags = b[51];
  out->commanded_vx_mps = GetF(b + 52);
  out->rejected = Get32(b + 56);
  return DecodeStatus::kOk;
}

}  // namespace alphred::teleop
