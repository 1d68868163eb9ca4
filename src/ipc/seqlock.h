// Seqlock: one writer, any number of readers, latest value only; the writer never waits for
// a reader (Lamport's / the Linux kernel's seqlock, in the form of H.-J. Boehm, "Can seqlocks
// get along with programming language memory models?", MSPC 2012).
//
// The slot: a sequence counter, then the message as 64-bit words. The writer makes the
// counter odd, writes the words, makes it even (release). A reader loads the counter
// (acquire), copies the words, fences (acquire) and loads the counter again: equal and even
// means the copy is one whole message; otherwise it retries, at most kMaxReadTries times, and
// then reports kBusy (the caller keeps its previous message). Words are std::atomic with
// relaxed order, so a copy racing a write is defined behaviour, merely discarded.
//
// Every operation is loads and stores to memory: no system call, no allocation, no lock.
// The slot lives in ordinary memory (threads) or in a ShmSegment (processes); the atomics
// are lock-free and so address-free (static_assert below), which is what makes them valid
// across processes.
#pragma once

#include <atomic>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

namespace alphred::ipc {

static_assert(std::atomic<std::uint64_t>::is_always_lock_free, "the seqlock needs lock-free 64-bit atomics");

enum class ReadStatus : std::uint8_t {
  kOk,      // *out holds a whole message
  kEmpty,   // nothing published yet
  kBusy,    // the writer kept overwriting it during kMaxReadTries copies; *out untouched
};
const char* ToString(ReadStatus s);

inline constexpr int kMaxReadTries = 64;

// Words of a message of `bytes` bytes.
constexpr std::size_t WordsFor(std::size_t bytes) { return (bytes + 7) / 8; }

// The slot's layout, placement-constructed over zeroed memory (a ShmSegment is zero-filled;
// zero is "nothing published").
struct alignas(64) SeqlockHead {
  std::atomic<std::uint64_t> sequence;   // 2 x messages published, odd while writing
  std::atomic<std::uint64_t> stamp;      // the writer's time of the message, a double's bits
};
static_assert(sizeof(SeqlockHead) == 64);

constexpr std::size_t SeqlockBytes(std::size_t message_bytes) {
  return sizeof(SeqlockHead) + 8 * WordsFor(message_bytes);
}

// Which types may cross as bytes: trivially copyable ones, and those a message's owner
// declares plain (a specialization beside the message; e.g. structs of Eigen fixed-size
// matrices, whose storage is a plain array and whose copy is a copy of those bytes, but which
// Eigen does not declare trivially copyable). Never a type holding a pointer.
template <class T>
struct ShmCopyable : std::is_trivially_copyable<T> {};

// Writer and reader views over a slot at `memory` (SeqlockBytes(sizeof(T)) bytes, 64-aligned,
// zeroed before the first writer attaches). T: ShmCopyable, a fixed-size message.
template <class T>
class SeqlockView {
  static_assert(ShmCopyable<T>::value, "a shared-memory message is trivially copyable (or declared ShmCopyable)");

 public:
  static constexpr std::size_t kWords = WordsFor(sizeof(T));
  explicit SeqlockView(void* memory)
      : head_(static_cast<SeqlockHead*>(memory)),
        words_(reinterpret_cast<std::atomic<std::uint64_t>*>(static_cast<char*>(memory) + sizeof(SeqlockHead))) {}

  // Writer (one thread of one process): stores only.
  void Write(const T& value, double stamp_s) {
    const std::uint64_t s = head_->sequence.load(std::memory_order_relaxed);
    head_->sequence.store(s + 1, std::memory_order_relaxed);
    std::atomic_thread_fence(std::memory_order_release);   // the odd count before any word
    const auto* src = reinterpret_cast<const unsigned char*>(&value);
    for (std::size_t i = 0; i < kWords; ++i) {
      std::uint64_t w = 0;
      std::memcpy(&w, src + 8 * i, i + 1 < kWords ? 8 : sizeof(T) - 8 * i);
      words_[i].store(w, std::memory_order_relaxed);
    }
    head_->stamp.store(std::bit_cast<std::uint64_t>(stamp_s), std::memory_order_relaxed);
    head_->sequence.store(s + 2, std::memory_order_release);
  }

  // Messages published so far (0: none); a reader that sees it grow knows a message is new.
  std::uint64_t published() const { return head_->sequence.load(std::memory_order_acquire) / 2; }

  // Reader. On kOk: *out, *stamp_s and *count (the message's number, 1 for the first).
  ReadStatus Read(T* out, double* stamp_s = nullptr, std::uint64_t* count = nullptr) const {
    for (int attempt = 0; attempt < kMaxReadTries; ++attempt) {
      const std::uint64_t s1 = head_->sequence.load(std::memory_order_acquire);
      if (s1 == 0) return ReadStatus::kEmpty;
      if (s1 & 1) continue;   // a write in progress
      alignas(T) unsigned char buf[8 * kWords];
      for (std::size_t i = 0; i < kWords; ++i) {
        const std::uint64_t w = words_[i].load(std::memory_order_relaxed);
        std::memcpy(buf + 8 * i, &w, 8);
      }
      const std::uint64_t stamp = head_->stamp.load(std::memory_order_relaxed);
      std::atomic_thread_fence(std::memory_order_acquire);   // the copies before the second count
      if (head_->sequence.load(std::memory_order_relaxed) != s1) continue;   // torn: retry
      std::memcpy(static_cast<void*>(out), buf, sizeof(T));
      if (stamp_s) *stamp_s = std::bit_cast<double>(stamp);
      if (count) *count = s1 / 2;
      return ReadStatus::kOk;
    }
    return ReadStatus::kBusy;
  }

 private:
  SeqlockHead* head_;
  std::atomic<std::uint64_t>* words_;
};

}  // namespace alphred::ipc
