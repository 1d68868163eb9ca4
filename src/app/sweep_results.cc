#include "app/sweep_results.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>
#include <sstream>

#include "app/sweep_executor.h"
#include "app/sweep_values.h"

namespace alphred::app {
namespace {

namespace fs = std::filesystem;

void Flatten(const nlohmann::ordered_json& j, const std::string& prefix, nlohmann::ordered_json* out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it->is_object()) Flatten(*it, key, out);
    else if (!it->is_array()) (*out)[key] = *it;   // lists (modes, transitions, ...) stay in summary.json
  }
}

std::string CsvCell(const nlohmann::ordered_json& v) {
  if (v.is_null()) return "";
  const std::string s = v.is_string() ? v.get<std::string>() : v.dump();
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

nlohmann::ordered_json CountJson(const HoldCount& c) {
  nlohmann::ordered_json j;
  j["runs"] = c.runs;
  j["held"] = c.held;
  j["fell"] = c.fell;
  j["crashed"] = c.crashed;
  j["not_run"] = c.not_run;
  if (c.runs > 0) {
    double lo = 0, hi = 0;
    Wilson95(c.held, c.runs, &lo, &hi);
    j["hold_rate"] = c.rate();
    j["hold_rate_ci95"] = {lo, hi};
  } else {
    j["hold_rate"] = nullptr;
    j["hold_rate_ci95"] = nullptr;
  }
  return j;
}

std::string RateText(const HoldCount& c) {
  if (c.runs == 0) return "-";
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.1f %%", 100.0 * c.rate());
  return buf;
}

}  // namespace

const char* ToString(RunOutcome o) {
  switch (o) {
    case RunOutcome::kHeld: return "held";
    case RunOutcome::kFell: return "fell";
    case RunOutcome::kCrashed: return "crashed";
    case RunOutcome::kNotRun: return "not_run";
  }
  return "not_run";
}

void HoldCount::Add(RunOutcome o) {
  if (o == RunOutcome::kNotRun) {
    ++not_run;
    return;
  }
  ++runs;
  held += o == RunOutcome::kHeld;
  fell += o == RunOutcome::kFell;
  crashed += o == RunOutcome::kCrashed;
}

void Wilson95(int held, int runs, double* lo, double* hi) {
  constexpr double z = 1.959963984540054;   // the standard normal's 97.5 % quantile
  const double n = runs, p = held / n;
  const double d = 1.0 + z * z / n;
  const double centre = (p + z * z / (2 * n)) / d;
  const double half = z * std::sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / d;
  *lo = std::max(0.0, centre - half);
  *hi = std::min(1.0, centre + half);
}

std::vector<RunResult> CollectResults(const std::string& out_dir, const std::vector<SweepRun>& runs) {
  std::vector<RunResult> results;
  results.reserve(runs.size());
  for (const SweepRun& run : runs) {
    RunResult r;
    r.run = &run;
    const std::string dir = (fs::path(out_dir) / run.dir).string();
    r.exit_status = ReadExitStatus(dir);
    bool have_summary = false;
    if (SummaryComplete(dir)) {
      const nlohmann::ordered_json j = nlohmann::ordered_json::parse(ReadText((fs::path(dir) / kRunSummary).string()));
      Flatten(j, "", &r.summary);
      have_summary = true;
      // A summary from a sweep killed before it wrote exit_status: `alphred run` exits 1 on a
      // fall, else 0.
      if (r.exit_status < 0) r.exit_status = j["fell"].get<bool>() ? 1 : 0;
    }
    if (have_summary && r.exit_status == 0 && !r.summary["fell"].get<bool>()) r.outcome = RunOutcome::kHeld;
    else if (have_summary && (r.exit_status == 0 || r.exit_status == 1)) r.outcome = RunOutcome::kFell;
    else if (r.exit_status >= 0) r.outcome = RunOutcome::kCrashed;
    else r.outcome = RunOutcome::kNotRun;
    results.push_back(std::move(r));
  }
  return results;
}

HoldRates ComputeHoldRates(const SweepSpec& spec, const std::vector<RunResult>& results) {
  HoldRates h;
  const std::size_t np = spec.parameters.size();
  h.per_value.resize(np);
  for (std::size_t k = 0; k < np; ++k) h.per_value[k].resize(spec.parameters[k].values.size());
  for (std::size_t a = 0; a < np; ++a) {
    for (std::size_t b = a + 1; b < np; ++b) {
      HoldRates::Pair p;
      p.a = static_cast<int>(a);
      p.b = static_cast<int>(b);
      p.cells.assign(spec.parameters[a].values.size(), std::vector<HoldCount>(spec.parameters[b].values.size()));
      h.pairs.push_back(std::move(p));
    }
  }
  for (const RunResult& r : results) {
    h.total.Add(r.outcome);
    const std::vector<int>& v = r.run->value_index;
    for (std::size_t k = 0; k < np; ++k) h.per_value[k][v[k]].Add(r.outcome);
    for (HoldRates::Pair& p : h.pairs) p.cells[v[p.a]][v[p.b]].Add(r.outcome);
  }
  return h;
}

bool WriteResults(const std::string& out_dir, const SweepSpec& spec, const std::vector<RunResult>& results,
                  const HoldRates& rates, std::string* error) {
  const fs::path out(out_dir);
  // results.jsonl: the manifest's fields, the outcome and the summary's scalars.
  std::string jsonl;
  std::vector<std::string> columns = {"run", "dir", "seed"};
  std::set<std::string> used(columns.begin(), columns.end());
  for (const SweepParameter& p : spec.parameters) {
    columns.push_back(p.key.text);
    used.insert(p.key.text);
  }
  for (const char* c : {"exit_status", "outcome", "hold"}) {
    columns.push_back(c);
    used.insert(c);
  }
  // Summary fields in first-seen order; a field already named (the summary's own seed) is not
  // repeated.
  std::vector<std::string> summary_columns;
  for (const RunResult& r : results) {
    for (auto it = r.summary.begin(); it != r.summary.end(); ++it)
      if (used.insert(it.key()).second) summary_columns.push_back(it.key());
  }
  std::string csv;
  for (std::size_t i = 0; i < columns.size() + summary_columns.size(); ++i)
    csv += (i ? "," : "") + CsvCell(i < columns.size() ? columns[i] : summary_columns[i - columns.size()]);
  csv += "\n";
  for (const RunResult& r : results) {
    nlohmann::ordered_json row;
    row["run"] = r.run->index;
    row["dir"] = r.run->dir;
    row["seed"] = r.run->seed;
    nlohmann::ordered_json values = nlohmann::ordered_json::object();
    std::vector<std::string> cells = {std::to_string(r.run->index), r.run->dir, std::to_string(r.run->seed)};
    for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
      const SweepValue& v = spec.parameters[k].values[r.run->value_index[k]];
      values[spec.parameters[k].key.text] = ValueJson(v);
      cells.push_back(CsvCell(v.label));
    }
    row["values"] = values;
    row["exit_status"] = r.exit_status >= 0 ? nlohmann::ordered_json(r.exit_status) : nlohmann::ordered_json();
    row["outcome"] = ToString(r.outcome);
    row["hold"] = r.outcome == RunOutcome::kHeld;
    row["summary"] = r.summary.is_null() ? nlohmann::ordered_json::object() : r.summary;
    jsonl += row.dump() + "\n";
    cells.push_back(r.exit_status >= 0 ? std::to_string(r.exit_status) : "");
    cells.push_back(ToString(r.outcome));
    cells.push_back(r.outcome == RunOutcome::kHeld ? "true" : "false");
    for (const std::string& c : summary_columns)
      cells.push_back(r.summary.contains(c) ? CsvCell(r.summary[c]) : "");
    for (std::size_t i = 0; i < cells.size(); ++i) csv += (i ? "," : "") + cells[i];
    csv += "\n";
  }

  nlohmann::ordered_json h = CountJson(rates.total);
  nlohmann::ordered_json params = nlohmann::ordered_json::array();
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    nlohmann::ordered_json p;
    p["key"] = spec.parameters[k].key.text;
    nlohmann::ordered_json vals = nlohmann::ordered_json::array();
    for (std::size_t v = 0; v < spec.parameters[k].values.size(); ++v) {
      nlohmann::ordered_json e;
      e["value"] = ValueJson(spec.parameters[k].values[v]);
      e["label"] = spec.parameters[k].values[v].label;
      e.update(CountJson(rates.per_value[k][v]));
      vals.push_back(e);
    }
    p["values"] = vals;
    params.push_back(p);
  }
  h["parameters"] = params;
  nlohmann::ordered_json pairs = nlohmann::ordered_json::array();
  for (const HoldRates::Pair& pr : rates.pairs) {
    nlohmann::ordered_json p;
    p["keys"] = {spec.parameters[pr.a].key.text, spec.parameters[pr.b].key.text};
    nlohmann::ordered_json cells = nlohmann::ordered_json::array();
    for (std::size_t i = 0; i < pr.cells.size(); ++i) {
      for (std::size_t j = 0; j < pr.cells[i].size(); ++j) {
        nlohmann::ordered_json c;
        c["labels"] = {spec.parameters[pr.a].values[i].label, spec.parameters[pr.b].values[j].label};
        c.update(CountJson(pr.cells[i][j]));
        cells.push_back(c);
      }
    }
    p["cells"] = cells;
    pairs.push_back(p);
  }
  h["pairs"] = pairs;

  for (const auto& [name, text] : {std::pair<const char*, std::string>{"results.jsonl", jsonl},
                                   {"results.csv", csv},
                                   {"hold_rates.json", h.dump(2) + "\n"}}) {
    if (!WriteFileAtomic((out / name).string(), text)) {
      *error = "cannot write " + (out / name).string();
      return false;
    }
  }
  return true;
}

std::string HoldRateTable(const SweepSpec& spec, const HoldRates& rates) {
  std::ostringstream s;
  char line[256];
  const auto row = [&](const std::string& label, const HoldCount& c) {
    std::snprintf(line, sizeof(line), "  %-24s %6d %6d %6d %7d  %s\n", label.substr(0, 24).c_str(), c.runs, c.held, c.fell, c.crashed,
                  RateText(c).c_str());
    s << line;
  };
  const auto header = [&](const std::string& title) {
    s << title << "\n";
    std::snprintf(line, sizeof(line), "  %-24s %6s %6s %6s %7s  %s\n", "value", "runs", "held", "fell", "crashed", "hold rate");
    s << line;
  };
  header("all runs");
  row("(all)", rates.total);
  if (rates.total.not_run > 0) s << "  " << rates.total.not_run << " runs not run\n";
  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    header(spec.parameters[k].key.text);
    for (std::size_t v = 0; v < spec.parameters[k].values.size(); ++v)
      row(spec.parameters[k].values[v].label, rates.per_value[k][v]);
  }
  for (const HoldRates::Pair& p : rates.pairs) {
    const SweepParameter& a = spec.parameters[p.a];
    const SweepParameter& b = spec.parameters[p.b];
    s << "hold rate, " << a.key.text << " (rows) x " << b.key.text << " (columns)\n";
    // Columns as wide as their labels (up to kMaxLabel), rows as wide as theirs.
    constexpr int kMaxLabel = 24;
    int width = 9, row_width = 14;
    for (const SweepValue& vb : b.values) width = std::max(width, std::min(kMaxLabel, static_cast<int>(vb.label.size())));
    for (const SweepValue& va : a.values) row_width = std::max(row_width, std::min(kMaxLabel, static_cast<int>(va.label.size())));
    std::snprintf(line, sizeof(line), "  %-*s", row_width, "");
    s << line;
    for (const SweepValue& vb : b.values) {
      std::snprintf(line, sizeof(line), " %*s", width, vb.label.substr(0, kMaxLabel).c_str());
      s << line;
    }
    s << "\n";
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      std::snprintf(line, sizeof(line), "  %-*s", row_width, a.values[i].label.substr(0, kMaxLabel).c_str());
      s << line;
      for (const HoldCount& c : p.cells[i]) {
        std::snprintf(line, sizeof(line), " %*s", width, RateText(c).c_str());
        s << line;
      }
      s << "\n";
    }
  }
  return s.str();
}

}  // namespace alphred::app
