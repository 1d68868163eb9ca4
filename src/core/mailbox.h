// Mailbox<T>: how the loops (HAL, estimator, controller, MPC, planner) hand each other data.
// One writer, any number of readers, latest value only: a reader never waits for the writer
// and never sees a queue; it sees the newest message and its sequence number (0: nothing
// written yet). T is a fixed-size message (no pointers into the heap), so that the same
// protocol maps onto shared memory (a seqlock or a triple buffer per topic, the runtime
// issue) without changing a writer or a reader.
//
// This implementation is the in-process one for the lockstep driver: a single slot, written
// and read on one thread, so Latest() can hand out a reference (valid until the next write).
// A writer fills a message in place with Loan() and makes it visible with Publish(), or
// copies one in with Write(). Nothing here allocates after construction.
#pragma once

#include <cstdint>
#include <type_traits>

namespace alphred {

template <class T>
class Mailbox {
  static_assert(!std::is_pointer_v<T> && !std::is_reference_v<T>, "a message is a value");

 public:
  // Writer: the slot to fill in place; Publish() makes it the latest message.
  T& Loan() { return value_; }
  void Publish(double stamp_s) {
    stamp_s_ = stamp_s;
    ++sequence_;
  }
  void Write(const T& value, double stamp_s) {
    value_ = value;
    Publish(stamp_s);
  }

  // Readers. sequence() counts the messages published so far (0: none, Latest() is T{}).
  std::uint64_t sequence() const { return sequence_; }
  bool empty() const { return sequence_ == 0; }
  const T& Latest() const { return value_; }
  double stamp_s() const { return stamp_s_; }   // the writer's time of the latest message
  // Copies the latest message out; false (and *out untouched) when nothing was written.
  bool Read(T* out) const {
    if (sequence_ == 0) return false;
    *out = value_;
    return true;
  }

 private:
  T value_{};
  double stamp_s_ = 0.0;
  std::uint64_t sequence_ = 0;
};

}  // namespace alphred
