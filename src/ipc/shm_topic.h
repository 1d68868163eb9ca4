// A typed topic over shared memory: ShmWriter<T> creates it, ShmReader<T> attaches to it,
// from any process. The same protocol as core/mailbox.h (one writer, latest value, a
// sequence number) through a seqlock (ipc/seqlock.h), so a loop's code does not change when
// its peer moves to another process.
//
//   ipc::ShmWriter<hal::SensorFrame> out(ipc::TopicName(session, "sensors"), kSensorLayout);
//   ipc::ShmReader<hal::SensorFrame> in(ipc::TopicName(session, "sensors"), kSensorLayout, 2.0);
//
// Construction creates / attaches (allocates, system calls, IpcError: ipc/shm_segment.h);
// Write and Read are loads and stores only, for the 1 kHz path.
#pragma once

#include <cstdint>
#include <string>

#include "ipc/seqlock.h"
#include "ipc/shm_segment.h"

namespace alphred::ipc {

// "/alphred.<session>.<topic>": the POSIX name of a topic of one run (session: e.g. the pid
// of the process that starts the run, so that two runs on one machine never share a topic).
std::string TopicName(const std::string& session, const std::string& topic);

template <class T>
SegmentSpec SpecFor(const std::string& topic, std::uint32_t layout_version, const char* type_name) {
  return SegmentSpec{topic, type_name, layout_version, sizeof(T), sizeof(SegmentHeader) + SeqlockBytes(sizeof(T))};
}

template <class T>
class ShmWriter {
 public:
  // layout_version: bumped by whoever changes T's layout; readers built with another refuse to attach.
  ShmWriter(const std::string& topic, std::uint32_t layout_version, const char* type_name = "message")
      : segment_(ShmSegment::Create(SpecFor<T>(topic, layout_version, type_name))), slot_(segment_.payload()) {}

  void Write(const T& value, double stamp_s) { slot_.Write(value, stamp_s); }
  std::uint64_t published() const { return slot_.published(); }
  const std::string& name() const { return segment_.name(); }

 private:
  ShmSegment segment_;
  SeqlockView<T> slot_;
};

template <class T>
class ShmReader {
 public:
  // Waits up to timeout_s for the writer (ShmSegment::Attach).
  ShmReader(const std::string& topic, std::uint32_t layout_version, double timeout_s, const char* type_name = "message")
      : segment_(ShmSegment::Attach(SpecFor<T>(topic, layout_version, type_name), timeout_s)),
        slot_(const_cast<void*>(segment_.payload())) {}

  ReadStatus Read(T* out, double* stamp_s = nullptr, std::uint64_t* count = nullptr) const {
    return slot_.Read(out, stamp_s, count);
  }
  std::uint64_t published() const { return slot_.published(); }
  // The writer's pid at attach (for heartbeat diagnostics).
  std::uint32_t writer_pid() const { return segment_.header().writer_pid; }

 private:
  ShmSegment segment_;
  SeqlockView<T> slot_;   // read only: the mapping is PROT_READ
};

}  // namespace alphred::ipc
