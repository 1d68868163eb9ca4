// ShmSegment: one POSIX shared-memory segment (shm_open + mmap) holding one topic, with the
// header every peer checks before it reads a byte of payload:
//   magic            written last by the creator (release): a reader never sees a half-made header
//   transport        kTransportVersion, the layout of this header and of the seqlock slot
//   layout_version   the message type's version, chosen by the code that defines the message
//   message_size     sizeof(T) of the writer's message type
//   segment_size     bytes mapped
//   writer_pid       the creator, so that a segment left by a dead writer can be reclaimed
//   type_name        for error messages
// Creation and attach allocate, make system calls and throw IpcError; once attached, the
// mapping is plain memory: nothing here runs in a loop's cycle.
#pragma once

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace alphred::ipc {

// Bad set-up: a topic that never appeared, a peer built with another layout, a second writer.
class IpcError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

inline constexpr std::uint32_t kSegmentMagic = 0x414c5048u;   // "ALPH"
inline constexpr std::uint32_t kTransportVersion = 1;

struct SegmentHeader {
  std::uint32_t magic;            // accessed atomically (std::atomic_ref)
  std::uint32_t transport;
  std::uint32_t layout_version;
  std::uint32_t writer_pid;
  std::uint64_t message_size;
  std::uint64_t segment_size;
  char type_name[64];
};
static_assert(sizeof(SegmentHeader) % 8 == 0);

// What a peer expects of a topic's segment.
struct SegmentSpec {
  std::string topic;               // "/alphred.<session>.<topic>", a POSIX shm name (one '/', first)
  const char* type_name = "";
  std::uint32_t layout_version = 0;
  std::uint64_t message_size = 0;
  std::uint64_t segment_size = 0;  // header included
};

class ShmSegment {
 public:
  // The writer's side: creates the segment, zero-filled, and publishes its header. A segment
  // of the same name whose writer is still alive is an IpcError (one writer per topic); one
  // left by a dead process (crash, kill -9) is unlinked and made again.
  static ShmSegment Create(const SegmentSpec& spec);
  // A reader's side: maps the segment read-only once it exists and its header is published,
  // polling every millisecond for up to timeout_s (a peer may start later). IpcError on a
  // timeout, or at once on a header that does not match spec (transport, layout version,
  // message size, segment size), naming both values.
  static ShmSegment Attach(const SegmentSpec& spec, double timeout_s);

  ShmSegment(ShmSegment&& o) noexcept;
  ShmSegment& operator=(ShmSegment&& o) noexcept;
  ShmSegment(const ShmSegment&) = delete;
  ShmSegment& operator=(const ShmSegment&) = delete;
  ~ShmSegment();   // unmaps; the creator also unlinks the name

  const SegmentHeader& header() const { return *static_cast<const SegmentHeader*>(base_); }
  // The bytes after the header (8-byte aligned).
  void* payload() { return static_cast<char*>(base_) + sizeof(SegmentHeader); }
  const void* payload() const { return static_cast<const char*>(base_) + sizeof(SegmentHeader); }
  std::size_t size() const { return size_; }
  const std::string& name() const { return name_; }

  // Removes a topic's name (a tidy-up for tests and for `serve` at exit); false if absent.
  static bool Unlink(const std::string& topic);

 private:
  ShmSegment(void* base, std::size_t size, std::string name, bool owner)
      : base_(base), size_(size), name_(std::move(name)), owner_(owner) {}
  void Release();

  void* base_ = nullptr;
  std::size_t size_ = 0;
  std::string name_;
  bool owner_ = false;
};

}  // namespace alphred::ipc
