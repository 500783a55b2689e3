// mpyr: the MotionPyramid command-line program. Sub-commands live in apps/commands/, one per file;
// each declares its options on a CLI11 app (apps/cli.hpp), which also writes its --help.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iostream>
#include <sstream>
#include <string>

#include "apps/cli.hpp"
#include "apps/parallel.hpp"

namespace {

void print_help(std::ostream& out) {
  auto commands = mpyr::cli::registry();
  std::sort(commands.begin(), commands.end(),
            [](const auto& a, const auto& b) { return a.name < b.name; });
  out << "usage: mpyr <command> [options]\n\ncommands:\n";
  for (const auto& c : commands) out << "  " << c.name << "\n      " << c.summary << "\n";
  out << "\n`mpyr <command> --help` describes a command's options.\n";
}

// "(rank r of N) " in a data-parallel run, where every rank may report its own error.
std::string rank_label() {
  if (!mpyr::apps::world_is_parallel()) return "";
  const mpyr::nn::Communicator& world = mpyr::apps::world();
  return "(rank " + std::to_string(world.rank()) + " of " + std::to_string(world.size()) + ") ";
}

// The registered command whose name is the longest prefix of `words` ("bench physics" before
// "bench"), and how many words its name takes; null when none is.
const mpyr::cli::Command* find_command(const std::vector<std::string>& words, size_t& name_words) {
  const mpyr::cli::Command* chosen = nullptr;
  name_words = 0;
  for (const auto& c : mpyr::cli::registry()) {
    std::istringstream name(c.name);
    std::string part;
    size_t n = 0;
    bool match = true;
    while (name >> part) {
      if (n >= words.size() || words[n] != part) {
        match = false;
        break;
      }
      ++n;
    }
    if (match && n > name_words) {
      chosen = &c;
      name_words = n;
    }
  }
  return chosen;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> words(argv + 1, argv + argc);
  const bool help_word = !words.empty() && words[0] == "help";
  if (words.empty() || words[0] == "--help" || words[0] == "-h" ||
      (help_word && words.size() == 1)) {
    print_help(words.empty() ? std::cerr : std::cout);
    return words.empty() ? 2 : 0;
  }
  if (help_word) {  // `mpyr help <command>`: the command's --help
    words.erase(words.begin());
    words.push_back("--help");
  }
  size_t name_words = 0;
  const mpyr::cli::Command* chosen = find_command(words, name_words);
  if (!chosen) {
    std::cerr << "mpyr: unknown command '" << words[0] << "'\n\n";
    print_help(std::cerr);
    return 2;
  }
  mpyr::cli::Invocation call;
  call.command = chosen->name;
  call.words.assign(words.begin() + static_cast<std::ptrdiff_t>(name_words), words.end());
  std::string program = "mpyr ";
  program += chosen->name;
  CLI::App app(chosen->summary, program);
  int status = 0;
  try {
    const mpyr::cli::Run run = chosen->setup(app);
    if (mpyr::cli::parse(app, chosen->name, call.words)) {
      std::cout << mpyr::cli::help(app);
    } else {
      call.app = &app;
      status = run(call);
    }
  } catch (const mpyr::cli::UsageError& e) {
    std::cerr << "mpyr " << rank_label() << e.what() << "\n"
              << mpyr::cli::usage(app) << " (`mpyr " << chosen->name
              << " --help` describes the options)\n";
    status = 2;
  } catch (const std::exception& e) {
    std::cerr << "mpyr " << rank_label() << chosen->name << ": error: " << e.what() << "\n";
    status = 1;
  }
  if (status != 0) mpyr::apps::abort_world_after_error(status);  // returns with one rank
  mpyr::apps::finish_world();
  return status;
}
