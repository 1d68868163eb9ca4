// The command line through CLI11 (Debian's libcli11-dev). Every `alphred` command declares its
// arguments on its own subcommand, in its own file, and main.cc parses once: so every command has
// the same --help, the same one-line errors with exit status 2 for an unknown option, a missing
// or empty value, or an option given where a value belongs (`--out --plots`).
//
// CLI11 is header-only and costs about 13 s of compile time per translation unit, so only
// cli.cc includes it (issue 11: CI time). The commands declare their arguments through the thin
// `Arguments` / `OptionRef` below, which forward to CLI11 one call each.
//
// Adding a command `alphred foo`:
//   1. foo_command.{h,cc}: `CommandRunner SetUpFooCommand(Arguments& sub)` declares the
//      options on `sub` (values into a struct it keeps alive in the returned function) and
//      returns the function that runs the command;
//   2. one line {"foo", "what it does", SetUpFooCommand} in kCommands (main.cc);
//   3. foo_command.cc in src/app/CMakeLists.txt.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace CLI {
class App;
class Option;
class Validator;
}  // namespace CLI

namespace alphred::app {

// A check of an option's value, run while parsing; its failure is the one-line error.
class ValueCheck {
 public:
  static ValueCheck Range(int min, int max);         // min <= v <= max, an integer
  static ValueCheck Range(double min, double max);   // min <= v <= max
  static ValueCheck PositiveNumber();                // v > 0
  static ValueCheck NonNegativeNumber();             // v >= 0
  static ValueCheck PositiveInteger();               // 0 < v <= 1e9, a whole number
  // A positive integer of at most `max` (a count whose memory or time grows with it).
  static ValueCheck PositiveIntegerAtMost(long long max);
  static ValueCheck OneOf(std::vector<std::string> values);
  // `problem(value)` is "" for a good value, else what is wrong with it.
  static ValueCheck Custom(std::function<std::string(const std::string& value)> problem);

  const CLI::Validator& validator() const { return *validator_; }

 private:
  explicit ValueCheck(std::shared_ptr<const CLI::Validator> v) : validator_(std::move(v)) {}
  std::shared_ptr<const CLI::Validator> validator_;
};

// One declared option, for chaining its properties.
class OptionRef {
 public:
  explicit OptionRef(CLI::Option* option) : option_(option) {}
  OptionRef& Required();
  OptionRef& TypeName(const std::string& name);   // "FILE.yaml", "S", "N" in --help
  OptionRef& Check(const ValueCheck& check);
  OptionRef& ShowDefault();                       // the value's default in --help
  OptionRef& Delimiter(char c);                   // a list option: "a,b,c"
  OptionRef& Expected(int count);                 // a list option of exactly `count` values

 private:
  CLI::Option* option_;
};

// A command's (or a part's) arguments: options, flags, subcommands and the help's footer.
// `name` is "--long", "--long,-s" or a positional's name.
class Arguments {
 public:
  explicit Arguments(CLI::App* app) : app_(app) {}
  // T is std::string, int, long long, double, std::vector<std::string> or std::vector<double>.
  template <class T>
  OptionRef Option(const std::string& name, T& value, const std::string& help);
  OptionRef Flag(const std::string& name, bool& value, const std::string& help);
  Arguments Subcommand(const std::string& name, const std::string& summary);
  void Footer(const std::string& text);
  bool parsed() const;   // after parsing: this (sub)command was given

 private:
  CLI::App* app_;
};

// Runs a parsed command. Exit status: 0 success, 1 run failure, 2 bad input.
using CommandRunner = std::function<int()>;

// One command of `alphred`: its name, its line in `alphred --help`, and its set-up (above).
struct Command {
  const char* name;
  const char* summary;
  CommandRunner (*set_up)(Arguments& sub);
};

// A program: `alphred` with its commands as subcommands, or a standalone tool (bench/*_bench).
class Program {
 public:
  Program(const std::string& description, const std::string& name);
  ~Program();
  Program(const Program&) = delete;
  Program& operator=(const Program&) = delete;

  Arguments arguments() { return Arguments(app_.get()); }   // the program's own options

 private:
  friend void SetUpProgram(Program& program, const std::vector<Command>& commands);
  friend int ParseAndRun(Program& program, int argc, char** argv);
  friend std::optional<int> ParseStandalone(Program& program, int argc, char** argv);
  std::unique_ptr<CLI::App> app_;
  std::vector<std::pair<CLI::App*, CommandRunner>> runners_;
};

// `commands` as the program's subcommands, help formatted as "usage: alphred ..." first, each
// command's runner kept in order. Every option that takes a value refuses an empty value, and a
// named option refuses a value that looks like an option ("-..." and not a number): CLI11
// would take `--out --plots` as the folder "--plots".
void SetUpProgram(Program& program, const std::vector<Command>& commands);

// Parses argv and runs the command given. --help anywhere prints that command's help to
// stdout (exit 0); a parse error prints one line to stderr,
//   alphred bench sim: unexpected argument '--bogus' (alphred bench sim --help)
// and exit 2; no command prints the program's help to stderr (exit 2).
int ParseAndRun(Program& program, int argc, char** argv);

// A standalone tool's parse (no subcommands): nullopt to go on, else the exit status to end
// with (0 after --help, which it printed; CLI11's message and its status for an error).
std::optional<int> ParseStandalone(Program& program, int argc, char** argv);

}  // namespace alphred::app
