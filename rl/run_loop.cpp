// The run loop: iterations, JSONL log, evaluation, best and periodic checkpoints, SIGINT.
#include "rl/run_loop.hpp"

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <stdexcept>

#include "rl/progress_bar.hpp"
#include "rl/stopwatch.hpp"

namespace mpyr::rl {

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void on_interrupt(int) { g_interrupted = 1; }

void save_checkpoint(const fs::path& directory, const Learner& learner, const RunTotals& totals,
                     const char* name = "checkpoint.ckpt") {
  nn::Checkpoint checkpoint;
  learner.save(checkpoint);
  const double values[2] = {totals.wall_s, totals.env_steps};
  checkpoint.put("run.totals", {2}, std::span<const double>(values, 2));
  checkpoint.save(directory / name);  // atomic: temp file, fsync, rename
}

// The score of the run's best evaluation so far: the "score" member of <dir>/best.json.
double best_score_so_far(const fs::path& directory) {
  std::ifstream in(directory / "best.json");
  std::string line;
  if (!std::getline(in, line)) return -std::numeric_limits<double>::infinity();
  const size_t at = line.rfind("\"score\": ");
  return at == std::string::npos ? -std::numeric_limits<double>::infinity()
                                 : std::strtod(line.c_str() + at + 9, nullptr);
}

std::ofstream open_for_append(const fs::path& path) {
  std::ofstream out(path, std::ios::app);
  if (!out) throw std::runtime_error(path.string() + ": cannot open for appending");
  return out;
}

}  // namespace

LogLine& LogLine::add(std::string_view name, double value, const char* format) {
  char number[64];
  if (std::isfinite(value)) {
    std::snprintf(number, sizeof(number), format, value);
  } else {
    std::snprintf(number, sizeof(number), "null");
  }
  if (!members_.empty()) members_ += ", ";
  members_ += "\"";
  members_ += name;
  members_ += "\": ";
  members_ += number;
  return *this;
}

LogLine& LogLine::add_count(std::string_view name, int64_t value) {
  return add(name, static_cast<double>(value), "%.0f");
}

std::string LogLine::json() const { return "{" + members_ + "}"; }

RunTotals load_run_totals(const nn::Checkpoint& checkpoint) {
  RunTotals totals;
  if (!checkpoint.contains("run.totals")) return totals;
  double values[2];
  checkpoint.get("run.totals", {2}, std::span<double>(values, 2));
  totals.wall_s = values[0];
  totals.env_steps = values[1];
  return totals;
}

int64_t run_loop(Learner& learner, const RunLoopOptions& options) {
  const fs::path dir(options.directory);
  RunTotals totals;
  if (options.resume) {
    const nn::Checkpoint checkpoint = nn::Checkpoint::load(dir / "checkpoint.ckpt");
    learner.load(checkpoint);
    totals = load_run_totals(checkpoint);
    std::fprintf(stderr, "%s: resumed %s at iteration %lld\n", options.label.c_str(),
                 options.directory.c_str(), static_cast<long long>(learner.iterations()));
  }
  g_interrupted = 0;
  auto previous_handler = std::signal(SIGINT, on_interrupt);
  std::ofstream log = open_for_append(dir / "log.jsonl");
  const bool evaluating = options.evaluate_every > 0 && options.evaluate;
  std::ofstream eval_log;
  double best_score = best_score_so_far(dir);
  if (evaluating) eval_log = open_for_append(dir / "eval.jsonl");

  const int64_t start_iteration = learner.iterations();
  ProgressBar progress(options.label, static_cast<long>(options.iterations - start_iteration));
  int64_t done = 0;
  while (learner.iterations() < options.iterations && !g_interrupted) {
    const bool last = learner.iterations() + 1 == options.iterations;
    LogLine values;
    const IterationResult result = learner.iterate(values, last);
    totals.wall_s += result.seconds;
    totals.env_steps += static_cast<double>(result.env_steps);
    LogLine line;
    line.add_count("iteration", learner.iterations())
        .add("total_env_steps", totals.env_steps, "%.0f")
        .add("wall_s", totals.wall_s, "%.1f")
        .add("env_steps", static_cast<double>(result.env_steps), "%.0f")
        .add("samples_per_s", result.seconds > 0 ? result.env_steps / result.seconds : 0.0, "%.1f");
    log << "{" << line.members() << ", " << values.members() << "}\n" << std::flush;
    ++done;
    progress.update(static_cast<long>(done));
    // evaluation first: it may change what the checkpoint holds (train teacher --focus-failures)
    if (evaluating && learner.iterations() % options.evaluate_every == 0) {
      const auto t0 = std::chrono::steady_clock::now();
      nn::Checkpoint policy;
      learner.save_policy(policy);
      const RunLoopOptions::Evaluation evaluation = options.evaluate(policy);
      char head[160];
      std::snprintf(
          head, sizeof(head),
          "{\"iteration\": %lld, \"total_env_steps\": %.0f, \"wall_s\": %.1f, \"eval_s\": %.2f, ",
          static_cast<long long>(learner.iterations()), totals.env_steps, totals.wall_s,
          seconds_since(t0));
      const std::string eval_line = head + evaluation.json_members + "}";
      eval_log << eval_line << "\n" << std::flush;
      if (evaluation.score > best_score) {
        best_score = evaluation.score;
        save_checkpoint(dir, learner, totals, "best.ckpt");
        char score[64];
        std::snprintf(score, sizeof(score), ", \"score\": %.17g}", evaluation.score);
        std::ofstream(dir / "best.json.tmp")
            << eval_line.substr(0, eval_line.size() - 1) << score << "\n";
        fs::rename(dir / "best.json.tmp", dir / "best.json");
      }
    }
    if (learner.iterations() % options.checkpoint_every == 0) save_checkpoint(dir, learner, totals);
  }
  save_checkpoint(dir, learner, totals);
  progress.finish();
  std::signal(SIGINT, previous_handler);
  if (g_interrupted) {
    std::fprintf(stderr,
                 "%s: interrupted at iteration %lld; checkpoint written, continue with --resume\n",
                 options.label.c_str(), static_cast<long long>(learner.iterations()));
  }
  return done;
}

}  // namespace mpyr::rl
