// Run directories and PPO training through the shared run loop.
#include "apps/training_run.hpp"

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "apps/provenance.hpp"
#include "nn/rank_checkpoint.hpp"
#include "rl/gaussian_policy.hpp"
#include "rl/ppo_learner.hpp"

namespace mpyr::apps {

namespace fs = std::filesystem;

RunShape run_shape(const std::string& directory) {
  const fs::path path = fs::path(directory) / "checkpoint.ckpt";
  if (!fs::exists(path)) return {};
  const nn::Checkpoint checkpoint = nn::Checkpoint::load(path);
  RunShape shape;
  shape.ranks = nn::checkpoint_ranks(checkpoint);
  const std::string name = "env.episode_step";
  if (!checkpoint.contains(name)) return shape;
  for (int r = 0; r < shape.ranks; ++r) {  // a rank's copy only where it differs from rank 0's
    const std::string own = nn::rank_tensor_name(r, name);
    shape.envs += static_cast<int>(checkpoint.at(checkpoint.contains(own) ? own : name).shape.at(0));
  }
  return shape;
}

int run_env_count(const std::string& directory) { return run_shape(directory).envs; }

namespace {

// `make` on rank 0; its result, or its error as a std::runtime_error, on every rank.
std::string on_root(nn::Communicator* communicator, const std::function<std::string()>& make) {
  if (!communicator || communicator->size() == 1) return make();
  std::string text;
  bool failed = false;
  if (communicator->is_root()) {
    try {
      text = make();
    } catch (const std::exception& error) {
      text = error.what();
      failed = true;
    }
  }
  std::vector<std::byte> bytes(1 + text.size());
  bytes[0] = std::byte{failed ? uint8_t{1} : uint8_t{0}};
  std::memcpy(bytes.data() + 1, text.data(), text.size());
  communicator->broadcast(bytes, 0);
  text.assign(reinterpret_cast<const char*>(bytes.data()) + 1, bytes.size() - 1);
  if (bytes[0] != std::byte{0}) throw std::runtime_error(text);
  return text;
}

// What rank 0 does: the directory's config.txt and invocations.tsv.
std::string prepare_run_directory_here(const TrainingRunOptions& options, const std::string& config_text) {
  const fs::path dir(options.directory);
  const fs::path config_path = dir / "config.txt";
  if (options.resume) {
    if (!fs::exists(config_path)) {
      throw std::runtime_error(options.directory + ": not a run directory to resume (no config.txt)");
    }
    std::ifstream in(config_path);
    std::stringstream text;
    text << in.rdbuf();
    append_invocation(options.directory, options.command_line);
    return text.str();
  }
  if (fs::exists(config_path)) {
    throw std::runtime_error(options.directory + ": holds a run already; use --resume to continue it or another --out");
  }
  fs::create_directories(dir);
  std::ofstream(config_path) << config_text;
  append_invocation(options.directory, options.command_line);
  return config_text;
}

}  // namespace

std::string prepare_run_directory(const TrainingRunOptions& options, const std::string& config_text) {
  return on_root(options.communicator, [&] { return prepare_run_directory_here(options, config_text); });
}

rl::PpoConfig prepare_run_directory(const TrainingRunOptions& options, const rl::PpoConfig& config) {
  const std::string text = prepare_run_directory(options, rl::to_string(config));
  if (!options.resume) return config;
  return rl::parse_ppo_config(text, (fs::path(options.directory) / "config.txt").string());
}

void add_run_options(CLI::App& app, TrainingRunOptions& run, const std::string& label,
                     long iterations) {
  run.label = label;
  run.iterations = iterations;
  cli::add_string(app, "out", run.directory, "the new run's directory", "DIR");
  cli::add_text(
      app, "resume",
      [&run](const std::string& directory) {
        run.directory = directory;
        run.resume = true;
      },
      "continue the run in DIR (its settings are the stored ones)", "DIR");
  cli::add_int(app, "iterations", run.iterations, 1, 100000000,
               "iterations in all, those of a resumed run's earlier calls included");
  cli::add_int(app, "checkpoint-every", run.checkpoint_every, 1, 100000000,
               "iterations between checkpoints");
}

void finish_run_env_options(const cli::Invocation& call, const TrainingRunOptions& run,
                            TeacherOptions& options) {
  const RunShape shape = run.resume ? run_shape(run.directory) : RunShape{};
  const int run_envs = shape.envs;
  const int ranks = run.communicator ? run.communicator->size() : 1;
  if (shape.ranks > 0 && shape.ranks != ranks)
    throw cli::UsageError(run.label + ": " + run.directory + " was trained by " + std::to_string(shape.ranks) +
                          " rank(s); resume it with " +
                          (shape.ranks == 1 ? std::string("one process (no mpirun, or mpirun -np 1)")
                                            : "mpirun -np " + std::to_string(shape.ranks)) +
                          ", not " + std::to_string(ranks));
  if (run_envs > 0) {
    if (!call.given("envs")) options.envs = run_envs;
    if (options.envs != run_envs)
      throw cli::UsageError(
          run.label + ": " + run.directory + " steps " + std::to_string(run_envs) +
          " envs; resume it without --envs or with --envs " + std::to_string(run_envs));
  }
  finish_teacher_options(options);
}

std::vector<std::string> copy_run_logs(const std::string& run_dir, const std::string& out_dir, const std::string& prefix,
                                       const std::string& command) {
  namespace fs = std::filesystem;
  std::vector<std::string> copied;
  const std::string stem = prefix.empty() ? "" : prefix + ".";
  for (const auto& [from, to] : {std::pair<std::string, std::string>{"log.jsonl", "log.jsonl"}, {"eval.jsonl", "evals.jsonl"}}) {
    const fs::path source = fs::path(run_dir) / from;
    if (!fs::exists(source)) {
      std::fprintf(stderr, "%s: %s has no %s; not copied\n", command.c_str(), run_dir.c_str(), from.c_str());
      continue;
    }
    fs::copy_file(source, fs::path(out_dir) / (stem + to), fs::copy_options::overwrite_existing);
    copied.push_back(stem + to);
  }
  return copied;
}

double export_policy_checkpoint(const nn::Checkpoint& learner, const std::string& out_dir) {
  const rl::GaussianPolicy trained = rl::GaussianPolicy::load(learner);
  double iteration = 0.0;
  learner.get("ppo.iteration", {1}, std::span<double>(&iteration, 1));
  std::filesystem::create_directories(out_dir);
  nn::Checkpoint policy;
  trained.save(policy);
  policy.put("ppo.iteration", {1}, std::span<const double>(&iteration, 1));
  policy.save(std::filesystem::path(out_dir) / "policy.ckpt");
  return iteration;
}

rl::RunLoopOptions run_loop_options(const TrainingRunOptions& options) {
  rl::RunLoopOptions loop;
  loop.directory = options.directory;
  loop.resume = options.resume;
  loop.iterations = options.iterations;
  loop.checkpoint_every = options.checkpoint_every;
  loop.label = options.label;
  loop.evaluate_every = options.evaluate_every;
  loop.evaluate = options.evaluate;
  loop.communicator = options.communicator;
  return loop;
}

long run_training(rl::HumanoidEnv& env, rl::Ppo& ppo, const TrainingRunOptions& options) {
  rl::PpoLearner learner(env, ppo, options.record_path, options.record_envs);
  return static_cast<long>(rl::run_loop(learner, run_loop_options(options)));
}

}  // namespace mpyr::apps
