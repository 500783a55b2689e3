// `mpyr train teacher`: PPO on the motion-tracking task over the bundled (or given) motion set —
// the paper's teacher (PHC-style). Run directory, JSONL log, checkpoints and --resume as in
// apps/training_run.hpp; every --eval-every iterations the tracking evaluation of `mpyr eval
// tracking` (both failure rules) goes to <run>/eval.jsonl. With --focus-failures each evaluation
// also sets the clip weights of episode starts, PHC's hard-negative mining: a clip the policy fails
// under PHC's rule weighs kFailedClipWeight, a tracked one kTrackedClipWeight.
#include <cstdio>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "apps/cli.hpp"
#include "apps/parallel.hpp"
#include "apps/teacher_setup.hpp"
#include "apps/tracking_eval.hpp"
#include "apps/training_run.hpp"
#include "rl/env_shard.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::apps {
namespace {

constexpr double kTrackedClipWeight = 0.25, kFailedClipWeight = 1.25;

// The periodic evaluation of a training run: the overall figures under both failure rules, the
// score that picks best.ckpt (most clips tracked under PHC's rule, then the smaller position
// error) and, when focusing on failures, the clip weights of the next episode starts. A run that
// focused once keeps focusing when resumed: its checkpoint holds the weights.
// With a held-out split, "phc" and "strict" are the training clips' rows (the score and the
// focusing look at those alone) and "phc_held_out" / "strict_held_out" the held-out clips'.
TrainingRunOptions::Evaluation evaluate_and_focus(const nn::Checkpoint& policy, const rl::PpoConfig& config,
                                                  const rl::TrackingEvaluator& evaluator, rl::TrackingTask& task,
                                                  bool focus_failures) {
  TrainingRunOptions::Evaluation result;
  std::vector<double> weights;
  for (const FailureRule rule : {FailureRule::Phc, FailureRule::Strict}) {
    const TrackingEvaluation all = evaluate_policy(evaluator, policy, config.matmul_precision, rule);
    const TrackingEvaluation evaluation =
        append_eval_rows(all, task.config().held_out_clips, rl::failure_rule_name(rule), result.json_members);
    if (rule != FailureRule::Phc) continue;
    result.score = evaluation.success_rate - 1e-6 * evaluation.g_mpjpe_mm;
    for (const ClipTracking& clip : all.clips)  // held-out clips are never drawn, whatever their weight
      weights.push_back(clip.success ? kTrackedClipWeight : kFailedClipWeight);
  }
  if (focus_failures || !task.clip_weights().empty()) {
    task.set_clip_weights(weights);
    result.json_members += ", \"clip_weights\": [";
    for (size_t c = 0; c < weights.size(); ++c) {
      char weight[32];
      std::snprintf(weight, sizeof(weight), "%s%.2f", c ? ", " : "", weights[c]);
      result.json_members += weight;
    }
    result.json_members += "]";
  }
  return result;
}

struct TeacherRunOptions {
  TrainingRunOptions run;
  std::optional<std::string> config, init_policy;
  bool focus_failures = false;
  rl::StartPerturbation perturbation;
  rl::ReferenceSwitchConfig switches;
  TeacherOptions teacher;
};

int train_teacher(TeacherRunOptions& o, const cli::Invocation& call) {
  TrainingRunOptions& run = o.run;
  nn::Communicator& ranks = world();
  run.communicator = &ranks;
  const auto& config_file = o.config;
  const bool focus_failures = o.focus_failures;
  const bool perturbed_given = call.given("perturbed-starts");
  const rl::StartPerturbation& perturbation = o.perturbation;
  const bool switches_given = call.given("switches");
  const rl::ReferenceSwitchConfig& switches = o.switches;
  const auto& init_policy = o.init_policy;
  TeacherOptions& options = o.teacher;
  finish_run_env_options(call, run, options);
  if (run.directory.empty()) throw cli::UsageError("train teacher: give --out DIR (new run) or --resume DIR");
  if (run.resume && (perturbed_given || switches_given || init_policy))
    throw cli::UsageError("train teacher: --perturbed-starts, --switches and --init-policy start a new run; a resumed run "
                          "keeps its checkpoint's start perturbation, switches and policy");
  if (focus_failures && run.evaluate_every == 0)
    throw cli::UsageError("train teacher: --focus-failures takes its clip weights from the evaluations; give --eval-every K > 0");

  rl::PpoConfig config;
  config.seed = options.engine.seed;
  if (config_file) config = rl::load_ppo_config(*config_file, config);
  run.command_line = call.command_line();
  config = prepare_run_directory(run, config);

  const engine::Model model = load_model(options.engine);
  auto motions = load_motions(options.motions, model);
  const rl::EnvShard shard = rl::env_shard(options.envs, ranks.rank(), ranks.size());
  rl::TrackingTaskConfig task_config;
  task_config.seed = config.seed;
  task_config.first_env = static_cast<uint64_t>(shard.first);
  task_config.held_out_clips = held_out_clips(options, *motions);
  task_config.perturbation = perturbation;
  task_config.switches = switches;
  auto task = std::make_shared<rl::TrackingTask>(model, motions, task_config);
  rl::HumanoidEnv env(model, tracking_env_config(options, shard.count), task);
  rl::Ppo ppo(env.obs_dim(), env.action_dim(), shard.count, config, ranks);
  if (init_policy) {
    try {
      ppo.start_from_policy(nn::Checkpoint::load(*init_policy));
    } catch (const std::exception& error) {
      throw std::runtime_error("train teacher: --init-policy " + *init_policy + ": " + error.what() +
                               " (the policy must have this run's network shapes and observation size)");
    }
  }
  const rl::TrackingEvaluator evaluator = make_tracking_evaluator(options, config.seed, motions);
  run.evaluate = [&](const nn::Checkpoint& policy) {
    return evaluate_and_focus(policy, config, evaluator, *task, focus_failures);
  };
  print_ranks("train teacher", ranks, options.envs);
  if (ranks.is_root())
    std::fprintf(stderr, "train teacher: %d envs, %d clips (%zu held out%s%s), obs %d, actions %d, gain scale %.2f, %d threads\n",
               options.envs, motions->clip_count(), task_config.held_out_clips.size(),
               options.held_out.empty() ? "" : ": ", options.held_out.c_str(), env.obs_dim(), env.action_dim(),
               options.engine.config.gain_scale, options.engine.threads);
  if (switches.share > 0.0 && ranks.is_root())
    std::fprintf(stderr, "train teacher: %.0f %% of episodes switch clip every %d-%d control steps\n", 100.0 * switches.share,
                 switches.earliest_step, switches.latest_step);
  if (perturbation.share > 0.0 && ranks.is_root())
    std::fprintf(stderr, "train teacher: %.0f %% of episodes start perturbed (hinges +N(0, %.2f rad), +N(0, %.2f rad/s), push <= %.2f m/s)\n",
                 100.0 * perturbation.share, perturbation.hinge_sigma, perturbation.hinge_velocity_sigma, perturbation.push_speed);
  run_training(env, ppo, run);
  if (ranks.is_root())
    std::printf("run %s: %lld iterations; log %s/log.jsonl; checkpoint %s/checkpoint.ckpt\n", run.directory.c_str(),
              static_cast<long long>(ppo.iterations()), run.directory.c_str(), run.directory.c_str());
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<TeacherRunOptions>();
  TrainingRunOptions& run = o->run;
  add_run_options(app, run, "train teacher", 1000);
  run.evaluate_every = 50;
  cli::add_optional(app, "config", o->config, "PPO settings (TOML, docs/configs.md)", "FILE.toml");
  cli::add_int(app, "eval-every", run.evaluate_every, 0, 100000000,
               "iterations between tracking evaluations (0: none)");
  cli::add_flag(app, "focus-failures", o->focus_failures,
                "weigh the clips each evaluation failed more in episode starts");
  cli::add_number(app, "perturbed-starts", o->perturbation.share, 0.0, 1.0,
                  "share of episodes that start perturbed (a new run)");
  cli::add_number(app, "switches", o->switches.share, 0.0, 1.0,
                  "share of episodes that switch clip (a new run)");
  cli::add_optional(app, "init-policy", o->init_policy,
                    "start from this policy's weights (a new run)", "FILE");
  cli::add_string(app, "record", run.record_path,
                  "record the first envs of the last iteration's rollout (a trajectory)",
                  "FILE.traj");
  cli::add_int(app, "record-envs", run.record_envs, 1, 64, "envs recorded");
  add_teacher_options(app, o->teacher, 1024);
  return [o](const cli::Invocation& call) { return train_teacher(*o, call); };
}

const cli::Registrar registrar(
    {"train teacher", "train the motion-tracking teacher with PPO (resumable run directory)",
     setup});

}  // namespace
}  // namespace mpyr::apps
