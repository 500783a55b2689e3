// Run directories and PPO training through the shared run loop.
#include "apps/training_run.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "apps/provenance.hpp"
#include "rl/ppo_learner.hpp"

namespace mpyr::apps {

namespace fs = std::filesystem;

int run_env_count(const std::string& directory) {
  const fs::path path = fs::path(directory) / "checkpoint.ckpt";
  if (!fs::exists(path)) return 0;
  const nn::Checkpoint checkpoint = nn::Checkpoint::load(path);
  return checkpoint.contains("env.episode_step") ? static_cast<int>(checkpoint.at("env.episode_step").shape.at(0)) : 0;
}

std::string prepare_run_directory(const TrainingRunOptions& options, const std::string& config_text) {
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

rl::PpoConfig prepare_run_directory(const TrainingRunOptions& options, const rl::PpoConfig& config) {
  const std::string text = prepare_run_directory(options, rl::to_string(config));
  if (!options.resume) return config;
  return rl::parse_ppo_config(text, (fs::path(options.directory) / "config.txt").string());
}

TrainingRunOptions parse_run_options(cli::Args& args, const std::string& label, long iterations) {
  TrainingRunOptions run;
  run.label = label;
  run.directory = args.get_string("out", "");
  if (const auto resume_dir = args.get_optional("resume")) {
    run.directory = *resume_dir;
    run.resume = true;
  }
  run.iterations = args.get_int("iterations", iterations, 1, 100000000);
  run.checkpoint_every = args.get_int("checkpoint-every", 10, 1, 100000000);
  return run;
}

TeacherOptions parse_run_env_options(cli::Args& args, const TrainingRunOptions& run, int default_envs) {
  const int run_envs = run.resume ? run_env_count(run.directory) : 0;
  const bool envs_given = args.get_optional("envs").has_value();
  TeacherOptions options = parse_teacher_options(args, run_envs > 0 ? run_envs : default_envs);
  if (envs_given && run_envs > 0 && options.envs != run_envs)
    throw cli::UsageError(run.label + ": " + run.directory + " steps " + std::to_string(run_envs) +
                          " envs; resume it without --envs or with --envs " + std::to_string(run_envs));
  return options;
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

rl::RunLoopOptions run_loop_options(const TrainingRunOptions& options) {
  rl::RunLoopOptions loop;
  loop.directory = options.directory;
  loop.resume = options.resume;
  loop.iterations = options.iterations;
  loop.checkpoint_every = options.checkpoint_every;
  loop.label = options.label;
  loop.evaluate_every = options.evaluate_every;
  loop.evaluate = options.evaluate;
  return loop;
}

long run_training(rl::HumanoidEnv& env, rl::Ppo& ppo, const TrainingRunOptions& options) {
  rl::PpoLearner learner(env, ppo, options.record_path, options.record_envs);
  return static_cast<long>(rl::run_loop(learner, run_loop_options(options)));
}

}  // namespace mpyr::apps
