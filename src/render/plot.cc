#include "render/plot.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "render/gnuplot_util.h"

namespace alphred::render {
namespace {

namespace fs = std::filesystem;

enum class Style { kDesired, kActual, kDesiredBand, kMeasuredBand };

struct Series {
  std::string column;
  std::string title;
  Style style;
};

struct Panel {
  std::string title;
  std::string ylabel;
  std::vector<Series> series;
};

struct Figure {
  std::string file;
  std::string title;
  int rows;
  int cols;
  std::vector<Panel> panels;
  bool bands = false;  // contact timelines: fixed y range and labelled rows
};

const char* const kLimbJoints[] = {"hip_yaw", "hip_pitch", "knee"};

std::vector<Figure> Figures() {
  const auto tracked = [](const std::string& file, const std::string& title,
                          const std::vector<std::pair<std::string, std::string>>& axes) {
    Figure f{file, title, static_cast<int>(axes.size()), 1, {}};
    for (const auto& [column, label] : axes) {
      f.panels.push_back({column, label,
                          {{"des_" + column, "desired", Style::kDesired},
                           {column, "actual", Style::kActual}}});
    }
    return f;
  };
  std::vector<Figure> figures;
  figures.push_back(tracked("position.png", "Base position in W",
                            {{"base_x_m", "x (m)"}, {"base_y_m", "y (m)"}, {"base_z_m", "z (m)"}}));
  figures.push_back(tracked("velocity.png", "Base velocity in W",
                            {{"vx_W_mps", "v_x (m/s)"},
                             {"vy_W_mps", "v_y (m/s)"},
                             {"vz_W_mps", "v_z (m/s)"}}));
  figures.push_back(tracked("orientation.png", "Base orientation",
                            {{"roll_rad", "roll (rad)"},
                             {"pitch_rad", "pitch (rad)"},
                             {"yaw_rad", "yaw (rad)"}}));
  figures.push_back(tracked("angular_rate.png", "Base angular rate in B",
                            {{"wx_B_radps", "w_x (rad/s)"},
                             {"wy_B_radps", "w_y (rad/s)"},
                             {"wz_B_radps", "w_z (rad/s)"}}));

  Figure contacts{"contacts.png", "Foot contact: desired vs measured", 4, 1, {}, true};
  for (int i = 1; i <= 4; ++i) {
    const std::string limb = "limb" + std::to_string(i);
    contacts.panels.push_back({limb, "",
                               {{"contact_des_" + limb, "desired", Style::kDesiredBand},
                                {"contact_" + limb, "measured", Style::kMeasuredBand}}});
  }
  figures.push_back(contacts);

  Figure torques{"joint_torques.png", "Joint torque: commanded vs applied", 4, 3, {}};
  for (int i = 1; i <= 4; ++i) {
    for (const char* joint : kLimbJoints) {
      const std::string name = "limb" + std::to_string(i) + "_" + joint;
      torques.panels.push_back({name, "tau (N m)",
                                {{"tau_cmd_" + name, "commanded", Style::kDesired},
                                 {"tau_" + name, "applied", Style::kActual}}});
    }
  }
  figures.push_back(torques);
  return figures;
}

std::string Trim(const std::string& s) {
  const auto begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  const auto end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> fields;
  std::string field;
  std::istringstream in(line);
  while (std::getline(in, field, ',')) fields.push_back(Trim(field));
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

// Reads the header and checks every row is numeric with the header's field count, so a
// wrong file is reported here with its line number rather than as an empty gnuplot plot.
bool ReadHeader(const std::string& path, std::map<std::string, int>* columns, std::string* error) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = "cannot open log '" + path + "': " + std::strerror(errno);
    return false;
  }
  std::string line;
  if (!std::getline(in, line) || Trim(line).empty()) {
    *error = "log '" + path + "' is empty: expected a CSV header row";
    return false;
  }
  if (line.find('\0') != std::string::npos) {
    *error = "log '" + path + "' is not a text CSV file";
    return false;
  }
  const std::vector<std::string> header = SplitCsv(line);
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i].empty()) {
      *error = "log '" + path + "': header column " + std::to_string(i + 1) + " has no name";
      return false;
    }
    if (!columns->emplace(header[i], static_cast<int>(i) + 1).second) {
      *error = "log '" + path + "': column '" + header[i] + "' appears twice in the header";
      return false;
    }
  }
  if (columns->count("t_s") == 0) {
    *error = "log '" + path + "' has no 't_s' column: not an alphred time-series log";
    return false;
  }
  std::size_t rows = 0;
  std::size_t line_number = 1;
  while (std::getline(in, line)) {
    ++line_number;
    if (Trim(line).empty()) continue;
    const std::vector<std::string> fields = SplitCsv(line);
    if (fields.size() != header.size()) {
      *error = "log '" + path + "' line " + std::to_string(line_number) + " has " +
               std::to_string(fields.size()) + " fields, the header has " +
               std::to_string(header.size());
      return false;
    }
    for (std::size_t i = 0; i < fields.size(); ++i) {
      char* end = nullptr;
      std::strtod(fields[i].c_str(), &end);
      if (fields[i].empty() || *end != '\0') {
        *error = "log '" + path + "' line " + std::to_string(line_number) + " column '" +
                 header[i] + "': '" + fields[i] + "' is not a number";
        return false;
      }
    }
    ++rows;
  }
  if (rows == 0) {
    *error = "log '" + path + "' has a header but no data rows";
    return false;
  }
  return true;
}

std::string SeriesClause(const Series& s, int column, bool first) {
  std::ostringstream out;
  out << (first ? "data" : "''") << " skip 1 using 1:";
  switch (s.style) {
    case Style::kDesired:
      out << column << " with lines dt 2 lw 1.5 lc rgb '#d62728'";
      break;
    case Style::kActual:
      out << column << " with lines dt 1 lw 1.2 lc rgb 'black'";
      break;
    // A contact row is a band that is filled while the switch reads 1 (a gait diagram).
    case Style::kDesiredBand:
      out << "(1.05):(1.05 + 0.8 * column(" << column
          << ")) with filledcurves fs solid 0.6 noborder lc rgb '#d62728'";
      break;
    case Style::kMeasuredBand:
      out << "(0.05):(0.05 + 0.8 * column(" << column
          << ")) with filledcurves fs solid 0.8 noborder lc rgb 'black'";
      break;
  }
  out << " title '" << s.title << "'";
  return out.str();
}

std::string Script(const std::string& quoted_log, const std::vector<Figure>& figures,
                   const std::vector<std::string>& quoted_outputs,
                   const std::map<std::string, int>& columns, const PlotOptions& options) {
  std::ostringstream gp;
  gp << "set datafile separator ','\n"
     << "data = " << quoted_log << "\n"
     << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
     << "  set terminal pngcairo size " << options.width_px << "," << options.height_px
     << " font ',10' noenhanced\n"
     << "} else {\n"
     << "  set terminal png size " << options.width_px << "," << options.height_px
     << " noenhanced\n"
     << "}\n"
     << "set grid\nset key top right\n";
  for (std::size_t f = 0; f < figures.size(); ++f) {
    const Figure& fig = figures[f];
    gp << "set output " << quoted_outputs[f] << "\n"
       << "set multiplot layout " << fig.rows << "," << fig.cols << " title '" << fig.title
       << "'\n";
    if (fig.bands) {
      // The rows are labelled on the y axis; a key would cover the last stance phase.
      gp << "set yrange [0:1.9]\nset ytics ('measured' 0.45, 'desired' 1.45)\nunset key\n";
    } else {
      gp << "set autoscale y\nset ytics auto\nset key top right\n";
    }
    for (const Panel& panel : fig.panels) {
      gp << "set title '" << panel.title << "'\nset xlabel 't (s)'\nset ylabel '"
         << panel.ylabel << "'\nplot ";
      for (std::size_t s = 0; s < panel.series.size(); ++s) {
        if (s > 0) gp << ", \\\n     ";
        gp << SeriesClause(panel.series[s], columns.at(panel.series[s].column), s == 0);
      }
      gp << "\n";
    }
    gp << "unset multiplot\nset output\n";
  }
  return gp.str();
}

}  // namespace

std::string_view to_string(PlotStatus status) {
  switch (status) {
    case PlotStatus::kOk:
      return "ok";
    case PlotStatus::kBadLog:
      return "bad_log";
    case PlotStatus::kBadOutput:
      return "bad_output";
    case PlotStatus::kGnuplotFailed:
      return "gnuplot_failed";
  }
  return "unknown";
}

PlotResult PlotLog(const std::string& log_csv, const std::string& out_dir,
                   const PlotOptions& options) {
  PlotResult result;
  const auto fail = [&result](PlotStatus status, std::string error) {
    result.status = status;
    result.error = std::move(error);
    result.written.clear();
    return result;
  };

  std::map<std::string, int> columns;
  std::string error;
  if (!ReadHeader(log_csv, &columns, &error)) return fail(PlotStatus::kBadLog, error);

  std::error_code ec;
  fs::create_directories(out_dir, ec);
  if (ec || !fs::is_directory(out_dir)) {
    return fail(PlotStatus::kBadOutput, "cannot create output folder '" + out_dir + "': " +
                                            (ec ? ec.message() : "not a directory"));
  }

  std::vector<Figure> figures;
  std::vector<std::string> outputs;
  std::vector<std::string> quoted_outputs;
  for (Figure& fig : Figures()) {
    SkippedPlot skipped{fig.file, {}};
    for (const Panel& panel : fig.panels) {
      for (const Series& s : panel.series) {
        if (columns.count(s.column) == 0) skipped.missing_columns.push_back(s.column);
      }
    }
    const std::string output = (fs::path(out_dir) / fig.file).string();
    if (!skipped.missing_columns.empty()) {
      fs::remove(output, ec);
      result.skipped.push_back(std::move(skipped));
      continue;
    }
    std::string quoted;
    if (!GnuplotQuote(output, &quoted)) {
      return fail(PlotStatus::kBadOutput, "output path '" + output + "' contains a line break");
    }
    figures.push_back(std::move(fig));
    outputs.push_back(output);
    quoted_outputs.push_back(quoted);
  }
  // A log that holds none of the plotted columns is not a run's log: say so (issue 15 item 16).
  if (figures.empty())
    return fail(PlotStatus::kBadLog, "'" + log_csv + "' has none of the plotted columns (e.g. " +
                                         (result.skipped.empty() || result.skipped[0].missing_columns.empty()
                                              ? std::string("t_s")
                                              : result.skipped[0].missing_columns[0]) +
                                         "): not an alphred log (docs/log_format.md)");

  std::string quoted_log;
  if (!GnuplotQuote(fs::absolute(log_csv).string(), &quoted_log)) {
    return fail(PlotStatus::kBadLog, "log path '" + log_csv + "' contains a line break");
  }

  const PlotStatus run =
      RunGnuplot(options.gnuplot, Script(quoted_log, figures, quoted_outputs, columns, options), outputs, &error);
  if (run != PlotStatus::kOk) return fail(run, error);
  result.written = outputs;
  return result;
}

}  // namespace alphred::render
