// What the gnuplot-drawn pictures (plot.h, footstep_plot.h) share: quoting paths into a
// script, scratch files, and running a script to completion.
#pragma once

#include <string>
#include <vector>

#include "render/plot.h"

namespace alphred::render {

// gnuplot's single-quoted strings take every character literally except ', written ''.
// A newline would end the command, so such a text is refused (false) rather than quoted.
bool GnuplotQuote(const std::string& text, std::string* quoted);

// A scratch file under the temp folder that removes itself; mkstemp avoids clashing with a
// concurrent plot. path() is empty if it could not be created.
class TempFile {
 public:
  explicit TempFile(const std::string& stem);
  ~TempFile();
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

// The last `max_chars` of a text file on one line (gnuplot's messages for an error).
std::string FileTail(const std::string& path, std::size_t max_chars);

// Runs `gnuplot` on `script` and checks that every file of `outputs` was written (non-empty).
// On failure sets a one-line `error`: kBadOutput when the script cannot be written,
// kGnuplotFailed for a missing program, its exit status and last messages, or a file it did
// not write.
PlotStatus RunGnuplot(const std::string& gnuplot, const std::string& script, const std::vector<std::string>& outputs,
                std::string* error);

}  // namespace alphred::render
