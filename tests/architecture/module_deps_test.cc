// The architecture as the build declares it (DESIGN.md "Data flow"): every #include of a
// project header must name a folder that the including target links, directly or through
// its dependencies; render stays beside the stack, never on top of it; and no file under
// src/ exists only for tests or benches. The reference is the build's own manifest,
// build/module_deps.tsv (cmake/alphred_module_deps.cmake), read from the targets.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

struct Target {
  std::string folder;
  std::set<std::string> sources;   // file names relative to the folder
  std::vector<std::string> deps;   // alphred targets linked
};

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::stringstream in(s);
  std::string item;
  while (std::getline(in, item, sep))
    if (!item.empty()) out.push_back(item);
  return out;
}

std::map<std::string, Target> ReadManifest() {
  std::map<std::string, Target> targets;
  std::ifstream in(std::string(ALPHRED_BINARY_DIR) + "/module_deps.tsv");
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> f;
    std::stringstream row(line);
    std::string cell;
    while (std::getline(row, cell, '\t')) f.push_back(cell);
    f.resize(4);
    Target t;
    t.folder = f[1];
    for (const std::string& s : Split(f[2], ';')) t.sources.insert(s);
    t.deps = Split(f[3], ';');
    targets[f[0]] = t;
  }
  return targets;
}

// Every target reachable from `name` through its links, itself included.
std::set<std::string> Closure(const std::map<std::string, Target>& targets, const std::string& name) {
  std::set<std::string> seen;
  std::vector<std::string> todo{name};
  while (!todo.empty()) {
    const std::string t = todo.back();
    todo.pop_back();
    if (!seen.insert(t).second) continue;
    const auto it = targets.find(t);
    if (it != targets.end())
      for (const std::string& d : it->second.deps) todo.push_back(d);
  }
  return seen;
}

std::vector<std::string> ProjectIncludes(const fs::path& file) {
  static const std::regex kInclude(R"re(^\s*#\s*include\s+"([^"]+)")re");
  std::vector<std::string> out;
  std::ifstream in(file);
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, kInclude)) out.push_back(m[1]);
  return out;
}

fs::path SrcDir() { return fs::path(ALPHRED_SOURCE_DIR) / "src"; }
fs::path BenchDir() { return fs::path(ALPHRED_SOURCE_DIR) / "bench"; }

// The .h and .cc files under `dir` (src/ or bench/).
std::vector<fs::path> SourceFiles(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::exists(dir)) return files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".h" || ext == ".cc")) files.push_back(e.path());
  }
  return files;
}

// The production code and the benches: both are built from declared targets.
std::vector<fs::path> BuiltFiles() {
  std::vector<fs::path> files = SourceFiles(SrcDir());
  for (const fs::path& f : SourceFiles(BenchDir())) files.push_back(f);
  return files;
}

// The targets a file belongs to: those listing it, else (a header) the folder's library
// alphred_<folder>, else every target of the folder.
std::vector<std::string> OwnersOf(const std::map<std::string, Target>& targets, const std::string& folder,
                                  const std::string& name) {
  std::vector<std::string> owners;
  for (const auto& [t, info] : targets)
    if (info.folder == folder && info.sources.count(name)) owners.push_back(t);
  if (!owners.empty()) return owners;
  if (targets.count("alphred_" + folder)) return {"alphred_" + folder};
  for (const auto& [t, info] : targets)
    if (info.folder == folder) owners.push_back(t);
  return owners;
}

TEST(ModuleDeps, ManifestListsTheCoreTargets) {
  const auto targets = ReadManifest();
  for (const char* t : {"alphred_core", "alphred_model", "alphred_control", "alphred"})
    EXPECT_TRUE(targets.count(t)) << t << " missing from module_deps.tsv";
}

TEST(ModuleDeps, EveryIncludeNamesADeclaredDependency) {
  const auto targets = ReadManifest();
  std::set<std::string> folders;
  for (const auto& [t, info] : targets) folders.insert(info.folder);
  std::vector<std::string> violations;
  int checked = 0;
  for (const fs::path& file : BuiltFiles()) {
    const std::string folder = file.parent_path().filename().string();
    const std::vector<std::string> owners = OwnersOf(targets, folder, file.filename().string());
    if (owners.empty()) {
      violations.push_back(file.string() + ": belongs to no target");
      continue;
    }
    std::set<std::string> allowed{folder};
    for (const std::string& o : owners)
      for (const std::string& t : Closure(targets, o)) allowed.insert(targets.count(t) ? targets.at(t).folder : "");
    for (const std::string& inc : ProjectIncludes(file)) {
      const std::string::size_type slash = inc.find('/');
      if (slash == std::string::npos) continue;
      const std::string to = inc.substr(0, slash);
      if (!folders.count(to)) continue;   // a system or third-party header
      ++checked;
      if (!allowed.count(to))
        violations.push_back(fs::relative(file, ALPHRED_SOURCE_DIR).string() + " includes " + inc + " but " + owners[0] +
                             " does not link alphred::" + to);
    }
  }
  EXPECT_GT(checked, 100);
  for (const std::string& v : violations) ADD_FAILURE() << v;
}

TEST(ModuleDeps, RenderLinksNoPartOfTheStack) {
  const auto targets = ReadManifest();
  ASSERT_TRUE(targets.count("alphred_render"));
  for (const std::string& t : Closure(targets, "alphred_render"))
    for (const char* forbidden : {"alphred_control", "alphred_mpc", "alphred_qp", "alphred_plan", "alphred_runtime"})
      EXPECT_NE(t, forbidden) << "render links " << forbidden;
}

// The benches are bench/'s (issue 11 item 5): no source under src/ is a bench.
TEST(ModuleDeps, BenchesLiveInBench) {
  for (const fs::path& file : SourceFiles(SrcDir()))
    EXPECT_EQ(file.filename().string().find("bench"), std::string::npos)
        << fs::relative(file, ALPHRED_SOURCE_DIR).string() << " is a bench: it belongs in bench/";
  EXPECT_FALSE(SourceFiles(BenchDir()).empty()) << "bench/ holds the benches";
}

// Folders whose libraries are written ahead of their callers, each with the caller that is
// to come; an entry goes when that caller lands.
//   task: issue 13 item 3's estimators (clamp force, payload, mass, slip, scan), called by the
//         manipulation behaviours of issue 13 item 3's next part.
const std::set<std::string> kAwaitingCallers = {"task"};

// A header under src/ that nothing else under src/ includes serves only tests or benches,
// which belong in tests/testing or bench/ (an include from bench/ or tests/ does not count).
TEST(ModuleDeps, NoSourceFileServesOnlyTestsOrBenches) {
  std::map<std::string, int> included;   // "folder/name.h" -> includers other than its own .cc
  const std::vector<fs::path> files = SourceFiles(SrcDir());
  for (const fs::path& file : files) {
    const std::string self = file.parent_path().filename().string() + "/" + file.stem().string() + ".h";
    for (const std::string& inc : ProjectIncludes(file))
      if (inc != self) ++included[inc];
  }
  for (const fs::path& file : files) {
    if (file.extension() != ".h") continue;
    if (kAwaitingCallers.count(file.parent_path().filename().string())) continue;
    const std::string key = file.parent_path().filename().string() + "/" + file.filename().string();
    EXPECT_GT(included[key], 0) << "src/" << key << " is included by nothing under src/ but its own .cc";
  }
}

}  // namespace
