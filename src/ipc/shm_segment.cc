#include "ipc/shm_segment.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <thread>
#include <utility>

namespace alphred::ipc {
namespace {

std::string Errno(const char* what, const std::string& name) {
  return std::string(what) + " '" + name + "': " + std::strerror(errno);
}

void CheckName(const std::string& name) {
  if (name.size() < 2 || name[0] != '/' || name.find('/', 1) != std::string::npos || name.size() > 250)
    throw IpcError("shared-memory topic '" + name + "': a name is '/' then up to 249 characters without '/'");
}

bool ProcessAlive(std::uint32_t pid) {
  if (pid == 0) return false;
  return kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

std::uint32_t LoadMagic(const SegmentHeader& h) {
  return std::atomic_ref<std::uint32_t>(const_cast<std::uint32_t&>(h.magic)).load(std::memory_order_acquire);
}

// The pid of the writer of an existing segment, 0 when it has no readable header.
std::uint32_t WriterOf(const std::string& name) {
  const int fd = shm_open(name.c_str(), O_RDONLY, 0);
  if (fd < 0) return 0;
  struct stat st = {};
  std::uint32_t pid = 0;
  if (fstat(fd, &st) == 0 && static_cast<std::size_t>(st.st_size) >= sizeof(SegmentHeader)) {
    void* p = mmap(nullptr, sizeof(SegmentHeader), PROT_READ, MAP_SHARED, fd, 0);
    if (p != MAP_FAILED) {
      const auto* h = static_cast<const SegmentHeader*>(p);
      if (LoadMagic(*h) == kSegmentMagic) pid = h->writer_pid;
      munmap(p, sizeof(SegmentHeader));
    }
  }
  close(fd);
  return pid;
}

std::string Describe(const SegmentSpec& s) {
  return "'" + s.topic + "' (" + s.type_name + ")";
}

}  // namespace

ShmSegment ShmSegment::Create(const SegmentSpec& spec) {
  CheckName(spec.topic);
  if (spec.segment_size < sizeof(SegmentHeader)) throw IpcError("shared-memory topic " + Describe(spec) + ": segment too small");
  int fd = -1;
  for (int attempt = 0; attempt < 2 && fd < 0; ++attempt) {
    fd = shm_open(spec.topic.c_str(), O_CREAT | O_EXCL | O_RDWR, 0600);
    if (fd >= 0 || errno != EEXIST) break;
    // One writer per topic: a live writer keeps its name; a dead one's segment is reclaimed.
    // A segment without a published header is taken as abandoned too: two writers racing to
    // create one topic is a set-up error this does not try to diagnose.
    const std::uint32_t pid = WriterOf(spec.topic);
    if (pid != 0 && ProcessAlive(pid))
      throw IpcError("shared-memory topic " + Describe(spec) + " already has a writer (pid " + std::to_string(pid) + ")");
    shm_unlink(spec.topic.c_str());
  }
  if (fd < 0) throw IpcError(Errno("cannot create shared-memory topic", spec.topic));
  if (ftruncate(fd, static_cast<off_t>(spec.segment_size)) != 0) {
    const std::string e = Errno("cannot size shared-memory topic", spec.topic);
    close(fd);
    shm_unlink(spec.topic.c_str());
    throw IpcError(e);
  }
  void* base = mmap(nullptr, spec.segment_size, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  close(fd);
  if (base == MAP_FAILED) {
    shm_unlink(spec.topic.c_str());
    throw IpcError(Errno("cannot map shared-memory topic", spec.topic));
  }
  // Touch every page now, so that the first write in a cycle takes no page fault.
  std::memset(base, 0, spec.segment_size);
  auto* h = static_cast<SegmentHeader*>(base);
  h->transport = kTransportVersion;
  h->layout_version = spec.layout_version;
  h->writer_pid = static_cast<std::uint32_t>(getpid());
  h->message_size = spec.message_size;
  h->segment_size = spec.segment_size;
  std::strncpy(h->type_name, spec.type_name, sizeof(h->type_name) - 1);
  std::atomic_ref<std::uint32_t>(h->magic).store(kSegmentMagic, std::memory_order_release);
  return ShmSegment(base, spec.segment_size, spec.topic, true);
}

ShmSegment ShmSegment::Attach(const SegmentSpec& spec, double timeout_s) {
  CheckName(spec.topic);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  const char* waiting_for = "the segment";
  for (;;) {
    const int fd = shm_open(spec.topic.c_str(), O_RDONLY, 0);
    if (fd >= 0) {
      struct stat st = {};
      if (fstat(fd, &st) == 0 && static_cast<std::uint64_t>(st.st_size) >= sizeof(SegmentHeader)) {
        const std::size_t size = static_cast<std::size_t>(st.st_size);
        void* base = mmap(nullptr, size, PROT_READ, MAP_SHARED, fd, 0);
        close(fd);
        if (base == MAP_FAILED) throw IpcError(Errno("cannot map shared-memory topic", spec.topic));
        ShmSegment seg(base, size, spec.topic, false);
        const SegmentHeader& h = seg.header();
        if (LoadMagic(h) == kSegmentMagic) {
          const std::string who = "shared-memory topic " + Describe(spec) + " written by pid " + std::to_string(h.writer_pid) + " (" +
                                  std::string(h.type_name, strnlen(h.type_name, sizeof(h.type_name))) + "): ";
          if (h.transport != kTransportVersion)
            throw IpcError(who + "transport version " + std::to_string(h.transport) + ", this reader expects " +
                           std::to_string(kTransportVersion));
          if (h.layout_version != spec.layout_version)
            throw IpcError(who + "layout version " + std::to_string(h.layout_version) + ", this reader expects " +
                           std::to_string(spec.layout_version));
          if (h.message_size != spec.message_size)
            throw IpcError(who + "message size " + std::to_string(h.message_size) + " bytes, this reader expects " +
                           std::to_string(spec.message_size));
          if (h.segment_size != spec.segment_size || size != spec.segment_size)
            throw IpcError(who + "segment size " + std::to_string(h.segment_size) + " bytes (" + std::to_string(size) +
                           " mapped), this reader expects " + std::to_string(spec.segment_size));
          return seg;
        }
        waiting_for = "its header";   // created, not yet published: retry
      } else {
        close(fd);
        waiting_for = "its size";
      }
    }
    if (std::chrono::steady_clock::now() >= deadline)
      throw IpcError("shared-memory topic " + Describe(spec) + ": timed out after " + std::to_string(timeout_s) +
                     " s waiting for " + waiting_for + " (is its writer running?)");
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
}

ShmSegment::ShmSegment(ShmSegment&& o) noexcept
    : base_(std::exchange(o.base_, nullptr)), size_(o.size_), name_(std::move(o.name_)), owner_(std::exchange(o.owner_, false)) {}

ShmSegment& ShmSegment::operator=(ShmSegment&& o) noexcept {
  if (this != &o) {
    Release();
    base_ = std::exchange(o.base_, nullptr);
    size_ = o.size_;
    name_ = std::move(o.name_);
    owner_ = std::exchange(o.owner_, false);
  }
  return *this;
}

ShmSegment::~ShmSegment() { Release(); }

void ShmSegment::Release() {
  if (!base_) return;
  munmap(base_, size_);
  if (owner_) shm_unlink(name_.c_str());
  base_ = nullptr;
}

bool ShmSegment::Unlink(const std::string& topic) { return shm_unlink(topic.c_str()) == 0; }

}  // namespace alphred::ipc
