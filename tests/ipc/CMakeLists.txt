alphred_test(shm_topic_test SOURCES shm_topic_test.cc DEPS alphred::ipc)
# Its own binary: it replaces the global operator new to count allocations.
alphred_test(shm_hot_path_test SOURCES shm_hot_path_test.cc DEPS alphred::ipc)
