// LocalTopic<T>: a seqlock slot (ipc/seqlock.h) in this process's memory, for two threads:
// the same protocol as a shared-memory topic, so a thread can later become a process.
#pragma once

#include <cstddef>

#include "ipc/seqlock.h"

namespace alphred::ipc {

template <class T>
class LocalTopic {
 public:
  LocalTopic() : view_(storage_) {}
  LocalTopic(const LocalTopic&) = delete;
  LocalTopic& operator=(const LocalTopic&) = delete;

  void Write(const T& value, double stamp_s) { view_.Write(value, stamp_s); }
  ReadStatus Read(T* out, double* stamp_s = nullptr, std::uint64_t* count = nullptr) const {
    return view_.Read(out, stamp_s, count);
  }
  std::uint64_t published() const { return view_.published(); }

 private:
  alignas(64) unsigned char storage_[SeqlockBytes(sizeof(T))] = {};
  SeqlockView<T> view_;
};

}  // namespace alphred::ipc
