// Writing a result file whole or not at all (summary.json, log.csv, plans, docs/results.md).
// Ours, not a library's: it is five lines of POSIX rename semantics, which neither the standard
// library nor nlohmann-json offers.
#pragma once

#include <string>

namespace alphred {

// Writes `text` to `path` atomically: a temporary file in the same folder, then rename, so a
// reader never sees half a file. Returns false (and leaves no temporary) on failure.
bool WriteFileAtomic(const std::string& path, const std::string& text);

}  // namespace alphred
