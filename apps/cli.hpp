// Command-line plumbing of the mpyr program: a registry of sub-commands and a small option parser
// that reports every bad option with its name and what was expected.
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace mpyr::cli {

// Thrown for bad command-line input; main prints the message and exits with status 2.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Options of one command: `--name value`, `--flag`, and positional arguments.
class Args {
 public:
  Args(std::string command, std::vector<std::string> words);

  const std::string& command() const { return command_; }
  const std::vector<std::string>& positional() const { return positional_; }
  // "mpyr <command> <words as given>", for provenance records (words are quoted when needed).
  std::string command_line() const;

  bool flag(const std::string& name);  // --name without value
  std::string get_string(const std::string& name, const std::string& fallback);
  std::optional<std::string> get_optional(const std::string& name);
  long get_int(const std::string& name, long fallback, long min_value, long max_value);
  double get_double(const std::string& name, double fallback, double min_value, double max_value);
  // A comma-separated list of numbers ("0,0.25,1"); fallback when the option is absent.
  std::vector<double> get_doubles(const std::string& name, const std::vector<double>& fallback);
  std::string get_choice(const std::string& name, const std::string& fallback,
                         const std::vector<std::string>& choices);
  // Call after reading every option: unknown options are an error naming them.
  void finish(size_t min_positional = 0, size_t max_positional = 0);

 private:
  std::string command_;
  std::vector<std::string> words_;
  std::vector<std::string> positional_;
  std::map<std::string, std::optional<std::string>> options_;
  std::map<std::string, bool> consumed_;
};

struct Command {
  std::string name;     // e.g. "bench physics"
  std::string usage;    // one line of options
  std::string summary;  // one line of what it does
  std::function<int(Args&)> run;
};

std::vector<Command>& registry();

// A static Registrar in a command's source file adds it to the registry.
struct Registrar {
  explicit Registrar(Command command) { registry().push_back(std::move(command)); }
};

}  // namespace mpyr::cli
