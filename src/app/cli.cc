#include "app/cli.h"

#include <charconv>
#include <cstdio>
#include <memory>
#include <new>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/config_error.h"

namespace alphred::app {
namespace {

// CLI11's help with the usage line first, as "usage: alphred run [OPTIONS] scenario", and the
// command's longer text (its footer) after the options.
class HelpFormatter : public CLI::Formatter {
 public:
  HelpFormatter() { label("Usage", "usage"); }
  std::string make_help(const CLI::App* app, std::string name, CLI::AppFormatMode mode) const override {
    if (mode == CLI::AppFormatMode::Sub) return make_expanded(app);
    return make_usage(app, name) + "\n" + make_description(app) + make_positionals(app) + make_groups(app, mode) +
           make_subcommands(app, mode) + "\n" + make_footer(app);
  }
};

bool IsNumber(const std::string& s) {
  double v = 0.0;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

void Guard(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    if (opt->get_type_size_max() == 0) continue;   // a flag: takes no value
    const bool named = opt->nonpositional();
    opt->check(CLI::Validator(
        [named](std::string& v) -> std::string {
          if (v.empty()) return "needs a value, got an empty one";
          if (named && v[0] == '-' && !IsNumber(v)) return "needs a value, got the option '" + v + "'";
          return "";
        },
        "", "value"));
  }
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) Guard(*sub);
}

// The command that was being parsed: "alphred bench sim".
const CLI::App* Deepest(const CLI::App& app, std::string* name) {
  *name += app.get_name();
  for (const CLI::App* sub : app.get_subcommands([](const CLI::App* s) { return s->parsed(); })) {
    *name += " ";
    return Deepest(*sub, name);
  }
  return &app;
}

// CLI11's message, except two in the words alphred always used: "unexpected argument 'X'"
// for CLI11's "The following argument was not expected: X", and "no X given" for a missing
// positional X ("X is required").
std::string Message(const CLI::App& command, const CLI::ParseError& e) {
  const std::string what = e.what();
  if (dynamic_cast<const CLI::ExtrasError*>(&e)) {
    const std::vector<std::string> extras = command.remaining(true);
    if (!extras.empty()) {
      std::string list;
      for (const std::string& a : extras) list += (list.empty() ? "'" : ", '") + a + "'";
      return (extras.size() == 1 ? "unexpected argument " : "unexpected arguments ") + list;
    }
  }
  const std::string suffix = " is required";
  if (dynamic_cast<const CLI::RequiredError*>(&e) && what.size() > suffix.size() &&
      what.compare(what.size() - suffix.size(), suffix.size(), suffix) == 0) {
    const std::string name = what.substr(0, what.size() - suffix.size());
    for (const CLI::Option* opt : command.get_options()) {
      if (opt->get_positional() && opt->get_name() == name) return "no " + name + " given";
    }
  }
  return what;
}

}  // namespace

ValueCheck ValueCheck::Range(int min, int max) { return ValueCheck(std::make_shared<CLI::Validator>(CLI::Range(min, max))); }
ValueCheck ValueCheck::Range(double min, double max) {
  return ValueCheck(std::make_shared<CLI::Validator>(CLI::Range(min, max)));
}
ValueCheck ValueCheck::PositiveNumber() { return ValueCheck(std::make_shared<CLI::Validator>(CLI::PositiveNumber)); }
ValueCheck ValueCheck::NonNegativeNumber() {
  return ValueCheck(std::make_shared<CLI::Validator>(CLI::NonNegativeNumber));
}

ValueCheck ValueCheck::PositiveInteger() {
  return ValueCheck(std::make_shared<CLI::Validator>(
      [](std::string& v) -> std::string {
        long long n = 0;
        const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
        if (ec != std::errc() || end != v.data() + v.size() || n <= 0 || n > 1000000000)
          return "expected a positive integer, got '" + v + "'";
        return "";
      },
      "N > 0", "positive integer"));
}

ValueCheck ValueCheck::PositiveIntegerAtMost(long long max) {
  return ValueCheck(std::make_shared<CLI::Validator>(
      [max](std::string& v) -> std::string {
        long long n = 0;
        const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), n);
        if (ec != std::errc() || end != v.data() + v.size() || n <= 0)
          return "expected a positive integer, got '" + v + "'";
        if (n > max) return "at most " + std::to_string(max) + ", got " + v;
        return "";
      },
      "0 < N <= " + std::to_string(max), "bounded positive integer"));
}

ValueCheck ValueCheck::OneOf(std::vector<std::string> values) {
  return ValueCheck(std::make_shared<CLI::Validator>(CLI::IsMember(std::move(values))));
}

ValueCheck ValueCheck::Custom(std::function<std::string(const std::string& value)> problem) {
  return ValueCheck(std::make_shared<CLI::Validator>(
      [problem = std::move(problem)](std::string& v) { return problem(v); }, "", ""));
}

OptionRef& OptionRef::Required() {
  option_->required();
  return *this;
}
OptionRef& OptionRef::TypeName(const std::string& name) {
  option_->type_name(name);
  return *this;
}
OptionRef& OptionRef::Check(const ValueCheck& check) {
  option_->check(check.validator());
  return *this;
}
OptionRef& OptionRef::ShowDefault() {
  option_->capture_default_str();
  return *this;
}
OptionRef& OptionRef::Delimiter(char c) {
  option_->delimiter(c);
  return *this;
}
OptionRef& OptionRef::Expected(int count) {
  option_->expected(count);
  return *this;
}

template <class T>
OptionRef Arguments::Option(const std::string& name, T& value, const std::string& help) {
  return OptionRef(app_->add_option(name, value, help));
}
template OptionRef Arguments::Option(const std::string&, std::string&, const std::string&);
template OptionRef Arguments::Option(const std::string&, int&, const std::string&);
template OptionRef Arguments::Option(const std::string&, long long&, const std::string&);
template OptionRef Arguments::Option(const std::string&, double&, const std::string&);
template OptionRef Arguments::Option(const std::string&, std::vector<std::string>&, const std::string&);
template OptionRef Arguments::Option(const std::string&, std::vector<double>&, const std::string&);

OptionRef Arguments::Flag(const std::string& name, bool& value, const std::string& help) {
  return OptionRef(app_->add_flag(name, value, help));
}
Arguments Arguments::Subcommand(const std::string& name, const std::string& summary) {
  return Arguments(app_->add_subcommand(name, summary));
}
void Arguments::Footer(const std::string& text) { app_->footer(text); }
bool Arguments::parsed() const { return app_->parsed(); }

Program::Program(const std::string& description, const std::string& name)
    : app_(std::make_unique<CLI::App>(description, name)) {}
Program::~Program() = default;

void SetUpProgram(Program& p, const std::vector<Command>& commands) {
  CLI::App& app = *p.app_;
  app.formatter(std::make_shared<HelpFormatter>());
  app.footer("`alphred <command> --help` for a command's options. Exit status: 0 success, 1 run\n"
               "failure, 2 bad input.");
  app.add_subcommand("help", "")->group("");   // `alphred help`: the same as --help
  for (const Command& c : commands) {
    CLI::App* sub = app.add_subcommand(c.name, c.summary);
    Arguments args(sub);
    p.runners_.emplace_back(sub, c.set_up(args));
  }
  Guard(app);
}

int ParseAndRun(Program& p, int argc, char** argv) {
  CLI::App& app = *p.app_;
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp&) {
    std::fputs(app.help().c_str(), stdout);   // the help of the command --help followed
    return 0;
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);   // --help-all, --version
    std::string name;
    const CLI::App* command = Deepest(app, &name);
    std::fprintf(stderr, "%s: %s (%s --help)\n", name.c_str(), Message(*command, e).c_str(), name.c_str());
    return 2;
  }
  for (auto& [sub, run] : p.runners_) {
    if (!sub->parsed()) continue;
    // Every command ends with one line and an exit status, never an abort (issue 15 item 5):
    // what a command does not catch itself is reported here.
    const std::string name = "alphred " + sub->get_name();
    try {
      return run();
    } catch (const ConfigError& e) {
      std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
      return 2;
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr, "%s: out of memory\n", name.c_str());
      return 1;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "%s: %s\n", name.c_str(), e.what());
      return 1;
    }
  }
  // The program's own help (App::help() would describe the `help` subcommand).
  const std::string help = app.get_formatter()->make_help(&app, app.get_name(), CLI::AppFormatMode::Normal);
  const bool asked = app.got_subcommand("help");
  std::fputs(help.c_str(), asked ? stdout : stderr);
  return asked ? 0 : 2;
}

std::optional<int> ParseStandalone(Program& p, int argc, char** argv) {
  CLI::App& app = *p.app_;
  Guard(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);   // --help: the help, 0; an error: CLI11's message, its status
  }
  return std::nullopt;
}

}  // namespace alphred::app
