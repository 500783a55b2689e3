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
#include <optional>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "nn/rank_checkpoint.hpp"
#include "rl/progress_bar.hpp"
#include "rl/stopwatch.hpp"

namespace mpyr::rl {

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void on_interrupt(int) { g_interrupted = 1; }

// Every rank calls it; rank 0 writes every rank's state into one file.
void save_checkpoint(const fs::path& directory, const Learner& learner, const RunTotals& totals,
                     nn::Communicator& communicator, const char* name = "checkpoint.ckpt") {
  nn::Checkpoint checkpoint;
  learner.save(checkpoint);
  nn::Checkpoint merged = nn::gather_rank_checkpoints(communicator, checkpoint);
  if (!communicator.is_root()) return;
  const double values[2] = {totals.wall_s, totals.env_steps};  // rank 0's, which it logs
  merged.put("run.totals", {2}, std::span<const double>(values, 2));
  merged.save(directory / name);  // atomic: temp file, fsync, rename
}

// This rank's part of <dir>/checkpoint.ckpt, which rank 0 reads and sends to every rank.
nn::Checkpoint load_checkpoint(const fs::path& path, nn::Communicator& communicator) {
  if (communicator.size() == 1) return nn::rank_checkpoint(nn::Checkpoint::load(path), 0, 1);
  std::vector<std::byte> bytes;
  if (communicator.is_root()) bytes = nn::Checkpoint::load(path).to_bytes();
  communicator.broadcast(bytes, 0);
  return nn::rank_checkpoint(nn::Checkpoint::from_bytes(bytes, path.string()), communicator.rank(),
                             communicator.size());
}

// Rank 0's `value` on every rank (decisions that lead to collectives must agree).
bool root_decides(bool value, nn::Communicator& communicator) {
  if (communicator.size() == 1) return value;
  std::vector<std::byte> byte = {std::byte{value ? uint8_t{1} : uint8_t{0}}};
  communicator.broadcast(byte, 0);
  return byte.at(0) != std::byte{0};
}

// Whether any rank was interrupted.
bool any_interrupted(nn::Communicator& communicator) {
  if (communicator.size() == 1) return g_interrupted != 0;
  const double local = g_interrupted ? 1.0 : 0.0;
  std::vector<double> all(static_cast<size_t>(communicator.size()));
  communicator.all_gather(std::span<const double>(&local, 1), all);
  for (const double flag : all)
    if (flag != 0.0) return true;
  return false;
}

}  // namespace

double best_score_so_far(const std::string& directory) {
  const fs::path path = fs::path(directory) / "best.json";
  std::ifstream in(path);
  if (!in) return -std::numeric_limits<double>::infinity();
  nlohmann::json best;
  try {
    best = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& error) {
    throw std::runtime_error(path.string() + ": expected the run's best evaluation as one JSON object, found text that is not JSON (" +
                             error.what() + ")");
  }
  const auto score = best.find("score");
  if (!best.is_object() || score == best.end()) return -std::numeric_limits<double>::infinity();
  if (!score->is_number())
    throw std::runtime_error(path.string() + ": expected \"score\" to be a number, found " + score->dump());
  return score->get<double>();
}

namespace {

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
  nn::Communicator& communicator =
      options.communicator ? *options.communicator : nn::single_process();
  const bool root = communicator.is_root(), parallel = communicator.size() > 1;
  const fs::path dir(options.directory);
  RunTotals totals;
  if (options.resume) {
    const nn::Checkpoint checkpoint = load_checkpoint(dir / "checkpoint.ckpt", communicator);
    learner.load(checkpoint);
    totals = load_run_totals(checkpoint);
    if (root)
      std::fprintf(stderr, "%s: resumed %s at iteration %lld\n", options.label.c_str(),
                   options.directory.c_str(), static_cast<long long>(learner.iterations()));
  }
  g_interrupted = 0;
  auto previous_handler = std::signal(SIGINT, on_interrupt);
  auto previous_usr1 = parallel ? std::signal(SIGUSR1, on_interrupt) : SIG_DFL;
  std::ofstream log;
  if (root) log = open_for_append(dir / "log.jsonl");
  const bool evaluating = options.evaluate_every > 0 && options.evaluate;
  std::ofstream eval_log;
  double best_score = root ? best_score_so_far(dir.string()) : 0.0;
  if (evaluating && root) eval_log = open_for_append(dir / "eval.jsonl");

  const int64_t start_iteration = learner.iterations();
  std::optional<ProgressBar> progress;
  if (root) progress.emplace(options.label, static_cast<long>(options.iterations - start_iteration));
  int64_t done = 0;
  bool interrupted = false;
  while (learner.iterations() < options.iterations && !interrupted) {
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
    if (root) log << "{" << line.members() << ", " << values.members() << "}\n" << std::flush;
    ++done;
    if (root) progress->update(static_cast<long>(done));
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
      if (root) eval_log << eval_line << "\n" << std::flush;
      if (root_decides(evaluation.score > best_score, communicator)) {
        best_score = evaluation.score;
        save_checkpoint(dir, learner, totals, communicator, "best.ckpt");
        if (root) {
          char score[64];
          std::snprintf(score, sizeof(score), ", \"score\": %.17g}", evaluation.score);
          std::ofstream(dir / "best.json.tmp")
              << eval_line.substr(0, eval_line.size() - 1) << score << "\n";
          fs::rename(dir / "best.json.tmp", dir / "best.json");
        }
      }
    }
    if (learner.iterations() % options.checkpoint_every == 0)
      save_checkpoint(dir, learner, totals, communicator);
    interrupted = any_interrupted(communicator);
  }
  save_checkpoint(dir, learner, totals, communicator);
  if (root) progress->finish();
  std::signal(SIGINT, previous_handler);
  if (parallel) std::signal(SIGUSR1, previous_usr1);
  if (interrupted && root) {
    std::fprintf(stderr,
                 "%s: interrupted at iteration %lld; checkpoint written, continue with --resume\n",
                 options.label.c_str(), static_cast<long long>(learner.iterations()));
  }
  return done;
}

}  // namespace mpyr::rl
