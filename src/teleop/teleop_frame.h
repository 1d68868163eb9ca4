// The teleoperation wire format (docs/teleop.md): fixed-size little-endian frames over TCP
// at 40 Hz (D 2.3). The operator sends TeleopFrame; the robot answers each server tick with
// TeleopReply. Both end in a CRC-32 (ISO-HDLC, record/crc32.h) of the bytes before it.
//
// TeleopFrame, 40 bytes:
//   0  u32 magic 0x4c455441 ("ATEL")     4  u16 version (1)     6  u16 size (40)
//   8  u32 sequence (strictly increasing per connection)
//  12  f32 vx_mps    16  f32 vy_mps    20  f32 yaw_rate_radps      (body frame, D 2.3)
//  24  u8 gait request (0 none, 1 + GaitType)        25  u8 mode request (0 none, 1 + LocomotionMode)
//  26  u8 task request (TaskKind, 0 none)            27  u8 planner (0 keep, 1 straight line,
//                                                         2 zmp_qp, 3 nlp: trajectory optimization, D 3.4)
//  28  u8 flags: bit 0 deadman held, bit 1 e-stop, bit 2 reset (clears a latched e-stop)
//  29  3 bytes reserved, zero      32  u32 client time, ms (for the operator's own latency figure)
//  36  u32 CRC-32 of bytes 0..35
//
// TeleopReply, 64 bytes:
//   0  u32 magic 0x54425241 ("ARBT")     4  u16 version (1)     6  u16 size (64)
//   8  u32 last accepted frame sequence  12  u32 server tick
//  16  f32 robot time t_s    20..28 f32 x, y, z of the estimated base, world frame, m
//  32  f32 estimated yaw rad   36 f32 vx_B   40 f32 vy_B m/s   44 f32 yaw rate rad/s (estimate)
//  48  u8 teleop state (TeleopState)   49 u8 gait requested last (0 none, 1 + GaitType)
//  50  u8 mode requested last (0 none, 1 + LocomotionMode)   51 u8 flags: bit 0 e-stop latched,
//      bit 1 fell, bit 2 another operator was refused since the last reply
//  52  f32 commanded vx after the safety rules   56 u32 frames rejected so far (all kinds)
//  60  u32 CRC-32 of bytes 0..59
#pragma once

#include <array>
#include <cstdint>

namespace alphred::teleop {

inline constexpr std::uint32_t kFrameMagic = 0x4c455441u;   // "ATEL" in little-endian bytes
inline constexpr std::uint32_t kReplyMagic = 0x54425241u;   // "ARBT"
inline constexpr std::uint16_t kWireVersion = 1;
inline constexpr std::size_t kFrameBytes = 40;
inline constexpr std::size_t kReplyBytes = 64;

inline constexpr std::uint8_t kFlagDeadman = 1u << 0;
inline constexpr std::uint8_t kFlagEstop = 1u << 1;
inline constexpr std::uint8_t kFlagReset = 1u << 2;

// The operator's safety state as the robot applies it (teleop_safety.h).
enum class TeleopState : std::uint8_t {
  kNoClient,    // nobody connected, or nothing received yet: hold still
  kActive,      // a fresh frame with the deadman held: its velocity (clamped)
  kRamping,     // the last frame is late by more than 3 periods: velocity ramps to zero
  kStopped,     // deadman released: zero velocity
  kTimedOut,    // no frame for 0.5 s: zero velocity
  kEstop,       // e-stop latched until a reset frame
};
const char* ToString(TeleopState s);

enum class PlannerChoice : std::uint8_t { kKeep = 0, kStraightLine = 1, kZmpQp = 2, kNlp = 3 };

struct TeleopFrame {
  std::uint32_t sequence = 0;
  float vx_mps = 0, vy_mps = 0, yaw_rate_radps = 0;
  std::uint8_t gait = 0;      // 0 none, 1 + GaitType
  std::uint8_t mode = 0;      // 0 none, 1 + LocomotionMode
  std::uint8_t task = 0;      // TaskKind
  std::uint8_t planner = 0;   // PlannerChoice
  std::uint8_t flags = 0;
  std::uint32_t client_time_ms = 0;
  bool deadman() const { return flags & kFlagDeadman; }
  bool estop() const { return flags & kFlagEstop; }
  bool reset() const { return flags & kFlagReset; }
};

struct TeleopReply {
  std::uint32_t last_sequence = 0;
  std::uint32_t server_tick = 0;
  float t_s = 0;
  float x_m = 0, y_m = 0, z_m = 0, yaw_rad = 0;
  float vx_mps = 0, vy_mps = 0, yaw_rate_radps = 0;
  TeleopState state = TeleopState::kNoClient;
  std::uint8_t gait = 0, mode = 0, flags = 0;
  float commanded_vx_mps = 0;
  std::uint32_t rejected = 0;
};
inline constexpr std::uint8_t kReplyEstopLatched = 1u << 0;
inline constexpr std::uint8_t kReplyFell = 1u << 1;
inline constexpr std::uint8_t kReplyRefused = 1u << 2;

// Why a frame was refused (a malformed frame is dropped; the others are counted by kind).
enum class DecodeStatus : std::uint8_t {
  kOk,
  kBadMagic,
  kBadVersion,
  kBadSize,
  kBadCrc,
  kBadReserved,   // reserved bytes not zero, an unknown flag, or a request byte out of range
};
const char* ToString(DecodeStatus s);

using FrameBytes = std::array<std::uint8_t, kFrameBytes>;
using ReplyBytes = std::array<std::uint8_t, kReplyBytes>;

FrameBytes Encode(const TeleopFrame& f);
ReplyBytes Encode(const TeleopReply& r);
// Checks magic, version, size, CRC and the reserved bytes, then the request bytes' ranges.
DecodeStatus Decode(const std::uint8_t* bytes, TeleopFrame* out);
DecodeStatus Decode(const std::uint8_t* bytes, TeleopReply* out);

// Request byte ranges: gait 0..8 (GaitType has 8 kinds), mode 0..6, task 0..4, planner 0..3.
inline constexpr std::uint8_t kMaxGaitByte = 8, kMaxModeByte = 6, kMaxTaskByte = 4, kMaxPlannerByte = 3;

}  // namespace alphred::teleop
