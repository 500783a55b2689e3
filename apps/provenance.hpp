// Where a result came from: the source commit the program was built from (read from the source
// tree's git at run time, "-dirty" when tracked files differ, "unknown" without git) and the
// invocation log of a run directory (one line per train / resume: time, commit, command line).
#pragma once

#include <string>
#include <vector>

namespace mpyr::apps {

std::string source_commit();
// The CPU a result was measured on, from /proc/cpuinfo (its first processor's entries).
struct Machine {
  std::string cpu_model = "unknown";
  double cpu_mhz = 0.0;  // as /proc/cpuinfo reports it (under a hypervisor: the nominal clock)
  int logical_cpus = 0;
  bool avx512f = false;
};
Machine read_machine();
// For manifests: "<model name>, <N> logical CPUs", e.g. "AMD EPYC, 2 logical CPUs" ("unknown"
// where no model name can be read).
std::string machine_name();

struct Invocation {
  std::string time;  // UTC, ISO 8601
  std::string commit;
  std::string command;
};

// <dir>/invocations.tsv: appends one line for this invocation / reads them all (none when absent).
void append_invocation(const std::string& directory, const std::string& command_line);
std::vector<Invocation> read_invocations(const std::string& directory);
// The run's invocations as a JSON array, one object per line indented for a manifest.
std::string invocations_json(const std::string& directory);

}  // namespace mpyr::apps
