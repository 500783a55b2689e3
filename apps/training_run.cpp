// Training loop, logging and checkpointing.
#include "apps/training_run.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <stdexcept>

#include "apps/progress.hpp"
#include "apps/provenance.hpp"
#include "engine/trajectory.hpp"

namespace mpyr::apps {

namespace fs = std::filesystem;

namespace {

volatile std::sig_atomic_t g_interrupted = 0;
void on_interrupt(int) { g_interrupted = 1; }

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

void save_checkpoint(const fs::path& directory, const rl::HumanoidEnv& env, const rl::Ppo& ppo, const RunTotals& totals,
                     const char* name = "checkpoint.ckpt") {
  nn::Checkpoint checkpoint;
  ppo.save_learner(checkpoint);
  env.save(checkpoint, "env");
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
  return at == std::string::npos ? -std::numeric_limits<double>::infinity() : std::strtod(line.c_str() + at + 9, nullptr);
}

}  // namespace

int run_env_count(const std::string& directory) {
  const fs::path path = fs::path(directory) / "checkpoint.ckpt";
  if (!fs::exists(path)) return 0;
  const nn::Checkpoint checkpoint = nn::Checkpoint::load(path);
  return checkpoint.contains("env.episode_step") ? static_cast<int>(checkpoint.at("env.episode_step").shape.at(0)) : 0;
}

RunTotals load_run_totals(const nn::Checkpoint& checkpoint) {
  RunTotals totals;
  if (!checkpoint.contains("run.totals")) return totals;
  double values[2];
  checkpoint.get("run.totals", {2}, std::span<double>(values, 2));
  totals.wall_s = values[0];
  totals.env_steps = values[1];
  return totals;
}

rl::PpoConfig prepare_run_directory(const TrainingRunOptions& options, const rl::PpoConfig& config) {
  const fs::path dir(options.directory);
  const fs::path config_path = dir / "config.txt";
  if (options.resume) {
    if (!fs::exists(config_path)) {
      throw std::runtime_error(options.directory + ": not a run directory to resume (no config.txt)");
    }
    const rl::PpoConfig stored = rl::load_ppo_config(config_path.string());
    append_invocation(options.directory, options.command_line);
    return stored;
  }
  if (fs::exists(config_path)) {
    throw std::runtime_error(options.directory + ": holds a run already; use --resume to continue it or another --out");
  }
  fs::create_directories(dir);
  std::ofstream(config_path) << rl::to_string(config);
  append_invocation(options.directory, options.command_line);
  return config;
}

long run_training(rl::HumanoidEnv& env, rl::Ppo& ppo, const TrainingRunOptions& options) {
  const fs::path dir(options.directory);
  RunTotals totals;
  if (options.resume) {
    const nn::Checkpoint checkpoint = nn::Checkpoint::load(dir / "checkpoint.ckpt");
    ppo.load_learner(checkpoint);
    env.load(checkpoint, "env");
    ppo.resume(env.current());
    totals = load_run_totals(checkpoint);
    std::fprintf(stderr, "%s: resumed %s at iteration %lld\n", options.label.c_str(), options.directory.c_str(),
                 static_cast<long long>(ppo.iterations()));
  }
  g_interrupted = 0;
  auto previous_handler = std::signal(SIGINT, on_interrupt);
  std::ofstream log(dir / "log.jsonl", std::ios::app);
  if (!log) throw std::runtime_error((dir / "log.jsonl").string() + ": cannot open for appending");
  const bool evaluating = options.evaluate_every > 0 && options.evaluate;
  std::ofstream eval_log;
  double best_score = best_score_so_far(dir);
  if (evaluating) {
    eval_log.open(dir / "eval.jsonl", std::ios::app);
    if (!eval_log) throw std::runtime_error((dir / "eval.jsonl").string() + ": cannot open for appending");
  }

  const long start_iteration = ppo.iterations();
  ProgressBar progress(options.label, options.iterations - start_iteration);
  long done = 0;
  while (ppo.iterations() < options.iterations && !g_interrupted) {
    env.clear_episode_stats();
    const bool last = ppo.iterations() + 1 == options.iterations;
    std::unique_ptr<engine::TrajectoryRecorder> recorder;
    if (last && !options.record_path.empty()) {
      recorder = std::make_unique<engine::TrajectoryRecorder>(env.simulator().model(),
                                                              std::min(options.record_envs, env.num_envs()),
                                                              env.config().substeps * env.config().physics.timestep);
      env.set_recorder(recorder.get());
    }
    const double physics_before = env.physics_seconds(), task_before = env.task_seconds();
    auto t0 = std::chrono::steady_clock::now();
    ppo.collect_rollout(env);
    const double rollout_seconds = seconds_since(t0);
    if (recorder) {
      env.set_recorder(nullptr);
      recorder->write(options.record_path);
      std::fprintf(stderr, "%s: trajectory %s (last rollout, %d envs)\n", options.label.c_str(),
                   options.record_path.c_str(), recorder->trajectory().env_count);
    }
    t0 = std::chrono::steady_clock::now();
    const rl::PpoUpdateStats stats = ppo.update();
    const double update_seconds = seconds_since(t0);
    totals.wall_s += rollout_seconds + update_seconds;
    totals.env_steps += static_cast<double>(stats.env_steps);
    const double physics = env.physics_seconds() - physics_before, task = env.task_seconds() - task_before;
    const double inference = rollout_seconds - physics - task;
    const auto& episodes = env.episode_stats();
    const double steps = static_cast<double>(stats.env_steps);
    char line[1536];
    std::snprintf(line, sizeof(line),
                  "{\"iteration\": %lld, \"total_env_steps\": %.0f, \"wall_s\": %.1f, \"env_steps\": %.0f, "
                  "\"samples_per_s\": %.1f, \"simulation_s\": %.4f, "
                  "\"task_s\": %.4f, \"inference_s\": %.4f, \"update_s\": %.4f, \"mean_reward\": %.6f, "
                  "\"episodes\": %lld, \"mean_episode_length\": %.3f, \"mean_episode_return\": %.4f, "
                  "\"terminated\": %lld, \"truncated\": %lld, \"flagged\": %lld, \"success_rate\": %.4f, "
                  "\"policy_loss\": %.6g, \"value_loss\": %.6g, \"entropy\": %.6g, \"approx_kl\": %.6g, "
                  "\"clip_fraction\": %.4f, \"grad_norm\": %.6g, \"imitation_coef\": %.4g, \"imitation_loss\": %.6g, "
                  "\"imitation_rms\": %.5f, \"lr_factor\": %.4g}\n",
                  static_cast<long long>(ppo.iterations()), totals.env_steps, totals.wall_s, steps, steps / (rollout_seconds + update_seconds), physics,
                  task, inference, update_seconds, stats.mean_reward, static_cast<long long>(episodes.episodes),
                  episodes.episodes ? episodes.length_sum / episodes.episodes : 0.0,
                  episodes.episodes ? episodes.return_sum / episodes.episodes : 0.0,
                  static_cast<long long>(episodes.terminated), static_cast<long long>(episodes.truncated),
                  static_cast<long long>(episodes.flagged),
                  // episodes that ended without failing (clip end or episode cap) over all that ended
                  episodes.episodes ? static_cast<double>(episodes.truncated) / episodes.episodes : 0.0,
                  stats.loss.policy, stats.loss.value, stats.loss.entropy, stats.loss.approx_kl,
                  stats.loss.clip_fraction, stats.grad_norm, stats.imitation_coef, stats.imitation.loss,
                  stats.imitation.rms_error, stats.lr_factor);
    log << line << std::flush;
    ++done;
    progress.update(done);
    // evaluation first: it may change what the checkpoint holds (train teacher --focus-failures)
    if (evaluating && ppo.iterations() % options.evaluate_every == 0) {
      t0 = std::chrono::steady_clock::now();
      nn::Checkpoint policy;
      ppo.save_policy(policy);
      const TrainingRunOptions::Evaluation evaluation = options.evaluate(policy);
      char head[160];
      std::snprintf(head, sizeof(head), "{\"iteration\": %lld, \"total_env_steps\": %.0f, \"wall_s\": %.1f, \"eval_s\": %.2f, ",
                    static_cast<long long>(ppo.iterations()), totals.env_steps, totals.wall_s, seconds_since(t0));
      const std::string line = head + evaluation.json_members + "}";
      eval_log << line << "\n" << std::flush;
      if (evaluation.score > best_score) {
        best_score = evaluation.score;
        save_checkpoint(dir, env, ppo, totals, "best.ckpt");
        char score[64];
        std::snprintf(score, sizeof(score), ", \"score\": %.17g}", evaluation.score);
        std::ofstream(dir / "best.json.tmp") << line.substr(0, line.size() - 1) << score << "\n";
        fs::rename(dir / "best.json.tmp", dir / "best.json");
      }
    }
    if (ppo.iterations() % options.checkpoint_every == 0) save_checkpoint(dir, env, ppo, totals);
  }
  save_checkpoint(dir, env, ppo, totals);
  progress.finish();
  std::signal(SIGINT, previous_handler);
  if (g_interrupted) {
    std::fprintf(stderr, "%s: interrupted at iteration %lld; checkpoint written, continue with --resume\n",
                 options.label.c_str(), static_cast<long long>(ppo.iterations()));
  }
  return done;
}

}  // namespace mpyr::apps
