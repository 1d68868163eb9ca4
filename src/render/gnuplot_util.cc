#include "render/gnuplot_util.h"

#include <stdlib.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "render/child_process.h"

namespace alphred::render {

namespace fs = std::filesystem;

bool GnuplotQuote(const std::string& text, std::string* quoted) {
  if (text.find_first_of("\n\r") != std::string::npos) return false;
  *quoted = "'";
  for (char c : text) {
    *quoted += c;
    if (c == '\'') *quoted += '\'';
  }
  *quoted += "'";
  return true;
}

TempFile::TempFile(const std::string& stem) {
  std::string pattern = (fs::temp_directory_path() / (stem + "XXXXXX")).string();
  const int fd = mkstemp(pattern.data());
  if (fd >= 0) {
    close(fd);
    path_ = pattern;
  }
}

TempFile::~TempFile() {
  if (!path_.empty()) std::remove(path_.c_str());
}

std::string FileTail(const std::string& path, std::size_t max_chars) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  if (s.size() > max_chars) s = "..." + s.substr(s.size() - max_chars);
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  const auto begin = s.find_first_not_of(" \t");
  if (begin == std::string::npos) return "";
  return s.substr(begin, s.find_last_not_of(" \t") - begin + 1);
}

PlotStatus RunGnuplot(const std::string& gnuplot, const std::string& script_text, const std::vector<std::string>& outputs,
                std::string* error) {
  TempFile script("alphred_plot_gp_");
  TempFile messages("alphred_plot_err_");
  if (script.path().empty() || messages.path().empty()) {
    *error = "cannot create a temporary file for the gnuplot script";
    return PlotStatus::kBadOutput;
  }
  {
    std::ofstream out(script.path());
    out << script_text;
    if (!out) {
      *error = "cannot write the gnuplot script";
      return PlotStatus::kBadOutput;
    }
  }
  std::error_code ec;
  for (const std::string& output : outputs) fs::remove(output, ec);
  ChildProcess::Options child;
  child.stdout_path = messages.path();
  child.stderr_path = messages.path();
  auto process = ChildProcess::Start({gnuplot, script.path()}, child, error);
  if (!process) {
    *error += " (install gnuplot-nox)";
    return PlotStatus::kGnuplotFailed;
  }
  const int code = process->Wait();
  if (code != 0) {
    *error = "gnuplot exited with status " + std::to_string(code) + ": " + FileTail(messages.path(), 600);
    return PlotStatus::kGnuplotFailed;
  }
  for (const std::string& output : outputs) {
    if (!fs::is_regular_file(output, ec) || fs::file_size(output, ec) == 0) {
      *error = "gnuplot did not write '" + output + "': " + FileTail(messages.path(), 600);
      return PlotStatus::kGnuplotFailed;
    }
  }
  return PlotStatus::kOk;
}

}  // namespace alphred::render
