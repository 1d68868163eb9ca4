// Scenario fuzz test (issue 15): generated scenario files, from the keys and ranges that
// docs/scenarios.md documents, run through `alphred run` one process each, under a memory
// cap and a wall-time bound. Every case must end one of two ways:
//   rejected  exit 2, one line on stderr, "alphred run: FILE: KEY: PROBLEM" naming the file
//             and, when the case broke one known key, that key; no output folder written;
//   run       exit 0 (or 1: the robot fell, or the simulation failed and says so), a
//             summary.json that parses with `simulation_failed` as a bool, a log.csv of
//             finite numbers, and nothing else half-written (no *.tmp).
// Never a signal, never a hang, never an exit status other than 0, 1, 2.
//
// The reference for what must load and what must be rejected is the documentation's table
// of ranges, written again here (kNumbers and friends): a value inside its documented range
// in an otherwise valid file must run, one outside it must be rejected naming its key.
// Cases: valid files (random subsets of every key; every value at a bound of its range; lists
// up to their limits), one bad value (wrong type, quoted, tagged, NaN / inf, huge, tiny, out of range),
// an unknown key, a missing required key, structural errors (duplicate key, no value, a list
// as a key, a second document, wrong top level, long lists) and byte-level mutations of valid
// files (malformed YAML).
//
// Seeded: ALPHRED_FUZZ_SEED (default below) and ALPHRED_FUZZ_CASES (default 500); both are
// printed, with every failing case's file kept under the printed folder to rerun by hand.
// Simulated durations are at most 0.2 s, so the whole test takes about a minute.
#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "qp/ipopt_solver.h"
#include <nlohmann/json.hpp>

namespace alphred {
namespace {

namespace fs = std::filesystem;

constexpr std::uint64_t kDefaultSeed = 15015;
constexpr int kDefaultCases = 500;
constexpr double kMaxSimS = 0.2;             // longest simulated duration a valid case asks for
constexpr double kWallBoundS = 120.0;        // a case still running after this has hung
constexpr rlim_t kMemoryCapBytes = rlim_t{1} << 30;   // 1 GiB of address space (issue 15)
constexpr int kParallel = 2;                 // the machine's cores

// ---- Documented ranges (docs/scenarios.md), the test's reference ---------------------------
enum class Bound { kClosed, kOpen };   // whether the lower end is allowed ((0, hi] vs [0, hi])
struct NumberKey {
  const char* path;   // dotted path; "" parts are written by the generator
  double lo, hi;
  Bound lower = Bound::kClosed;
};
// Top-level and map numbers; a valid value is drawn inside, a bad one outside.
const NumberKey kNumbers[] = {
    {"ground.friction", 0.01, 10},
    {"ground.contact_time_constant_s", 0.002, 1},
    {"ground.contact_damping_ratio", 0.1, 10},
    {"gait.stance_s", 0.01, 10},
    {"gait.swing_s", 0.01, 10},
    {"mpc.dt_s", 0.001, 0.5},
    {"mpc.rate_hz", 0, 1000, Bound::kOpen},
    {"mpc.weights.force", 0, 1e6, Bound::kOpen},
    {"pd.rate_hz", 0, 1000, Bound::kOpen},
    {"pd.kp_height", 0, 1e6},
    {"pd.kd_height", 0, 1e6},
    {"pd.kd_yaw_rate", 0, 1e6},
    {"pd.max_yaw_moment", 0, 1e6},
    {"pd.yaw_friction_use", 0, 1e6},
    {"pd.kp_height_position", 0, 1e6},
    {"pd.kd_height_position", 0, 1e6},
    {"planning.latency_s", 0, 10},
    {"sensors.gyro_noise_radps", 0, 1},
    {"sensors.accel_noise_mps2", 0, 10},
    {"sensors.gyro_bias_walk_radps", 0, 0.1},
    {"sensors.accel_bias_walk_mps2", 0, 1},
    {"sensors.gyro_bias_init_radps", 0, 0.5},
    {"sensors.accel_bias_init_mps2", 0, 5},
    {"sensors.encoder_resolution_rad", 0, 0.1, Bound::kOpen},
    {"sensors.contact_threshold_n", 0, 1000, Bound::kOpen},
    {"sensors.contact_delay_s", 0, 0.199},
    {"sensors.contact_touchdown_delay_s", 0, 1},
    {"sensors.contact_false_swing_fraction", 0, 1},
    {"sensors.contact_false_pulse_s", 0, 1},
    {"camera.hfov_deg", 1, 170},
    {"camera.vfov_deg", 1, 170},
    {"camera.rate_hz", 0, 1000, Bound::kOpen},
    {"camera.noise_frac_at_2m", 0, 1},
    {"camera.quantization_m", 0, 1},
    {"camera.pitch_deg", -90, 90},
    {"estimator_rate_hz", 0, 1000, Bound::kOpen},
    {"planner_rate_hz", 0, 1000, Bound::kOpen},
    {"log_rate_hz", 0, 1000, Bound::kOpen},
    {"payload.mass_kg", 0, 50},
    {"actuator_strength", 0.5, 1.5},
};
struct VectorKey {
  const char* path;
  int n;
  double lo, hi;
};
const VectorKey kVectors[] = {
    {"mpc.weights.theta", 3, 0, 1e6},       {"mpc.weights.position", 3, 0, 1e6},
    {"mpc.weights.omega", 3, 0, 1e6},       {"mpc.weights.velocity", 3, 0, 1e6},
    {"pd.kp_attitude", 2, 0, 1e6},          {"pd.kd_attitude", 2, 0, 1e6},
    {"pd.kp_xy", 2, 0, 1e6},                {"pd.kd_xy", 2, 0, 1e6},
    {"pd.kp_attitude_position", 2, 0, 1e6}, {"pd.kd_attitude_position", 2, 0, 1e6},
    {"pd.joint_kp", 3, 0, 1e6},             {"pd.joint_kd", 3, 0, 1e6},
    {"camera.pos_B_m", 3, -2, 2},
    {"payload.offset", 3, -1, 1},
};
struct IntKey {
  const char* path;
  long lo, hi;
};
const IntKey kInts[] = {
    {"seed", 0, 2147483647}, {"mpc.horizon", 1, 20},       {"camera.width_px", 1, 320},
    {"camera.height_px", 1, 180}, {"planning.fail_plan", -1, 2147483647},
};
struct WordKey {
  const char* path;
  std::vector<const char*> words;
};
const WordKey kWords[] = {
    {"start", {"standing", "lying"}},
    {"mode", {"omni", "dynamic", "caster", "tripod", "biped", "pronk"}},
    {"gait.name", {"stand", "walk", "trot", "pace", "bound", "amble", "pronk", "flying_trot"}},
    {"controller", {"stand", "mpc", "pd"}},
    {"mpc.form", {"direct", "indirect"}},
    {"mpc.backend", {"active_set", "riccati", "dense"}},   // ipopt: valid, but slow and allocating
    {"pd.mode", {"position", "torque"}},
    {"planner", qp::IpoptAvailable() ? std::vector<const char*>{"straight_line", "zmp_qp", "nlp"}
                                     : std::vector<const char*>{"straight_line", "zmp_qp"}},   // nlp needs IPOPT
    {"planning.timing", {"fixed", "measured"}},
    {"estimator", {"ground_truth", "ekf", "ukf"}},
    {"contact_estimator", {"fused", "switch"}},
};
const char* const kBools[] = {"mpc.swing_dynamics", "planning.restart_after_stop", "sensors.imu_noise",
                              "sensors.encoder_quantization", "camera.enabled", "camera.noise"};

// ---- A scenario as a tree of keys, written as block YAML ----------------------------------
// Values are YAML text; maps keep their keys in insertion order; lists hold maps.
struct Node {
  std::string scalar;                               // a leaf's YAML text (when no children)
  std::vector<std::pair<std::string, Node>> map;    // a mapping's entries
  std::vector<Node> list;                           // a list of mappings
  bool is_map = false, is_list = false;

  Node& At(const std::string& key) {
    is_map = true;
    for (auto& [k, v] : map)
      if (k == key) return v;
    map.emplace_back(key, Node{});
    return map.back().second;
  }
  bool Erase(const std::string& key) {
    for (auto it = map.begin(); it != map.end(); ++it)
      if (it->first == key) {
        map.erase(it);
        return true;
      }
    return false;
  }
};

bool Has(const Node& root, const std::string& key) {
  for (const auto& [k, v] : root.map)
    if (k == key) return true;
  return false;
}

// The node at a dotted path with list indices ("terrain[0].size"), created on the way.
Node& At(Node& root, const std::string& path) {
  Node* n = &root;
  std::stringstream ss(path);
  std::string part;
  while (std::getline(ss, part, '.')) {
    const auto br = part.find('[');
    if (br == std::string::npos) {
      n = &n->At(part);
      continue;
    }
    n = &n->At(part.substr(0, br));
    const std::size_t idx = std::stoul(part.substr(br + 1));
    n->is_list = true;
    while (n->list.size() <= idx) n->list.emplace_back();
    n = &n->list[idx];
  }
  return *n;
}

void Write(const Node& n, int indent, std::string* out) {
  const std::string pad(indent, ' ');
  for (const auto& [k, v] : n.map) {
    if (v.is_list) {
      *out += pad + k + ":\n";
      for (const Node& item : v.list) {
        std::string body;
        Write(item, indent + 4, &body);
        if (body.empty()) {
          *out += pad + "  - {}\n";
          continue;
        }
        body.replace(indent, 2, "- ");   // "    key" -> "  - key" on the first line
        *out += body;
      }
    } else if (v.is_map) {
      if (v.map.empty()) {
        *out += pad + k + ": {}\n";
        continue;
      }
      *out += pad + k + ":\n";
      Write(v, indent + 2, out);
    } else {
      *out += pad + k + ": " + v.scalar + "\n";
    }
  }
}

std::string Text(const Node& root) {
  std::string out;
  Write(root, 0, &out);
  return out.empty() ? "{}\n" : out;
}

std::string Num(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

std::string List(const std::vector<double>& v) {
  std::string s = "[";
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + Num(v[i]);
  return s + "]";
}

// ---- The generator -------------------------------------------------------------------------
enum class Expect { kRuns, kRejected, kEither };

struct Case {
  std::string kind;        // for the report
  std::string text;        // the file's bytes
  Expect expect = Expect::kRuns;
  std::string key;         // rejected: the key the message must name ("" = any, e.g. bad YAML)
  // A valid file with terrain may still be refused at start, naming `terrain`, when the start
  // pose stands on a terrain edge or terrain rises into the body (docs/scenarios.md `terrain`).
  bool may_refuse_terrain = false;
};

class Generator {
 public:
  explicit Generator(std::uint64_t seed) : rng_(seed) {}

  Case Next(int index) {
    // The four lists at their limits once each (heavy to set up: random draws would make the
    // test's time depend on the seed), then random cases.
    if (index < 4) return AtTheLimit(index);
    const double r = Uniform(0, 1);
    if (r < 0.30) return Valid(index);
    if (r < 0.72) return BadValue(index);
    if (r < 0.80) return UnknownKey(index);
    if (r < 0.86) return MissingKey(index);
    if (r < 0.93) return Structural(index);
    return Mutated(index);
  }

 private:
  double Uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  long Int(long a, long b) { return std::uniform_int_distribution<long>(a, b)(rng_); }
  bool Coin(double p = 0.5) { return Uniform(0, 1) < p; }
  template <class T>
  const T& Pick(const std::vector<T>& v) { return v[Int(0, static_cast<long>(v.size()) - 1)]; }

  // A value inside [lo, hi] (the open end excluded), often at a bound.
  double Inside(double lo, double hi, Bound lower) {
    const double r = extremes_ ? Uniform(0, 0.3) : Uniform(0, 1);
    if (r < 0.15) return hi;
    if (r < 0.30) return lower == Bound::kClosed ? lo : (lo == 0 ? 1e-300 : std::nextafter(lo, hi));
    if (r < 0.45 && lo < 0 && hi > 0) return 0.0;
    // Log-uniform over wide positive ranges, uniform otherwise.
    if (lo >= 0 && hi / std::max(lo, 1e-9) > 1e3) {
      const double a = std::log(std::max(lo, 1e-6)), b = std::log(hi);
      return std::clamp(std::exp(Uniform(a, b)), lower == Bound::kOpen ? std::nextafter(lo, hi) : lo, hi);
    }
    return Uniform(lo, hi);
  }
  // A number outside [lo, hi] (or exactly an excluded lower end).
  double Outside(double lo, double hi, Bound lower) {
    const double r = Uniform(0, 1);
    if (r < 0.2 && lower == Bound::kOpen) return lo;
    if (r < 0.4) return hi + std::max(std::abs(hi), 1.0) * 1e-9;
    if (r < 0.55) return lo - std::max(std::abs(lo), 1.0) * Uniform(1e-6, 10);
    if (r < 0.7) return Coin() ? 1e300 : -1e300;
    if (r < 0.85) return hi + std::max(std::abs(hi), 1.0) * Uniform(1e-3, 1e6);
    return Coin() ? 1e308 : -1e308;
  }

  // Junk that is not a number, for a number key: every one must be rejected.
  std::string NotANumber() {
    static const std::vector<std::string> junk = {
        "abc", "\"1\"", "'0.5'", "!!str 1", "!foo 1", ".nan", ".inf", "-.inf", ".NaN", "nan", "inf",
        "1e400", "-1e400", "0x10", "1.2.3", "--1", "1e", "true", "[1]", "{a: 1}", "[]", "{}", "~", "null",
        "1 2", "\"\"", "1_000", "0o17", "+-1", ".", "-x"};
    return Pick(junk);
  }
  std::string NotAnInt() {
    static const std::vector<std::string> junk = {"1.5", "1e3", "0x10", "2147483648", "99999999999999999999",
                                                  "abc", "\"3\"", "!!int 3", ".inf", "[1]", "{}", "true",
                                                  "1.0", "-2147483649", "~"};
    return Pick(junk);
  }
  std::string NotABool() {
    static const std::vector<std::string> junk = {"maybe", "1", "0", "yes", "no", "on", "off", "\"true\"",
                                                  "!!str true", "[true]", "{}", "~", "2"};
    return Pick(junk);
  }
  std::string NotAWord(const std::vector<const char*>& words) {
    const std::vector<std::string> junk = {"nope", std::string(words[0]) + "x", "\"\"", "1", "[a]", "{}", "~",
                                           "true", "!foo " + std::string(words[0]), "A B"};
    std::string upper = words[0];
    for (char& c : upper) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (Coin(0.2)) return upper;
    return Pick(junk);
  }

  // A short valid scenario with a random subset of the keys.
  Node Base(int index, double* duration) {
    Node root;
    if (Coin(0.7)) At(root, "name").scalar = Coin(0.1) ? "\"f\u00fcz_" + std::to_string(index) + "\"" : "fuzz_" + std::to_string(index);
    if (Coin(0.2)) At(root, "robot").scalar = Coin() ? "alphred2" : "alphred2_heavy_feet";
    *duration = Coin(0.1) ? 0.001 : Uniform(0.001, kMaxSimS);
    At(root, "duration_s").scalar = Num(*duration);
    for (const IntKey& k : kInts) {
      if (std::string(k.path).find('.') == std::string::npos && Coin(0.4))
        At(root, k.path).scalar = std::to_string(Coin(0.3) ? (Coin() ? k.lo : k.hi) : Int(k.lo, k.hi));
    }
    for (const WordKey& k : kWords)
      if (Coin(0.4)) At(root, k.path).scalar = Pick(k.words);
    for (const NumberKey& k : kNumbers) {
      const std::string p = k.path;
      if (p.rfind("camera.", 0) == 0) continue;   // below, with the camera block
      if (Coin(0.15)) At(root, p).scalar = Num(Inside(k.lo, k.hi, k.lower));
    }
    for (const VectorKey& k : kVectors) {
      if (std::string(k.path).rfind("camera.", 0) == 0 || !Coin(0.1)) continue;
      std::vector<double> v;
      for (int j = 0; j < k.n; ++j) v.push_back(Inside(k.lo, k.hi, Bound::kClosed));
      At(root, k.path).scalar = List(v);
    }
    for (const char* b : kBools)
      if (std::string(b).rfind("camera.", 0) != 0 && Coin(0.15)) At(root, b).scalar = Coin() ? "true" : "false";
    if (Coin(0.15)) At(root, "mpc.horizon").scalar = std::to_string(Int(1, 20));
    if (Coin(0.1)) {
      const double lo = Uniform(0, 10), hi = Uniform(lo, 10);
      At(root, "sensors.contact_false_pulse_start_s").scalar = List({lo, hi});
    }
    if (Coin(0.08)) Camera(root);
    // A trajectory planner needs a locomotion controller (the simulation's own check).
    if (Has(root, "planner") && At(root, "planner").scalar != "straight_line" &&
        (!Has(root, "controller") || At(root, "controller").scalar == "stand"))
      At(root, "controller").scalar = Coin() ? "mpc" : "pd";
    // The stand gait ignores its times; any number is fine then.
    Terrain(root);
    Commands(root, *duration);
    Disturbances(root, *duration);
    return root;
  }

  void Camera(Node& root) {
    Node& c = At(root, "camera");
    c.is_map = true;
    // Small images at moderate rates keep the ray casts inside CI time; the extremes still come.
    if (Coin(0.5)) At(root, "camera.width_px").scalar = std::to_string(Coin(0.1) ? 320 : Int(1, 40));
    if (Coin(0.5)) At(root, "camera.height_px").scalar = std::to_string(Coin(0.1) ? 180 : Int(1, 30));
    if (Coin(0.5)) At(root, "camera.rate_hz").scalar = Num(Coin(0.1) ? 1000.0 : Uniform(1, 60));
    for (const NumberKey& k : kNumbers) {
      const std::string p = k.path;
      if (p.rfind("camera.", 0) == 0 && p != "camera.rate_hz" && Coin(0.3)) At(root, p).scalar = Num(Inside(k.lo, k.hi, k.lower));
    }
    if (Coin(0.3)) {
      const double lo = Uniform(0, 50), hi = Uniform(lo + 1e-3, 100);
      At(root, "camera.min_depth_m").scalar = Num(lo);
      At(root, "camera.max_depth_m").scalar = Num(hi);
    }
    if (Coin(0.3)) At(root, "camera.pos_B_m").scalar = List({Uniform(-2, 2), Uniform(-2, 2), Uniform(-2, 2)});
    if (Coin(0.3)) At(root, "camera.enabled").scalar = Coin() ? "true" : "false";
    if (Coin(0.3)) At(root, "camera.noise").scalar = Coin() ? "true" : "false";
  }

  void Terrain(Node& root) {
    const int n = Coin(0.6) ? 0 : static_cast<int>(Int(1, 4));
    for (int i = 0; i < n; ++i) {
      const std::string p = "terrain[" + std::to_string(i) + "].";
      switch (Int(0, 3)) {
        case 0:
          At(root, p + "type").scalar = "box";
          At(root, p + "pos").scalar = List({Inside(-100, 100, Bound::kClosed), Inside(-100, 100, Bound::kClosed),
                                             Inside(-100, 100, Bound::kClosed)});
          At(root, p + "size").scalar = List({Inside(0, 50, Bound::kOpen), Inside(0, 50, Bound::kOpen),
                                              Inside(0, 50, Bound::kOpen)});
          break;
        case 1:
          At(root, p + "type").scalar = "step";
          At(root, p + "x").scalar = Num(Inside(-100, 100, Bound::kClosed));
          At(root, p + "height").scalar = Num(Inside(0, 5, Bound::kOpen));
          break;
        case 2:
          At(root, p + "type").scalar = "slope";
          At(root, p + "x").scalar = Num(Inside(-100, 100, Bound::kClosed));
          At(root, p + "angle_deg").scalar = Num(Uniform(0, 1) < 0.2 ? std::nextafter(90.0, 0.0) : Uniform(1e-3, 89.9));
          if (Coin()) At(root, p + "length_m").scalar = Num(Inside(0, 100, Bound::kOpen));
          if (Coin()) At(root, p + "top_m").scalar = Num(Inside(0, 5, Bound::kClosed));
          break;
        default: {
          At(root, p + "type").scalar = "random_blocks";
          // At most ~400 blocks (the limit is 10 000; its edge is a case of its own).
          const double size = Uniform(0.05, 2.0);
          const double x0 = Uniform(-100, 95), y0 = Uniform(-100, 95);
          const double w = std::min(Uniform(0.01, 20 * 2 * size), 100 - x0), h = std::min(Uniform(0.01, 20 * 2 * size), 100 - y0);
          At(root, p + "min").scalar = List({x0, y0});
          At(root, p + "max").scalar = List({x0 + w, y0 + h});
          At(root, p + "size").scalar = Num(size);
          const double lo = Inside(0, 5, Bound::kOpen);
          At(root, p + "height").scalar = List({lo, Uniform(lo, 5)});
          if (Coin()) At(root, p + "seed").scalar = std::to_string(Int(0, 2147483647));
        }
      }
    }
  }

  // Strictly increasing times from 0, the last one possibly at the end (allowed).
  void Commands(Node& root, double duration) {
    const int n = Coin(0.4) ? 0 : static_cast<int>(Int(1, 5));
    double t = 0;
    for (int i = 0; i < n; ++i) {
      const std::string p = "commands[" + std::to_string(i) + "].";
      At(root, p + "t").scalar = Num(t);
      if (Coin(0.6)) At(root, p + "vx").scalar = Num(Inside(-10, 10, Bound::kClosed));
      if (Coin(0.4)) At(root, p + "vy").scalar = Num(Inside(-10, 10, Bound::kClosed));
      if (Coin(0.4)) At(root, p + "yaw_rate").scalar = Num(Inside(-10, 10, Bound::kClosed));
      const double next = i + 2 == n && Coin(0.3) ? duration : t + (duration - t) * Uniform(0.05, 0.6);
      if (!(next > t)) break;
      t = next;
    }
  }

  void Disturbances(Node& root, double duration) {
    const int n = Coin(0.6) ? 0 : static_cast<int>(Int(1, 3));
    for (int i = 0; i < n; ++i) {
      const std::string p = "disturbances[" + std::to_string(i) + "].";
      At(root, p + "t").scalar = Num(Coin(0.2) ? (Coin() ? 0.0 : duration) : Uniform(0, duration));
      if (Coin()) {
        At(root, p + "type").scalar = "impulse";
        At(root, p + "delta_v").scalar = List({Inside(-20, 20, Bound::kClosed), Inside(-20, 20, Bound::kClosed),
                                               Inside(-20, 20, Bound::kClosed)});
      } else {
        At(root, p + "type").scalar = "push";
        At(root, p + "force").scalar = List({Inside(-5000, 5000, Bound::kClosed), Inside(-5000, 5000, Bound::kClosed),
                                             Inside(-5000, 5000, Bound::kClosed)});
        At(root, p + "duration_s").scalar = Num(Inside(0, 3600, Bound::kOpen));
      }
    }
  }

  Case Valid(int index) {
    double d;
    const double r = Uniform(0, 1);
    // Every value at a bound of its range: the physics at the limits the loader lets through.
    extremes_ = r > 0.8;
    Node root = Base(index, &d);
    extremes_ = false;
    Case c{r > 0.8 ? "valid: extremes" : "valid", "", Expect::kRuns, ""};
    if (r < 0.03) {
      c.kind = "valid: empty mapping";
      root = Node{};
      At(root, "duration_s").scalar = Num(d);
    }
    c.may_refuse_terrain = Has(root, "terrain");
    c.text = Text(root);
    return c;
  }

  // A valid file with one list at its documented limit.
  Case AtTheLimit(int which) {
    double d;
    Node root = Base(which, &d);
    Case c{"", "", Expect::kRuns, ""};
    {
      if (which == 0) {
        c.kind = "valid: 1000 terrain items";
        Node& t = At(root, "terrain");
        t = Node{};
        for (int i = 0; i < 1000; ++i) {
          const std::string p = "terrain[" + std::to_string(i) + "].";
          At(root, p + "type").scalar = "box";
          At(root, p + "pos").scalar = List({Uniform(5, 100), Uniform(-100, 100), 0.05});
          At(root, p + "size").scalar = List({0.1, 0.1, 0.1});
        }
      } else if (which == 1) {
        c.kind = "valid: 10000 disturbances";
        Node& t = At(root, "disturbances");
        t = Node{};
        for (int i = 0; i < 10000; ++i) {
          const std::string p = "disturbances[" + std::to_string(i) + "].";
          At(root, p + "t").scalar = Num(d * i / 10000.0);
          At(root, p + "type").scalar = "impulse";
          At(root, p + "delta_v").scalar = "[0, 0, 0.0001]";
        }
      } else if (which == 2) {
        // 100 000 entries would be ~4 MB, over the file limit with the default spelling; the
        // count limit itself is checked without a run (Structural).
        c.kind = "valid: 20000 commands";
        Node& t = At(root, "commands");
        t = Node{};
        for (int i = 0; i < 20000; ++i) {
          const std::string p = "commands[" + std::to_string(i) + "].";
          At(root, p + "t").scalar = Num(d * i / 20000.0);
          At(root, p + "vx").scalar = Num(0.1 * (i % 3));
        }
      } else {
        c.kind = "valid: random_blocks at 10000 blocks";
        At(root, "terrain") = Node{};
        // A 100 x 100 grid of pitch 2 size: (max - min) / (2 size) = 99. Each step costs
        // ~10 ms of collision checks here: a short run.
        At(root, "duration_s").scalar = "0.02";
        root.Erase("commands");
        root.Erase("disturbances");
        At(root, "terrain[0].type").scalar = "random_blocks";
        At(root, "terrain[0].min").scalar = "[2, -10]";
        At(root, "terrain[0].max").scalar = List({2 + 99 * 0.2, -10 + 99 * 0.2});
        At(root, "terrain[0].size").scalar = "0.1";
        At(root, "terrain[0].height").scalar = "[0.01, 0.02]";
      }
    }
    c.may_refuse_terrain = Has(root, "terrain");
    c.text = Text(root);
    return c;
  }

  // One key given a bad value in an otherwise valid file.
  Case BadValue(int index) {
    double d;
    Node root = Base(index, &d);
    Case c{"bad value", "", Expect::kRejected, ""};
    const double r = Uniform(0, 1);
    if (r < 0.35) {
      const NumberKey& k = kNumbers[Int(0, std::size(kNumbers) - 1)];
      c.key = k.path;
      At(root, k.path).scalar = Coin(0.5) ? Num(Outside(k.lo, k.hi, k.lower)) : NotANumber();
      // The stand gait does not judge its times (documented): make sure it is a moving gait.
      if (c.key.rfind("gait.", 0) == 0) At(root, "gait.name").scalar = "trot";
    } else if (r < 0.45) {
      const VectorKey& k = kVectors[Int(0, std::size(kVectors) - 1)];
      c.key = k.path;
      std::vector<double> v;
      for (int j = 0; j < k.n; ++j) v.push_back(Inside(k.lo, k.hi, Bound::kClosed));
      const double s = Uniform(0, 1);
      if (s < 0.4) {
        v[Int(0, k.n - 1)] = Outside(k.lo, k.hi, Bound::kClosed);
        At(root, k.path).scalar = List(v);
      } else if (s < 0.7) {   // a list of the wrong length
        v.resize(Coin() ? k.n + 1 : k.n - 1);
        At(root, k.path).scalar = List(v);
      } else {
        At(root, k.path).scalar = Coin() ? NotANumber() : "[1, abc" + std::string(k.n > 2 ? ", 2]" : "]");
      }
    } else if (r < 0.55) {
      const IntKey& k = kInts[Int(0, std::size(kInts) - 1)];
      c.key = k.path;
      At(root, k.path).scalar = Coin() ? NotAnInt() : std::to_string(Coin() ? k.lo - Int(1, 1000) : k.hi + Int(1, 1000));
    } else if (r < 0.65) {
      const WordKey& k = kWords[Int(0, std::size(kWords) - 1)];
      c.key = k.path;
      At(root, k.path).scalar = NotAWord(k.words);
    } else if (r < 0.70) {
      const char* k = kBools[Int(0, std::size(kBools) - 1)];
      c.key = k;
      At(root, k).scalar = NotABool();
    } else if (r < 0.76) {
      c.key = "duration_s";
      static const std::vector<std::string> bad = {"0", "-1", "1e-9", "0.0009", "3600.5", "7200", "1e300", ".inf", ".nan", "abc", "\"1\"", "0x10", "~", "[1]"};
      At(root, "duration_s").scalar = Pick(bad);
    } else if (r < 0.82) {
      c.key = "name";
      static const std::vector<std::string> bad = {"\"\"", "../x", "a/b", "\".\"", "\"..\"", "\"a\\\\b\"", "\"a\\u0001b\"", std::string(129, 'n'), "[a]", "{}", "\"\\t\""};
      At(root, "name").scalar = Pick(bad);
    } else if (r < 0.86) {
      c.key = "robot";
      static const std::vector<std::string> bad = {"\"\"", "nonexistent_robot", "./nowhere/robot", "/nonexistent/robot", "[a]", "{}"};
      At(root, "robot").scalar = Pick(bad);
    } else if (r < 0.92) {
      TerrainBad(root, &c);
    } else if (r < 0.96) {
      CommandBad(root, d, &c);
    } else {
      DisturbanceBad(root, d, &c);
    }
    c.text = Text(root);
    return c;
  }

  void TerrainBad(Node& root, Case* c) {
    At(root, "terrain") = Node{};
    const std::string p = "terrain[0].";
    switch (Int(0, 7)) {
      case 0:
        At(root, p + "type").scalar = "box";
        At(root, p + "pos").scalar = List({Outside(-100, 100, Bound::kClosed), 0, 0});
        At(root, p + "size").scalar = "[1, 1, 1]";
        c->key = p + "pos";
        break;
      case 1:
        At(root, p + "type").scalar = "box";
        At(root, p + "pos").scalar = "[3, 0, 0]";
        At(root, p + "size").scalar = List({1, Coin() ? -1.0 : Outside(0, 50, Bound::kOpen), 1});
        c->key = p + "size";
        break;
      case 2:
        At(root, p + "type").scalar = "step";
        At(root, p + "x").scalar = "2";
        At(root, p + "height").scalar = Num(Outside(0, 5, Bound::kOpen));
        c->key = p + "height";
        break;
      case 3:
        At(root, p + "type").scalar = "slope";
        At(root, p + "x").scalar = "2";
        At(root, p + "angle_deg").scalar = Num(Coin() ? Uniform(90, 1e6) : -Uniform(0, 90));
        c->key = p + "angle_deg";
        break;
      case 4:
        At(root, p + "type").scalar = "slope";
        At(root, p + "x").scalar = "2";
        At(root, p + "angle_deg").scalar = "10";
        At(root, p + "top_m").scalar = Num(Outside(0, 5, Bound::kClosed));
        c->key = p + "top_m";
        break;
      case 5: {
        At(root, p + "type").scalar = "random_blocks";
        At(root, p + "min").scalar = "[-100, -100]";
        At(root, p + "max").scalar = "[100, 100]";
        At(root, p + "size").scalar = Num(Uniform(1e-6, 0.9));   // > 10 000 blocks
        At(root, p + "height").scalar = "[0.01, 0.02]";
        c->key = p + "size";
        break;
      }
      case 6:
        At(root, p + "type").scalar = "random_blocks";
        At(root, p + "min").scalar = "[1, 1]";
        At(root, p + "max").scalar = Coin() ? "[0.5, 2]" : "[2, 1]";
        At(root, p + "size").scalar = "0.2";
        At(root, p + "height").scalar = "[0.01, 0.02]";
        c->key = p + "max";
        break;
      default:
        At(root, p + "type").scalar = Coin() ? "wall" : "[box]";
        c->key = p + "type";
    }
  }

  void CommandBad(Node& root, double d, Case* c) {
    At(root, "commands") = Node{};
    At(root, "commands[0].t").scalar = "0";
    switch (Int(0, 4)) {
      case 0:
        At(root, "commands[0].t").scalar = Num(Uniform(1e-6, d));
        c->key = "commands[0].t";
        break;
      case 1:
        At(root, "commands[1].t").scalar = Num(d * 0.5);
        At(root, "commands[2].t").scalar = Num(Coin() ? d * 0.5 : d * 0.25);
        c->key = "commands[2].t";
        break;
      case 2:
        At(root, "commands[1].t").scalar = Num(d + Uniform(1e-6, 10));
        c->key = "commands[1].t";
        break;
      case 3:
        At(root, "commands[0].vx").scalar = Num(Outside(-10, 10, Bound::kClosed));
        c->key = "commands[0].vx";
        break;
      default:
        At(root, "commands[0].yaw_rate").scalar = NotANumber();
        c->key = "commands[0].yaw_rate";
    }
  }

  void DisturbanceBad(Node& root, double d, Case* c) {
    At(root, "disturbances") = Node{};
    const std::string p = "disturbances[0].";
    if (Coin()) {
      At(root, p + "t").scalar = Num(Coin() ? -Uniform(1e-6, 1) : d + Uniform(1e-6, 10));
      At(root, p + "type").scalar = "impulse";
      At(root, p + "delta_v").scalar = "[0, 0.1, 0]";
      c->key = p + "t";
    } else if (Coin()) {
      At(root, p + "t").scalar = "0";
      At(root, p + "type").scalar = "impulse";
      At(root, p + "delta_v").scalar = List({0, Outside(-20, 20, Bound::kClosed), 0});
      c->key = p + "delta_v";
    } else {
      At(root, p + "t").scalar = "0";
      At(root, p + "type").scalar = "push";
      At(root, p + "force").scalar = "[10, 0, 0]";
      At(root, p + "duration_s").scalar = Num(Coin() ? 0.0 : Outside(0, 3600, Bound::kOpen));
      c->key = p + "duration_s";
    }
  }

  Case UnknownKey(int index) {
    double d;
    Node root = Base(index, &d);
    Case c{"unknown key", "", Expect::kRejected, ""};
    static const std::vector<std::string> paths = {
        "durration_s", "Duration_s", "mpc.horizn", "ground.frction", "gait.period_s", "sensors.foo",
        "camera.bar", "planning.x", "pd.y", "mpc.weights.z", "controler", "x_y_z"};
    const double r = Uniform(0, 1);
    if (r < 0.7) {
      c.key = Pick(paths);
      At(root, c.key).scalar = Coin() ? "1" : "abc";
    } else if (r < 0.85) {
      At(root, "commands") = Node{};
      At(root, "commands[0].t").scalar = "0";
      At(root, "commands[0].vz").scalar = "1";
      c.key = "commands[0].vz";
    } else {
      At(root, "terrain") = Node{};
      At(root, "terrain[0].type").scalar = "box";
      At(root, "terrain[0].pos").scalar = "[3, 0, 0]";
      At(root, "terrain[0].sise").scalar = "[1, 1, 1]";
      c.key = "terrain[0].sise";
    }
    c.text = Text(root);
    return c;
  }

  Case MissingKey(int index) {
    double d;
    Node root = Base(index, &d);
    Case c{"missing key", "", Expect::kRejected, ""};
    At(root, "terrain") = Node{};
    At(root, "disturbances") = Node{};
    switch (Int(0, 5)) {
      case 0:
        At(root, "terrain[0].pos").scalar = "[3, 0, 0]";
        c.key = "terrain[0].type";
        break;
      case 1:
        At(root, "terrain[0].type").scalar = "box";
        At(root, "terrain[0].size").scalar = "[1, 1, 1]";
        c.key = "terrain[0].pos";
        break;
      case 2:
        At(root, "terrain[0].type").scalar = "slope";
        At(root, "terrain[0].x").scalar = "1";
        c.key = "terrain[0].angle_deg";
        break;
      case 3:
        At(root, "commands") = Node{};
        At(root, "commands[0].vx").scalar = "0.1";
        c.key = "commands[0].t";
        break;
      case 4:
        At(root, "disturbances[0].type").scalar = "push";
        At(root, "disturbances[0].t").scalar = "0";
        At(root, "disturbances[0].force").scalar = "[1, 0, 0]";
        c.key = "disturbances[0].duration_s";
        break;
      default:
        At(root, "disturbances[0].t").scalar = "0";
        At(root, "disturbances[0].delta_v").scalar = "[1, 0, 0]";
        c.key = "disturbances[0].type";
    }
    if (At(root, "terrain").list.empty()) root.Erase("terrain");
    if (At(root, "disturbances").list.empty()) root.Erase("disturbances");
    c.text = Text(root);
    return c;
  }

  Case Structural(int index) {
    double d;
    Node root = Base(index, &d);
    for (const char* k : {"seed", "terrain", "name"}) root.Erase(k);   // appended below
    const std::string base = Text(root);
    Case c{"structural", base, Expect::kRejected, ""};
    switch (Int(0, 12)) {
      case 0: c.kind = "duplicate key"; c.text = base + "duration_s: 0.1\n"; c.key = "duration_s"; break;
      case 1: c.kind = "no value"; c.text = base + "seed:\n"; c.key = "seed"; break;
      case 2: c.kind = "list as key"; c.text = base + "? [a]\n: 1\n"; break;
      case 3: c.kind = "map as key"; c.text = base + "? {a: 1}\n: 1\n"; break;
      case 4: c.kind = "second document"; c.text = base + "---\nduration_s: 1\n"; break;
      case 5: c.kind = "top-level list"; c.text = "- duration_s: 1\n"; break;
      case 6: c.kind = "top-level scalar"; c.text = Coin() ? "42\n" : "hello\n"; break;
      case 7: c.kind = "empty file"; c.text = Coin() ? "" : "# only a comment\n"; c.expect = Expect::kEither; break;
      case 8: c.kind = "non-map list entry"; c.text = base + "terrain: [box]\n"; c.key = "terrain[0]"; break;
      case 9: {
        c.kind = "1001 terrain items";
        std::string t = "terrain:\n";
        for (int i = 0; i < 1001; ++i) t += "  - {type: step, x: " + std::to_string(50 + i % 40) + ", height: 0.01}\n";
        c.text = "duration_s: 0.01\n" + t;
        c.key = "terrain";
        break;
      }
      case 10: {
        c.kind = "10001 disturbances";
        std::string t = "disturbances:\n";
        for (int i = 0; i < 10001; ++i) t += "  - {t: 0, type: impulse, delta_v: [0, 0, 0]}\n";
        c.text = "duration_s: 0.01\n" + t;
        c.key = "disturbances";
        break;
      }
      case 11: c.kind = "deep nesting"; c.text = base + "x: " + std::string(2000, '[') + std::string(2000, ']') + "\n"; break;
      default: c.kind = "non-UTF-8 bytes"; c.text = base + "name: \"a\xff\xfe b\"\n"; break;
    }
    return c;
  }

  // Bytes of a valid file mutated: whatever it becomes, it loads or is rejected.
  Case Mutated(int index) {
    double d;
    std::string t = Text(Base(index, &d));
    Case c{"mutated bytes", "", Expect::kEither, ""};
    static const std::string junk = ":[]{},-#&*!|>'\"%@`\t\n ?0.e-";
    const int n = static_cast<int>(Int(1, 4));
    for (int j = 0; j < n && !t.empty(); ++j) {
      const std::size_t at = static_cast<std::size_t>(Int(0, static_cast<long>(t.size()) - 1));
      switch (Int(0, 3)) {
        case 0: t.erase(at, 1); break;
        case 1: t.insert(at, 1, junk[Int(0, static_cast<long>(junk.size()) - 1)]); break;
        case 2: t[at] = junk[Int(0, static_cast<long>(junk.size()) - 1)]; break;
        default: t.resize(at); break;
      }
    }
    c.text = t;
    return c;
  }

  std::mt19937_64 rng_;
  bool extremes_ = false;   // Inside() gives only its bounds
};

// ---- Running one case ----------------------------------------------------------------------
struct Running {
  int index = 0;
  pid_t pid = -1;
  std::chrono::steady_clock::time_point start;
  fs::path dir;
};

pid_t Spawn(const fs::path& dir, const fs::path& cwd) {
  const std::string bin = ALPHRED_BINARY, file = (dir / "scenario.yaml").string(), out = (dir / "out").string();
  const std::string so = (dir / "stdout").string(), se = (dir / "stderr").string();
  const pid_t pid = fork();
  if (pid != 0) return pid;
  const rlimit cap{kMemoryCapBytes, kMemoryCapBytes};
  const int in = open("/dev/null", O_RDONLY);
  const int o = open(so.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int e = open(se.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (setrlimit(RLIMIT_AS, &cap) != 0 || in < 0 || o < 0 || e < 0 || dup2(in, 0) < 0 || dup2(o, 1) < 0 ||
      dup2(e, 2) < 0 || chdir(cwd.c_str()) != 0)
    _exit(127);
  execl(bin.c_str(), bin.c_str(), "run", file.c_str(), "--out", out.c_str(), static_cast<char*>(nullptr));
  _exit(127);
}

std::string Slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// "" when the case ended as it must; otherwise what went wrong.
std::string Judge(const Case& c, const fs::path& dir, int status, bool hung) {
  if (hung) return "still running after " + std::to_string(kWallBoundS) + " s (killed)";
  if (WIFSIGNALED(status)) return "killed by signal " + std::to_string(WTERMSIG(status));
  if (!WIFEXITED(status)) return "did not exit";
  const int code = WEXITSTATUS(status);
  const std::string err = Slurp(dir / "stderr");
  const fs::path out = dir / "out";
  const std::string file = (dir / "scenario.yaml").string();
  if (code == 2) {
    const std::string prefix = "alphred run: " + file + ": ";
    // A mode this build has no ModeBehavior for is refused at start, naming the key (the mode
    // machine, runtime/stack.cc; the set grows as the modes land).
    const bool unbuilt_mode = err.rfind(prefix + "mode: mode '", 0) == 0 &&
                              err.find("' is not available in this build") != std::string::npos;
    if (c.expect == Expect::kRuns && !unbuilt_mode && !(c.may_refuse_terrain && err.rfind(prefix + "terrain: ", 0) == 0))
      return "rejected a valid file: " + err;
    if (err.empty() || err.back() != '\n' || err.find('\n') != err.size() - 1) return "not one line on stderr: " + err;
    if (err.rfind(prefix, 0) != 0) return "the message does not name the file: " + err;
    if (!c.key.empty() && err.compare(prefix.size(), c.key.size() + 2, c.key + ": ") != 0)
      return "the message does not name the key '" + c.key + "': " + err;
    std::error_code ec;
    if (fs::exists(out, ec) && !fs::is_empty(out, ec)) return "rejected, but wrote into the output folder";
    return "";
  }
  if (code != 0 && code != 1) return "exit status " + std::to_string(code) + ": " + err;
  if (c.expect == Expect::kRejected) return "accepted a file with a bad '" + c.key + "' (exit " + std::to_string(code) + ")";
  // A run: a parsed summary, a log of finite numbers, no temporaries.
  if (!fs::exists(out / "summary.json")) return "exit " + std::to_string(code) + " without summary.json: " + err;
  nlohmann::json s;
  try {
    s = nlohmann::json::parse(Slurp(out / "summary.json"));
  } catch (const std::exception& e) {
    return std::string("summary.json does not parse: ") + e.what();
  }
  if (!s.contains("simulation_failed") || !s["simulation_failed"].is_boolean() || !s.contains("fell"))
    return "summary.json lacks simulation_failed / fell";
  if (code == 1 && !s["fell"].get<bool>() && !s["simulation_failed"].get<bool>())
    return "exit 1 while the summary says neither fell nor simulation_failed: " + err;
  if (code == 1 && err.empty() && Slurp(dir / "stdout").find("FELL") == std::string::npos &&
      Slurp(dir / "stdout").find("FAILED") == std::string::npos)
    return "exit 1 without a reason";
  std::ifstream log(out / "log.csv");
  std::string line;
  if (!std::getline(log, line)) return "log.csv missing or empty";
  int rows = 0;
  while (std::getline(log, line)) {
    ++rows;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      const double v = std::strtod(cell.c_str(), &end);
      if (end == cell.c_str() || !std::isfinite(v)) {
        if (!s["simulation_failed"].get<bool>()) return "log.csv holds '" + cell + "' in row " + std::to_string(rows);
      }
    }
  }
  if (rows == 0) return "log.csv has no rows";
  for (const auto& e : fs::directory_iterator(out))
    if (e.path().extension() == ".tmp") return "left " + e.path().filename().string();
  return "";
}

std::uint64_t EnvU64(const char* name, std::uint64_t fallback) {
  const char* v = std::getenv(name);
  return v && *v ? std::strtoull(v, nullptr, 10) : fallback;
}

TEST(ScenarioFuzz, EveryGeneratedFileRunsToAClearEndOrIsRejectedByName) {
  const std::uint64_t seed = EnvU64("ALPHRED_FUZZ_SEED", kDefaultSeed);
  const int cases = static_cast<int>(EnvU64("ALPHRED_FUZZ_CASES", kDefaultCases));
  std::string tmpl = (fs::temp_directory_path() / "alphred_fuzz_XXXXXX").string();
  ASSERT_NE(mkdtemp(tmpl.data()), nullptr);
  const fs::path root = tmpl;
  // The robots a file names by name are found under the working directory's robots/.
  fs::create_directory_symlink(fs::path(ALPHRED_SOURCE_DIR) / "robots", root / "robots");
  std::printf("scenario fuzz: seed %llu, %d cases (ALPHRED_FUZZ_SEED, ALPHRED_FUZZ_CASES), in %s\n",
              static_cast<unsigned long long>(seed), cases, root.c_str());

  Generator gen(seed);
  std::vector<Case> all;
  for (int i = 0; i < cases; ++i) all.push_back(gen.Next(i));

  std::vector<Running> running;
  std::vector<std::string> failures;
  int next = 0, rejected = 0, ran = 0;
  std::vector<std::pair<double, int>> wall;   // (seconds, case) per case, for the report
  auto finish = [&](const Running& r, int status, bool hung) {
    const Case& c = all[r.index];
    wall.emplace_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - r.start).count(), r.index);
    const std::string problem = Judge(c, r.dir, status, hung);
    const bool was_rejected = WIFEXITED(status) && WEXITSTATUS(status) == 2;
    (was_rejected ? rejected : ran) += 1;
    if (!problem.empty()) {
      failures.push_back("case " + std::to_string(r.index) + " (" + c.kind + (c.key.empty() ? "" : ", key " + c.key) +
                         ", " + r.dir.string() + "): " + problem);
      return;
    }
    std::error_code ec;
    fs::remove_all(r.dir, ec);
  };
  while (next < cases || !running.empty()) {
    while (next < cases && static_cast<int>(running.size()) < kParallel) {
      Running r;
      r.index = next++;
      r.dir = root / ("case_" + std::to_string(r.index));
      fs::create_directories(r.dir);
      std::ofstream(r.dir / "scenario.yaml", std::ios::binary) << all[r.index].text;
      r.start = std::chrono::steady_clock::now();
      r.pid = Spawn(r.dir, root);
      ASSERT_GT(r.pid, 0) << "fork failed";
      running.push_back(r);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    for (std::size_t j = 0; j < running.size();) {
      int status = 0;
      const pid_t done = waitpid(running[j].pid, &status, WNOHANG);
      const double age = std::chrono::duration<double>(std::chrono::steady_clock::now() - running[j].start).count();
      if (done == 0 && age > kWallBoundS) {
        kill(running[j].pid, SIGKILL);
        waitpid(running[j].pid, &status, 0);
        finish(running[j], status, true);
      } else if (done == running[j].pid) {
        finish(running[j], status, false);
      } else {
        ++j;
        continue;
      }
      running.erase(running.begin() + static_cast<long>(j));
    }
  }
  std::printf("scenario fuzz: %d cases: %d ran, %d rejected, %zu failed\n", cases, ran, rejected, failures.size());
  std::sort(wall.rbegin(), wall.rend());
  for (std::size_t j = 0; j < std::min<std::size_t>(3, wall.size()); ++j)
    std::printf("  slowest: case %d (%s) %.1f s\n", wall[j].second, all[wall[j].second].kind.c_str(), wall[j].first);
  for (const std::string& f : failures) ADD_FAILURE() << f;
  EXPECT_GE(cases, 1);
  if (failures.empty()) {
    std::error_code ec;
    fs::remove_all(root, ec);
  }
}

}  // namespace
}  // namespace alphred
