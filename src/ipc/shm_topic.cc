#include "ipc/shm_topic.h"

namespace alphred::ipc {

const char* ToString(ReadStatus s) {
  switch (s) {
    case ReadStatus::kOk: return "ok";
    case ReadStatus::kEmpty: return "empty";
    case ReadStatus::kBusy: return "busy";
  }
  return "?";
}

std::string TopicName(const std::string& session, const std::string& topic) {
  return "/alphred." + session + "." + topic;
}

}  // namespace alphred::ipc
