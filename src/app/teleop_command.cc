#include "app/teleop_command.h"

#include <fcntl.h>
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>

#include "teleop/monotonic_clock.h"
#include "teleop/operator_input.h"
#include "teleop/teleop_client.h"

namespace alphred::app {
namespace {

using namespace alphred::teleop;

const char* kHelp =
    "Drives a robot run by `alphred serve --teleop PORT` at 40 Hz (docs/teleop.md), showing on\n"
    "one line what is sent and what the robot reports.\n"
    "\n"
    "Keyboard (--keyboard, the default; the terminal is put in raw mode):\n"
    "  w / s, up / down     vx +/- 0.1 m/s        a / d   vy +/- 0.1 m/s (left positive)\n"
    "  q / e, left / right  yaw rate +/- 0.1 rad/s (left positive)\n"
    "  space  all velocities to zero      k  deadman on / off (a terminal has no key release)\n"
    "  g  next gait    m  next mode    p  next planner\n"
    "  x  e-stop (latched on the robot)   r  reset the e-stop (then k to drive again)\n"
    "  Ctrl-C / Ctrl-D  quit (the robot stops)\n"
    "Gamepad (--gamepad /dev/input/jsN, Linux joystick API, Xbox layout):\n"
    "  left stick: vx, vy   right stick: yaw rate   LB (held): deadman\n"
    "  A next gait   Y next mode   Back next planner   B e-stop   Start reset\n"
    "\n"
    "Exit status: 0 the operator quit, 1 no connection or the device failed, 2 bad input.\n";

struct Options {
  std::string target;
  bool keyboard = false;
  std::string gamepad;
  double connect_timeout_s = 10.0;
};

volatile std::sig_atomic_t g_stop = 0;
void OnSignal(int) { g_stop = 1; }

// The terminal in raw mode for as long as this lives (restored on every exit path).
class RawTerminal {
 public:
  RawTerminal() {
    if (!isatty(STDIN_FILENO) || tcgetattr(STDIN_FILENO, &saved_) != 0) return;
    termios raw = saved_;
    cfmakeraw(&raw);
    raw.c_oflag |= OPOST | ONLCR;   // keep "\n" as a new line for our own output
    raw.c_cc[VMIN] = 0;
    raw.c_cc[VTIME] = 0;
    active_ = tcsetattr(STDIN_FILENO, TCSANOW, &raw) == 0;
  }
  ~RawTerminal() {
    if (active_) tcsetattr(STDIN_FILENO, TCSANOW, &saved_);
  }

 private:
  termios saved_ = {};
  bool active_ = false;
};

// Decodes terminal bytes into keys and arrows (ESC [ A..D).
class KeyDecoder {
 public:
  void Feed(const char* p, std::size_t n, OperatorInput* in, const TeleopLimits& L) {
    for (std::size_t i = 0; i < n; ++i) {
      const char c = p[i];
      if (esc_ == 1) {
        esc_ = c == '[' ? 2 : 0;
        continue;
      }
      if (esc_ == 2) {
        esc_ = 0;
        ApplyArrow(in, c == 'A' ? Arrow::kUp : c == 'B' ? Arrow::kDown : c == 'D' ? Arrow::kLeft : c == 'C' ? Arrow::kRight : Arrow::kNone, L);
        continue;
      }
      if (c == 27) {
        esc_ = 1;
        continue;
      }
      ApplyKey(in, c, L);
    }
  }

 private:
  int esc_ = 0;
};

void StatusLine(const OperatorInput& in, const TeleopClient& client, const TeleopReply& r, bool have_reply, const char* device) {
  char robot[200];
  if (!client.connected()) std::snprintf(robot, sizeof(robot), "DISCONNECTED: %s", client.error().c_str());
  else if (!have_reply) std::snprintf(robot, sizeof(robot), "connected, no reply yet");
  else
    std::snprintf(robot, sizeof(robot), "t %6.2f x %+6.2f y %+6.2f yaw %+5.2f vx %+5.2f wz %+5.2f %s%s%s gait %s cmd_vx %+5.2f rej %u",
                  r.t_s, r.x_m, r.y_m, r.yaw_rad, r.vx_mps, r.yaw_rate_radps, ToString(r.state),
                  (r.flags & kReplyEstopLatched) ? " ESTOP-LATCHED" : "", (r.flags & kReplyFell) ? " FELL" : "",
                  GaitByteName(r.gait), r.commanded_vx_mps, r.rejected);
  std::printf("\r\x1b[2Ksent #%u vx %+.2f vy %+.2f wz %+.2f %s%s gait %s mode %s plan %s%s | robot %s", client.sequence(),
              in.vx_mps, in.vy_mps, in.yaw_rate_radps, in.deadman ? "DEADMAN" : "deadman-off", in.estop ? " ESTOP" : "",
              GaitByteName(in.gait), ModeByteName(in.mode), PlannerByteName(in.planner), device, robot);
  std::fflush(stdout);
}

int Teleop(const Options& o) {
  const std::size_t colon = o.target.rfind(':');
  int port = -1;
  if (colon != std::string::npos) {
    const char* b = o.target.data() + colon + 1;
    const char* e = o.target.data() + o.target.size();
    const auto [end, ec] = std::from_chars(b, e, port);
    if (ec != std::errc() || end != e) port = -1;
  }
  if (colon == std::string::npos || colon == 0 || port < 1 || port > 65535) {
    std::fprintf(stderr, "alphred teleop: '%s' is not HOST:PORT (port 1..65535)\n", o.target.c_str());
    return 2;
  }
  if (o.keyboard && !o.gamepad.empty()) {
    std::fprintf(stderr, "alphred teleop: --keyboard and --gamepad exclude each other\n");
    return 2;
  }
  int js = -1;
  if (!o.gamepad.empty()) {
    // Non-blocking: a FIFO opens without a writer, a device without an event.
    js = open(o.gamepad.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC);
    if (js < 0) {
      std::fprintf(stderr, "alphred teleop: --gamepad: cannot open '%s': %s\n", o.gamepad.c_str(), std::strerror(errno));
      return 2;
    }
  }
  struct sigaction sa = {};
  sa.sa_handler = OnSignal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  TeleopClient client(o.target.substr(0, colon), port);
  if (!client.Connect(o.connect_timeout_s)) {
    std::fprintf(stderr, "alphred teleop: %s\n", client.error().c_str());
    if (js >= 0) close(js);
    return 1;
  }
  const TeleopLimits limits;
  OperatorInput in;
  KeyDecoder keys;
  const GamepadMap map;
  TeleopReply reply;
  bool have_reply = false;
  int status = 0;
  const char* device = js >= 0 ? " [gamepad]" : " [keyboard]";
  std::unique_ptr<RawTerminal> raw;
  if (js < 0) raw = std::make_unique<RawTerminal>();
  std::printf("alphred teleop: connected to %s%s; %s\n", o.target.c_str(), device,
              js >= 0 ? "hold LB to drive" : "k: deadman, w/s a/d q/e: velocity, space: zero, Ctrl-C: quit");
  const double period = limits.period_s;
  double next_send = MonotonicSeconds(), next_reconnect = 0.0;
  while (!g_stop && !in.quit) {
    const double now = MonotonicSeconds();
    pollfd fds[2] = {{js >= 0 ? js : STDIN_FILENO, POLLIN, 0}, {client.fd(), POLLIN, 0}};
    const int wait_ms = std::max(0, static_cast<int>(std::ceil((next_send - now) * 1e3)));
    poll(fds, client.connected() ? 2 : 1, wait_ms);
    if (fds[0].revents & (POLLIN | POLLHUP)) {
      if (js >= 0) {
        std::uint8_t ev[8 * 64];
        const ssize_t n = read(js, ev, sizeof(ev));
        if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK) {
          std::fprintf(stderr, "\nalphred teleop: --gamepad: %s: %s\n", o.gamepad.c_str(), std::strerror(errno));
          in.deadman = false;
          status = 1;
          break;
        }
        for (ssize_t i = 0; i + 8 <= n; i += 8) {
          JsEvent e;
          std::memcpy(&e.time_ms, ev + i, 4);
          std::memcpy(&e.value, ev + i + 4, 2);
          e.type = ev[i + 6];
          e.number = ev[i + 7];
          ApplyJsEvent(&in, e, map, limits);
        }
        if (n == 0) usleep(1000);   // a FIFO without a writer reads as end of file: not an event
      } else {
        char buf[64];
        const ssize_t n = read(STDIN_FILENO, buf, sizeof(buf));
        if (n > 0) keys.Feed(buf, static_cast<std::size_t>(n), &in, limits);
        else if (n == 0 && !isatty(STDIN_FILENO)) in.quit = true;   // input closed
      }
    }
    if (client.Receive(&reply)) have_reply = true;
    if (MonotonicSeconds() >= next_send) {
      next_send += period;
      if (MonotonicSeconds() > next_send + period) next_send = MonotonicSeconds();   // no burst after a stall
      if (client.connected()) client.Send(in.Frame());
      else if (MonotonicSeconds() >= next_reconnect) {
        client.Connect(0.0);
        next_reconnect = MonotonicSeconds() + 0.5;
      }
      StatusLine(in, client, reply, have_reply, device);
    }
  }
  // Leave the robot stopped: the deadman released, said once more before closing.
  in.deadman = false;
  if (client.connected()) client.Send(in.Frame());
  raw.reset();
  std::printf("\nalphred teleop: %u frames sent, %llu replies\n", client.sequence(), static_cast<unsigned long long>(client.replies()));
  if (js >= 0) close(js);
  return status;
}

}  // namespace

CommandRunner SetUpTeleopCommand(Arguments& sub) {
  auto o = std::make_shared<Options>();
  sub.Option("target", o->target, "the robot's teleop server").Required().TypeName("HOST:PORT");
  sub.Flag("--keyboard", o->keyboard, "drive with the keyboard (the default)");
  sub.Option("--gamepad", o->gamepad, "drive with this joystick device (/dev/input/jsN)").TypeName("DEV");
  sub.Option("--connect-timeout", o->connect_timeout_s, "keep trying to connect this long")
      .TypeName("S")
      .Check(ValueCheck::NonNegativeNumber());
  sub.Footer(kHelp);
  return [o] { return Teleop(*o); };
}

}  // namespace alphred::app
