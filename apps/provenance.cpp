// Provenance records: git commit of the source tree and a run directory's invocation log.
#include "apps/provenance.hpp"

#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

#include "apps/json_text.hpp"

namespace mpyr::apps {
namespace {

// Output of a shell command without its trailing newline; empty when it fails.
std::string capture(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  if (!pipe) return "";
  std::string out;
  std::array<char, 256> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe.get())) out += buffer.data();
  while (!out.empty() && (out.back() == '\n' || out.back() == '\r')) out.pop_back();
  return out;
}

std::string utc_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char text[32];
  std::strftime(text, sizeof(text), "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

}  // namespace

std::string source_commit() {
#ifdef MPYR_SOURCE_DIR
  const std::string git = "git -C '" + std::string(MPYR_SOURCE_DIR) + "' ";
  const std::string commit = capture(git + "rev-parse --short=12 HEAD 2>/dev/null");
  if (commit.empty()) return "unknown";
  const std::string changes = capture(git + "status --porcelain --untracked-files=no 2>/dev/null");
  return changes.empty() ? commit : commit + "-dirty";
#else
  return "unknown";
#endif
}

void append_invocation(const std::string& directory, const std::string& command_line) {
  const std::filesystem::path path = std::filesystem::path(directory) / "invocations.tsv";
  std::ofstream out(path, std::ios::app);
  if (!out) throw std::runtime_error(path.string() + ": cannot open for appending");
  out << utc_now() << '\t' << source_commit() << '\t' << command_line << '\n';
}

std::vector<Invocation> read_invocations(const std::string& directory) {
  std::vector<Invocation> result;
  std::ifstream in(std::filesystem::path(directory) / "invocations.tsv");
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream fields(line);
    Invocation inv;
    if (std::getline(fields, inv.time, '\t') && std::getline(fields, inv.commit, '\t') && std::getline(fields, inv.command))
      result.push_back(inv);
  }
  return result;
}

std::string invocations_json(const std::string& directory) {
  std::string out = "[";
  const std::vector<Invocation> invocations = read_invocations(directory);
  for (size_t i = 0; i < invocations.size(); ++i) {
    out += i ? ",\n    " : "\n    ";
    out += "{\"time\": " + json_string(invocations[i].time) + ", \"commit\": " + json_string(invocations[i].commit) +
           ", \"command\": " + json_string(invocations[i].command) + "}";
  }
  return out + "\n  ]";
}

Machine read_machine() {
  Machine machine;
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  bool first_model = true, first_mhz = true, first_flags = true;
  auto value_of = [](const std::string& l) {
    const size_t colon = l.find(':');
    if (colon == std::string::npos) return std::string();
    const size_t start = l.find_first_not_of(" \t", colon + 1);
    return start == std::string::npos ? std::string() : l.substr(start);
  };
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("processor", 0) == 0) ++machine.logical_cpus;
    if (line.rfind("model name", 0) == 0 && first_model) {
      machine.cpu_model = value_of(line);
      first_model = false;
    }
    if (line.rfind("cpu MHz", 0) == 0 && first_mhz) {
      machine.cpu_mhz = std::atof(value_of(line).c_str());
      first_mhz = false;
    }
    if (line.rfind("flags", 0) == 0 && first_flags) {
      std::istringstream flags(value_of(line));
      for (std::string flag; flags >> flag;) machine.avx512f = machine.avx512f || flag == "avx512f";
      first_flags = false;
    }
  }
  return machine;
}

std::string machine_name() {
  const Machine machine = read_machine();
  if (machine.cpu_model.empty() || machine.cpu_model == "unknown") return "unknown";
  return machine.cpu_model + ", " + std::to_string(machine.logical_cpus) + " logical CPUs";
}

}  // namespace mpyr::apps
