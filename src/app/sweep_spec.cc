#include "app/sweep_spec.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <random>
#include <set>
#include <system_error>

#include <nlohmann/json.hpp>

#include "app/sweep_values.h"
#include "core/config_error.h"
#include "core/yaml_reader.h"

namespace alphred::app {
namespace {

namespace fs = std::filesystem;

bool NameChar(char c, bool first) {
  return c == '_' || (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (!first && c >= '0' && c <= '9');
}

// A relative base scenario: from the sweep file's folder upwards (see LoadSweepSpec).
std::string ResolveScenario(const YamlMap& top, const std::string& written) {
  const fs::path p(written);
  if (p.is_absolute()) return written;
  std::error_code ec;
  const fs::path sweep_dir = fs::absolute(top.file()).parent_path();
  for (fs::path dir = sweep_dir; !dir.empty(); dir = dir.parent_path()) {
    if (fs::is_regular_file(dir / p, ec)) return (dir / p).lexically_normal().string();
    if (dir == dir.root_path()) break;
  }
  top.Fail("scenario", "no such file '" + written + "' in " + sweep_dir.string() + " or a folder above it");
}

std::int64_t SeedValue(const YamlMap& m, const std::string& key, const YAML::Node& n) {
  long long v = -1;
  bool ok = n.IsScalar();
  if (ok) {
    try {
      v = n.as<long long>();
    } catch (const YAML::Exception&) {
      ok = false;
    }
  }
  if (!ok || v < 0 || v > kMaxSeed)
    m.Fail(key, "expected an integer seed in [0, " + std::to_string(kMaxSeed) + "], got " +
                    (n.IsScalar() ? "'" + n.Scalar() + "'" : std::string("a list or mapping")));
  return v;
}

int Count(const YamlMap& m, const std::string& key, int lo) {
  const int n = m.RequiredInt(key);
  if (n < lo || n > kMaxParameterValues)
    m.Fail(key, "expected an integer in [" + std::to_string(lo) + ", " + std::to_string(kMaxParameterValues) +
                    "], got " + std::to_string(n));
  return n;
}

// [lo, hi] with lo < hi.
std::pair<double, double> Interval(const YamlMap& m, const std::string& key) {
  const std::vector<double> v = m.DoubleList(key, 2);
  if (!(v[0] < v[1])) m.Fail(key, "expected [lo, hi] with lo < hi, got [" + NumberText(v[0]) + ", " + NumberText(v[1]) + "]");
  return {v[0], v[1]};
}

SweepParameter ReadParameter(const YamlMap& m) {
  SweepParameter p;
  const std::string key = m.RequiredString("key");
  std::string problem;
  if (!ParseKeyPath(key, &p.key, &problem)) m.Fail("key", "'" + key + "' is not a scenario key path: " + problem);
  // A misspelled key is reported as the unknown key it is before the form is worked out.
  for (const char* k : {"values", "range", "steps", "random", "draws", "seed"}) m.Has(k);
  m.Finish();
  const int kinds = m.Has("values") + m.Has("range") + m.Has("random");
  if (kinds != 1)
    m.Fail("key", "give exactly one of values: [...], range: [lo, hi] with steps: n, random: [lo, hi] with draws: n");
  const auto only_with = [&](const char* key, bool allowed, const char* form) {
    if (m.Has(key) && !allowed) m.Fail(key, std::string("only with ") + form);
  };
  only_with("steps", m.Has("range"), "range: [lo, hi]");
  only_with("draws", m.Has("random"), "random: [lo, hi]");
  only_with("seed", m.Has("random"), "random: [lo, hi] (the runs' seeds are seeds: [first, last])");
  if (m.Has("values")) {
    p.source = ValueSource::kValues;
    const YAML::Node list = m.RequiredNode("values");
    if (!list.IsSequence() || list.size() == 0) m.Fail("values", "expected a non-empty list");
    if (list.size() > static_cast<std::size_t>(kMaxParameterValues))
      m.Fail("values", "at most " + std::to_string(kMaxParameterValues) + " values, got " + std::to_string(list.size()));
    std::set<std::string> seen;
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (list[i].IsNull()) m.Fail("values[" + std::to_string(i) + "]", "no value given");
      SweepValue v = ValueFromYaml(list[i]);
      if (!seen.insert(v.label).second) m.Fail("values[" + std::to_string(i) + "]", "duplicate value " + v.label);
      p.values.push_back(std::move(v));
    }
  } else if (m.Has("range")) {
    p.source = ValueSource::kRange;
    const auto [lo, hi] = Interval(m, "range");
    const int steps = Count(m, "steps", 2);
    for (int i = 0; i < steps; ++i) {
      // Both ends exactly as written; inner points rounded for readable files.
      const double v = i == 0 ? lo : i == steps - 1 ? hi : RoundForFiles(lo + (hi - lo) * i / (steps - 1));
      p.values.push_back(ValueFromNumber(v));
    }
  } else {
    p.source = ValueSource::kRandom;
    const auto [lo, hi] = Interval(m, "random");
    const int draws = Count(m, "draws", 1);
    const YAML::Node seed_node = m.Has("seed") ? m.RequiredNode("seed") : YAML::Node(1);
    const std::int64_t seed = SeedValue(m, "seed", seed_node);
    std::set<double> seen;
    for (double v : RandomDraws(static_cast<std::uint64_t>(seed), lo, hi, draws)) {
      // Rounding to 12 digits could merge two draws; one run per value keeps the table honest.
      if (!seen.insert(v).second) m.Fail("draws", "two draws round to the same value " + NumberText(v) + "; draw fewer");
      p.values.push_back(ValueFromNumber(v));
    }
  }
  return p;
}

}  // namespace

bool ParseKeyPath(const std::string& text, KeyPath* path, std::string* problem) {
  path->text = text;
  path->segments.clear();
  std::size_t i = 0;
  const std::string hint = " (names joined by '.', list items as [i], e.g. disturbances[0].t)";
  while (i < text.size()) {
    if (text[i] == '[') {
      const std::size_t close = text.find(']', i);
      if (path->segments.empty() || close == std::string::npos || close == i + 1) {
        *problem = "bad list index at character " + std::to_string(i + 1) + hint;
        return false;
      }
      int index = 0;
      const auto [end, ec] = std::from_chars(text.data() + i + 1, text.data() + close, index);
      if (ec != std::errc() || end != text.data() + close || index < 0) {
        *problem = "bad list index '" + text.substr(i, close - i + 1) + "'" + hint;
        return false;
      }
      path->segments.push_back({"", index});
      i = close + 1;
      if (i < text.size() && text[i] != '.' && text[i] != '[') {
        *problem = "expected '.' or '[' after '" + text.substr(0, i) + "'" + hint;
        return false;
      }
      if (i < text.size() && text[i] == '.') ++i;
      if (i == text.size() && text.back() == '.') {
        *problem = "ends with '.'" + hint;
        return false;
      }
      continue;
    }
    std::size_t j = i;
    while (j < text.size() && NameChar(text[j], j == i)) ++j;
    if (j == i) {
      *problem = "expected a name at character " + std::to_string(i + 1) + hint;
      return false;
    }
    path->segments.push_back({text.substr(i, j - i), -1});
    i = j;
    if (i < text.size()) {
      if (text[i] == '.') {
        ++i;
        if (i == text.size()) {
          *problem = "ends with '.'" + hint;
          return false;
        }
      } else if (text[i] != '[') {
        *problem = "unexpected character '" + std::string(1, text[i]) + "'" + hint;
        return false;
      }
    }
  }
  if (path->segments.empty()) {
    *problem = "empty" + hint;
    return false;
  }
  return true;
}

double RoundForFiles(double v) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.12g", v);
  return std::strtod(buf, nullptr);
}

std::string NumberText(double v) {
  char buf[32];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof(buf), v);
  return ec == std::errc() ? std::string(buf, end) : std::string("nan");
}

std::vector<double> RandomDraws(std::uint64_t seed, double lo, double hi, int draws) {
  std::mt19937_64 gen(seed);
  std::vector<double> out;
  for (int i = 0; i < draws; ++i) {
    const double u = static_cast<double>(gen() >> 11) * 0x1.0p-53;
    out.push_back(RoundForFiles(lo + (hi - lo) * u));
  }
  return out;
}

SweepSpec LoadSweepSpec(const std::string& path) {
  {
    std::error_code ec;
    if (!fs::exists(path, ec)) throw ConfigError(path, "", "no such file");
    if (fs::is_directory(path, ec)) throw ConfigError(path, "", "is a folder, not a sweep file");
  }
  const YamlMap top = YamlMap::LoadFile(path);
  SweepSpec s;
  s.file = path;
  const std::string scenario = top.RequiredString("scenario");
  if (scenario.empty()) top.Fail("scenario", "must not be empty");

  if (top.Has("seeds")) {
    const YAML::Node seeds = top.RequiredNode("seeds");
    if (!seeds.IsSequence() || seeds.size() != 2) top.Fail("seeds", "expected [first, last], an inclusive range of seeds");
    s.seed_lo = SeedValue(top, "seeds", seeds[0]);
    s.seed_hi = SeedValue(top, "seeds", seeds[1]);
    if (s.seed_hi < s.seed_lo)
      top.Fail("seeds", "last seed " + std::to_string(s.seed_hi) + " is before the first " + std::to_string(s.seed_lo));
    s.seeds_given = true;
  }

  const std::vector<YamlMap> vary = top.MapList("vary");
  if (vary.size() > static_cast<std::size_t>(kMaxParameters))
    top.Fail("vary", "at most " + std::to_string(kMaxParameters) + " parameters, got " + std::to_string(vary.size()));
  std::set<std::string> keys;
  for (std::size_t i = 0; i < vary.size(); ++i) {
    SweepParameter p = ReadParameter(vary[i]);
    p.origin = "vary[" + std::to_string(i) + "]";
    const std::string& k = p.key.text;
    if (k == "seed") vary[i].Fail("key", "the scenario's seed is set by seeds: [first, last], not varied");
    if (p.key.segments[0].name == "robot") vary[i].Fail("key", "a sweep drives the base scenario's robot; vary its parameters instead");
    if (!keys.insert(k).second) vary[i].Fail("key", "'" + k + "' is varied twice");
    s.parameters.push_back(std::move(p));
  }

  if (top.Has("seed_keys")) {
    const YAML::Node list = top.RequiredNode("seed_keys");
    if (!list.IsSequence()) top.Fail("seed_keys", "expected a list of scenario key paths");
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string item = "seed_keys[" + std::to_string(i) + "]";
      if (!list[i].IsScalar()) top.Fail(item, "expected a scenario key path");
      KeyPath kp;
      std::string problem;
      if (!ParseKeyPath(list[i].Scalar(), &kp, &problem)) top.Fail(item, "'" + list[i].Scalar() + "' is not a scenario key path: " + problem);
      if (kp.text == "seed") top.Fail(item, "the scenario's seed always gets the run's seed");
      if (!keys.insert(kp.text).second) top.Fail(item, "'" + kp.text + "' is also varied or listed twice");
      s.seed_keys.push_back(kp);
    }
  }

  s.out_dir = top.String("out", "");
  if (const auto slurm = top.Map("slurm")) {
    s.slurm.partition = slurm->String("partition", "");
    s.slurm.time_limit = slurm->String("time_limit", "");
    if (slurm->Has("options")) {
      const YAML::Node list = slurm->RequiredNode("options");
      if (!list.IsSequence()) slurm->Fail("options", "expected a list of sbatch options, e.g. [--mem=1G]");
      for (std::size_t i = 0; i < list.size(); ++i) {
        const std::string item = "options[" + std::to_string(i) + "]";
        if (!list[i].IsScalar() || list[i].Scalar().rfind("--", 0) != 0 ||
            list[i].Scalar().find('\n') != std::string::npos)
          slurm->Fail(item, "expected one long sbatch option such as --mem=1G");
        s.slurm.options.push_back(list[i].Scalar());
      }
    }
    s.slurm.runs_per_task = slurm->Int("runs_per_task", s.slurm.runs_per_task);
    slurm->CheckRange("runs_per_task", s.slurm.runs_per_task, 1, kMaxSweepRuns);
    s.slurm.poll_s = slurm->Double("poll_s", s.slurm.poll_s);
    slurm->CheckRange("poll_s", s.slurm.poll_s, 0.05, 600.0);
    s.slurm.timeout_s = slurm->Double("timeout_s", s.slurm.timeout_s);
    slurm->CheckPositive("timeout_s", s.slurm.timeout_s);
    for (const std::string* text : {&s.slurm.partition, &s.slurm.time_limit})
      if (text->find_first_of("\n\r") != std::string::npos) slurm->Fail("partition", "must be one line");
    slurm->Finish();
  }
  top.Finish();
  // Checked once the whole file is known to be well formed (an unknown key is reported first).
  s.scenario_path = ResolveScenario(top, scenario);
  if (RunCount(s) < 0)
    top.Fail("vary", "the sweep has more than " + std::to_string(kMaxSweepRuns) + " runs (values multiplied, times seeds)");
  return s;
}

std::int64_t RunCount(const SweepSpec& spec) {
  std::int64_t n = spec.seed_hi - spec.seed_lo + 1;
  if (n > kMaxSweepRuns) return -1;
  for (const SweepParameter& p : spec.parameters) {
    n *= static_cast<std::int64_t>(p.values.size());   // both factors <= 1e5: no overflow
    if (n > kMaxSweepRuns) return -1;
  }
  return n;
}

std::vector<SweepRun> ExpandSweep(const SweepSpec& spec) {
  std::vector<SweepRun> runs;
  const std::int64_t total = RunCount(spec);
  if (total <= 0) return runs;
  runs.reserve(static_cast<std::size_t>(total));
  std::vector<int> idx(spec.parameters.size(), 0);
  int combination = 0;
  for (;;) {
    for (std::int64_t seed = spec.seed_lo; seed <= spec.seed_hi; ++seed) {
      SweepRun r;
      r.index = static_cast<int>(runs.size());
      char dir[32];
      std::snprintf(dir, sizeof(dir), "runs/%05d", r.index);
      r.dir = dir;
      r.seed = seed;
      r.value_index = idx;
      r.combination = combination;
      runs.push_back(std::move(r));
    }
    ++combination;
    // Odometer: the last parameter turns fastest.
    int k = static_cast<int>(idx.size()) - 1;
    for (; k >= 0; --k) {
      if (++idx[k] < static_cast<int>(spec.parameters[k].values.size())) break;
      idx[k] = 0;
    }
    if (k < 0) break;
  }
  return runs;
}

std::string ManifestLine(const SweepSpec& spec, const SweepRun& run) {
  nlohmann::ordered_json j;
  j["run"] = run.index;
  j["dir"] = run.dir;
  j["seed"] = run.seed;
  nlohmann::ordered_json values = nlohmann::ordered_json::object();
  for (std::size_t k = 0; k < spec.parameters.size(); ++k)
    values[spec.parameters[k].key.text] = ValueJson(spec.parameters[k].values[run.value_index[k]]);
  j["values"] = values;
  return j.dump();
}

}  // namespace alphred::app
