// mpyr: the MotionPyramid command-line program. Sub-commands live in apps/commands/, one per file.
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
  for (const auto& c : commands) out << "  " << c.name << " " << c.usage << "\n      " << c.summary << "\n";
}

// "(rank r of N) " in a data-parallel run, where every rank may report its own error.
std::string rank_label() {
  if (!mpyr::apps::world_is_parallel()) return "";
  const mpyr::nn::Communicator& world = mpyr::apps::world();
  return "(rank " + std::to_string(world.rank()) + " of " + std::to_string(world.size()) + ") ";
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty() || words[0] == "--help" || words[0] == "-h" || words[0] == "help") {
    print_help(words.empty() ? std::cerr : std::cout);
    return words.empty() ? 2 : 0;
  }
  // The longest registered name that prefixes the words wins ("bench physics" before "bench").
  const mpyr::cli::Command* chosen = nullptr;
  size_t chosen_words = 0;
  for (const auto& c : mpyr::cli::registry()) {
    std::istringstream name(c.name);
    std::string part;
    size_t n = 0;
    bool match = true;
    while (name >> part) {
      if (n >= words.size() || words[n] != part) { match = false; break; }
      ++n;
    }
    if (match && n > chosen_words) { chosen = &c; chosen_words = n; }
  }
  if (!chosen) {
    std::cerr << "mpyr: unknown command '" << words[0] << "'\n\n";
    print_help(std::cerr);
    return 2;
  }
  int status = 0;
  try {
    mpyr::cli::Args args(chosen->name, std::vector<std::string>(words.begin() + chosen_words, words.end()));
    status = chosen->run(args);
  } catch (const mpyr::cli::UsageError& e) {
    std::cerr << "mpyr " << rank_label() << e.what() << "\nusage: mpyr " << chosen->name << " " << chosen->usage << "\n";
    status = 2;
  } catch (const std::exception& e) {
    std::cerr << "mpyr " << rank_label() << chosen->name << ": error: " << e.what() << "\n";
    status = 1;
  }
  if (status != 0) mpyr::apps::abort_world_after_error(status);  // returns with one rank
  mpyr::apps::finish_world();
  return status;
}
