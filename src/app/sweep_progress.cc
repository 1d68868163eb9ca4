#include <chrono>
#include <cstdio>

#include "app/sweep_executor.h"

namespace alphred::app {
namespace {

double NowS() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

std::string Duration(double s) {
  char buf[32];
  const long t = static_cast<long>(s + 0.5);
  if (t >= 3600) std::snprintf(buf, sizeof(buf), "%ldh%02ldm", t / 3600, (t / 60) % 60);
  else std::snprintf(buf, sizeof(buf), "%ldm%02lds", t / 60, t % 60);
  return buf;
}

// Without a terminal: a line every 5 % of the runs, and at least every 30 s.
constexpr int kLineEveryPercent = 5;
constexpr double kLineEveryS = 30.0;

}  // namespace

SweepProgress::SweepProgress(int total, bool bar) : total_(total), bar_(bar), start_s_(NowS()) {}

void SweepProgress::Update(int done, int crashed) { Draw(done, crashed, false); }

void SweepProgress::Finish(int done, int crashed) { Draw(done, crashed, true); }

void SweepProgress::Draw(int done, int crashed, bool final) {
  const double elapsed = NowS() - start_s_;
  const double f = total_ > 0 ? static_cast<double>(done) / total_ : 1.0;
  const std::string eta = done > 0 && done < total_ ? ", ETA " + Duration(elapsed * (total_ - done) / done) : "";
  char crash[32] = "";
  if (crashed > 0) std::snprintf(crash, sizeof(crash), ", %d crashed", crashed);
  if (bar_) {
    constexpr int kWidth = 30;
    char bar[kWidth + 1];
    for (int i = 0; i < kWidth; ++i) bar[i] = i < static_cast<int>(f * kWidth) ? '#' : '.';
    bar[kWidth] = '\0';
    std::fprintf(stderr, "\r[%s] %3.0f%%  %d / %d runs%s  %s%s\x1b[K", bar, 100 * f, done, total_, crash,
                 Duration(elapsed).c_str(), eta.c_str());
    if (final) std::fputc('\n', stderr);
    std::fflush(stderr);
    return;
  }
  const int step = total_ * kLineEveryPercent / 100 > 0 ? total_ * kLineEveryPercent / 100 : 1;
  const bool due = final || (done != last_line_done_ && (done / step != last_line_done_ / step || elapsed - last_line_s_ >= kLineEveryS));
  if (!due || (final && done == last_line_done_)) return;
  std::fprintf(stderr, "sweep: %d / %d runs (%.0f %%)%s, %s%s\n", done, total_, 100 * f, crash, Duration(elapsed).c_str(),
               eta.c_str());
  std::fflush(stderr);
  last_line_done_ = done;
  last_line_s_ = elapsed;
}

}  // namespace alphred::app
