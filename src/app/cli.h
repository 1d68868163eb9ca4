// The command line through CLI11 (Debian's libcli11-dev). Every `alphred` command declares its
// arguments on its own CLI11 subcommand, in its own file, and main.cc parses once: so every
// command has the same --help, the same one-line errors with exit status 2 for an unknown
// option, a missing or empty value, or an option given where a value belongs (`--out --plots`).
//
// Adding a command `alphred foo`:
//   1. foo_command.{h,cc}: `CommandRunner SetUpFooCommand(CLI::App& sub)` declares the
//      options on `sub` (values into a struct it keeps alive in the returned function) and
//      returns the function that runs the command;
//   2. one line {"foo", "what it does", SetUpFooCommand} in kCommands (main.cc);
//   3. foo_command.cc in src/app/CMakeLists.txt.
#pragma once

#include <functional>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>

namespace alphred::app {

// Runs a parsed command. Exit status: 0 success, 1 run failure, 2 bad input.
using CommandRunner = std::function<int()>;

// One command of `alphred`: its name, its line in `alphred --help`, and its set-up (above).
struct Command {
  const char* name;
  const char* summary;
  CommandRunner (*set_up)(CLI::App& sub);
};

// The program with `commands` as subcommands: help formatted as "usage: alphred ..." first,
// every value option and positional guarded (GuardValues). Adds each command's runner to
// `runners`, in the order of `commands`.
struct Program {
  CLI::App app{"alphred: simulation and control of the quadruped ALPHRED-2", "alphred"};
  std::vector<std::pair<CLI::App*, CommandRunner>> runners;
};
void SetUpProgram(Program& program, const std::vector<Command>& commands);

// Every option of `app` and its subcommands that takes a value refuses an empty value, and a
// named option refuses a value that looks like an option ("-..." and not a number): CLI11
// would take `--out --plots` as the folder "--plots".
void GuardValues(CLI::App& app);

// Parses argv and runs the command given. --help anywhere prints that command's help to
// stdout (exit 0); a parse error prints one line to stderr,
//   alphred bench sim: unexpected argument '--bogus' (alphred bench sim --help)
// and exit 2; no command prints the program's help to stderr (exit 2).
int ParseAndRun(Program& program, int argc, char** argv);

// A validator for an integer option that must be positive.
CLI::Validator PositiveInteger();
// A positive integer of at most `max` (a count whose memory or time grows with it).
CLI::Validator PositiveIntegerAtMost(long long max);

}  // namespace alphred::app
