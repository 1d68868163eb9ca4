# Shared-memory transport between the runtime's processes (docs/runtime.md): POSIX shm + seqlock.
alphred_module(ipc SOURCES shm_segment.cc shm_topic.cc DEPS rt)
