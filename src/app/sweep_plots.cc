// Hold-rate plots of a sweep, drawn by gnuplot as the run plots are (render/gnuplot_util.h):
// the hold rate with its 95 % Wilson interval against each parameter, and a heat map of the
// hold rate for each pair of parameters.
#include <algorithm>
#include <cctype>
#include <filesystem>
#include <numeric>
#include <set>
#include <sstream>

#include "app/sweep_results.h"
#include "render/gnuplot_util.h"

namespace alphred::app {
namespace {

namespace fs = std::filesystem;

std::string FileStem(const std::string& key) {
  std::string s;
  for (char c : key) s += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return s;
}

// A label inside a gnuplot datablock, as a double-quoted string.
std::string DataLabel(const std::string& label) {
  std::string s = "\"";
  for (char c : label) s += c == '"' || c == '\\' ? '\'' : c;
  return s + "\"";
}

std::string Quoted(const std::string& text) {
  std::string q;
  return render::GnuplotQuote(text, &q) ? q : "''";
}

const char* kTerminal =
    "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
    "  set terminal pngcairo size 900,600 font ',10' noenhanced\n"
    "} else {\n"
    "  set terminal png size 900,600 noenhanced\n"
    "}\n";

}  // namespace

bool WriteHoldRatePlots(const std::string& out_dir, const SweepSpec& spec, const HoldRates& rates,
                        std::vector<std::string>* written, std::string* error) {
  if (spec.parameters.empty()) return true;
  const fs::path dir = fs::path(out_dir) / "plots";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) {
    *error = "cannot create " + dir.string() + ": " + ec.message();
    return false;
  }
  std::ostringstream gp;
  gp << kTerminal << "set grid\n";
  std::vector<std::string> outputs;
  std::set<std::string> names;
  const auto output = [&](const std::string& stem) {
    std::string name = stem;
    for (int i = 2; !names.insert(name).second; ++i) name = stem + "_" + std::to_string(i);
    const std::string path = (dir / (name + ".png")).string();
    outputs.push_back(path);
    return path;
  };

  for (std::size_t k = 0; k < spec.parameters.size(); ++k) {
    const SweepParameter& p = spec.parameters[k];
    const bool numeric = std::all_of(p.values.begin(), p.values.end(), [](const SweepValue& v) { return v.numeric; });
    std::vector<std::size_t> order(p.values.size());
    std::iota(order.begin(), order.end(), 0);
    if (numeric)
      std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p.values[a].number < p.values[b].number; });
    gp << "$rate" << k << " << EOD\n";
    for (std::size_t r = 0; r < order.size(); ++r) {
      const std::size_t v = order[r];
      const HoldCount& c = rates.per_value[k][v];
      double lo = 0, hi = 0;
      if (c.runs > 0) Wilson95(c.held, c.runs, &lo, &hi);
      gp << (numeric ? NumberText(p.values[v].number) : std::to_string(r));
      if (c.runs > 0) gp << " " << 100 * c.rate() << " " << 100 * lo << " " << 100 * hi;
      else gp << " NaN NaN NaN";
      gp << " " << DataLabel(p.values[v].label) << "\n";
    }
    gp << "EOD\n"
       << "set output " << Quoted(output("hold_rate_" + FileStem(p.key.text))) << "\n"
       << "set title " << Quoted("hold rate vs " + p.key.text + " (" + std::to_string(rates.total.runs) + " runs)") << "\n"
       << "set xlabel " << Quoted(p.key.text) << "\nset ylabel 'hold rate (%)'\nset yrange [-5:105]\n"
       << "set key bottom left\nset autoscale x\nset offsets graph 0.05, graph 0.05, 0, 0\n"
       << (numeric ? "set xtics auto\nplot $rate" + std::to_string(k) + " using 1:2:3:4"
                   : "set xtics rotate by -30\nplot $rate" + std::to_string(k) + " using 1:2:3:4:xticlabels(5)")
       << " with yerrorlines lw 2 pt 7 title 'hold rate, 95 % Wilson interval'\n"
       << "set xtics norotate\nset offsets 0, 0, 0, 0\n";
  }

  for (std::size_t n = 0; n < rates.pairs.size(); ++n) {
    const HoldRates::Pair& pr = rates.pairs[n];
    const SweepParameter& a = spec.parameters[pr.a];
    const SweepParameter& b = spec.parameters[pr.b];
    gp << "$heat" << n << " << EOD\n";
    for (std::size_t i = 0; i < a.values.size(); ++i) {
      for (std::size_t j = 0; j < b.values.size(); ++j) {
        const HoldCount& c = pr.cells[i][j];
        gp << i << " " << j << " " << (c.runs > 0 ? std::to_string(100 * c.rate()) : std::string("NaN")) << "\n";
      }
      gp << "\n";
    }
    gp << "EOD\n";
    const auto tics = [](const SweepParameter& p) {
      std::string t = "(";
      for (std::size_t i = 0; i < p.values.size(); ++i)
        t += (i ? ", " : "") + Quoted(p.values[i].label) + " " + std::to_string(i);
      return t + ")";
    };
    gp << "set output " << Quoted(output("hold_rate_" + FileStem(a.key.text) + "__" + FileStem(b.key.text))) << "\n"
       << "set title " << Quoted("hold rate (%), " + a.key.text + " x " + b.key.text) << "\n"
       << "set xlabel " << Quoted(a.key.text) << "\nset ylabel " << Quoted(b.key.text) << "\n"
       << "set xtics " << tics(a) << "\nset ytics " << tics(b) << "\n"
       << "set xrange [-0.5:" << a.values.size() - 0.5 << "]\nset yrange [-0.5:" << b.values.size() - 0.5 << "]\n"
       << "set cbrange [0:100]\nset cblabel 'hold rate (%)'\nset palette defined (0 '#b2182b', 50 '#fddbc7', 100 '#2166ac')\n"
       << "unset grid\nunset key\n"
       << "plot $heat" << n << " using 1:2:3 with image, $heat" << n
       << " using 1:2:(sprintf('%.0f', $3)) with labels\n"
       << "set grid\nset xtics auto\nset ytics auto\nset autoscale\n";
  }
  gp << "set output\n";
  if (render::RunGnuplot("gnuplot", gp.str(), outputs, error) != render::PlotStatus::kOk) return false;
  *written = outputs;
  return true;
}

}  // namespace alphred::app
