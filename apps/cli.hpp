// Command-line plumbing of the mpyr program: a registry of sub-commands, each declaring its options
// on a CLI11 app (CLI::App: generated `--help`, `--name value` and `--name=value`), and the option
// kinds the commands share, whose errors name the option and what was expected. Only cli.cpp and
// main.cpp see CLI11 itself; the commands and the Python module declare through these functions.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace mpyr::cli {

// Thrown for bad command-line input; main prints the message and exits with status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// What a command's run sees of its invocation.
struct Invocation {
  std::string command;             // "train pyramid"
  std::vector<std::string> words;  // the words after the command's name, as given
  const CLI::App* app = nullptr;   // the command's options, parsed from `words`
  // "mpyr <command> <words as given>", for provenance records (words are quoted when needed).
  std::string command_line() const;
  // Whether --name was given (not just defaulted).
  bool given(const std::string& name) const;
};

// Runs a command once its options are parsed; returns the exit status.
using Run = std::function<int(const Invocation&)>;

struct Command {
  std::string name;     // e.g. "bench physics"
  std::string summary;  // one line of what it does
  // Declares the command's options on `app` (bound to state that the returned Run shares) before
  // the words are parsed; the Run runs after a parse without errors.
  std::function<Run(CLI::App& app)> setup;
};

std::vector<Command>& registry();

// A static Registrar in a command's source file adds it to the registry.
struct Registrar {
  explicit Registrar(Command command) { registry().push_back(std::move(command)); }
};

// Option declarations. Each declares --NAME with a one-line description; `target` holds the
// default (shown in the help) and receives the parsed value. Every option may be given once
// ("option --NAME given twice" otherwise); a value option takes the next word or `=value`, not a
// word that starts with "--" ("option --NAME expects a value").

// --NAME alone sets target to true, or calls on_given ("option --NAME takes no value" for
// --NAME=value).
CLI::Option* add_flag(CLI::App& app, const std::string& name, bool& target,
                      const std::string& help);
CLI::Option* add_flag(CLI::App& app, const std::string& name, std::function<void()> on_given,
                      const std::string& help);
// Any text; `metavar` names it in the help (FILE, DIR, ...). The default is shown when non-empty.
CLI::Option* add_string(CLI::App& app, const std::string& name, std::string& target,
                        const std::string& help, const std::string& metavar = "TEXT");
// Text without a default: target stays empty unless the option is given.
CLI::Option* add_optional(CLI::App& app, const std::string& name,
                          std::optional<std::string>& target, const std::string& help,
                          const std::string& metavar = "TEXT");
// Text handed to `set` when the option is given.
CLI::Option* add_text(CLI::App& app, const std::string& name,
                      std::function<void(const std::string&)> set, const std::string& help,
                      const std::string& metavar = "TEXT");
// A base-10 integer in [min, max] ("expects an integer in [MIN, MAX], got 'V'").
CLI::Option* add_integer(CLI::App& app, const std::string& name, long current, long min, long max,
                         const std::string& help, std::function<void(long)> set);
template <class Int>
CLI::Option* add_int(CLI::App& app, const std::string& name, Int& target, long min, long max,
                     const std::string& help) {
  return add_integer(app, name, static_cast<long>(target), min, max, help,
                     [&target](long value) { target = static_cast<Int>(value); });
}
// A number in [min, max] ("expects a number in [MIN, MAX], got 'V'").
CLI::Option* add_number(CLI::App& app, const std::string& name, double& target, double min,
                        double max, const std::string& help);
// Comma-separated numbers ("0,0.25,1"; "expects comma-separated numbers, got 'X' in 'V'").
CLI::Option* add_numbers(CLI::App& app, const std::string& name, std::vector<double>& target,
                         const std::string& help);
// One of `choices` ("expects one of a|b|c, got 'V'").
CLI::Option* add_choice(CLI::App& app, const std::string& name, std::string& target,
                        const std::vector<std::string>& choices, const std::string& help);
// The positional arguments, named `name` in the help: between min_count and max_count of them
// ("expected N positional argument(s), got M"; a command without this takes none).
CLI::Option* add_positionals(CLI::App& app, const std::string& name,
                             std::vector<std::string>& target, size_t min_count, size_t max_count,
                             const std::string& help);
// What the help says of the option's default, where the value bound is not it ("the run's").
CLI::Option* default_text(CLI::Option* option, const std::string& text);

// Parses `words` (the words after the command's name) into the options declared on `app`.
// Returns true when they ask for help (-h, --help): the command does not run then, and help(app)
// is the text.
// Bad words throw UsageError, prefixed with `command`.
bool parse(CLI::App& app, const std::string& command, const std::vector<std::string>& words);
// The generated help of `app` (usage line, summary, every option with its description and
// default), and its one-line usage.
std::string help(const CLI::App& app);
std::string usage(const CLI::App& app);
// The commands' options outside the program (the Python module): declares them on a fresh app
// (without --help), parses `words` into them and throws UsageError as parse does.
void parse_words(const std::string& command, const std::vector<std::string>& words,
                 const std::function<void(CLI::App&)>& declare);

}  // namespace mpyr::cli
