#include "testing/mujoco_from_string.h"

#include <cstring>
#include <memory>

namespace alphred::testing {

ModelPtr LoadModelFromString(const std::string& mjcf, std::string* error) {
  constexpr const char* kName = "model.xml";
  auto vfs = std::make_unique<mjVFS>();   // large (MuJoCo's file table): not on the stack
  mj_defaultVFS(vfs.get());
  if (mj_makeEmptyFileVFS(vfs.get(), kName, static_cast<int>(mjcf.size())) != 0) {
    *error = "MuJoCo's virtual file system refused the model's text";
    return nullptr;
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), kName)], mjcf.data(), mjcf.size());
  char message[1000] = "";
  ModelPtr m(mj_loadXML(kName, vfs.get(), message, sizeof(message)));
  mj_deleteVFS(vfs.get());
  *error = message;
  return m;
}

}  // namespace alphred::testing
