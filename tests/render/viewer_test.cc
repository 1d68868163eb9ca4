#include "render/viewer.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "render_test_util.h"

namespace alphred::render {
namespace {

// Restores an environment variable when the test ends.
class ScopedUnsetEnv {
 public:
  explicit ScopedUnsetEnv(const char* name) : name_(name) {
    if (const char* v = std::getenv(name)) old_ = v;
    unsetenv(name);
  }
  ~ScopedUnsetEnv() {
    if (old_) setenv(name_, old_->c_str(), 1);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

class ViewerTest : public test_util::StrictMujocoTest {};

TEST_F(ViewerTest, FailsCleanlyWithoutADisplay) {
  ScopedUnsetEnv display("DISPLAY");
  ScopedUnsetEnv wayland("WAYLAND_DISPLAY");
  test_util::TempDir dir;
  auto model = test_util::LoadArena(dir, 640, 480);
  auto data = test_util::StandingData(model.get());
  int steps = 0;
  ::testing::internal::CaptureStderr();
  const int code = RunViewer(model.get(), data.get(), [&steps](mjData*) {
    ++steps;
    return true;
  });
  const std::string message = ::testing::internal::GetCapturedStderr();
  EXPECT_EQ(code, 1);
  EXPECT_EQ(steps, 0);
  EXPECT_NE(message.find("no display"), std::string::npos) << message;
}

}  // namespace
}  // namespace alphred::render
