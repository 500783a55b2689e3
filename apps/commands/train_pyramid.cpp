// `mpyr train pyramid --level L`: closed-loop distillation of pyramid level 1 from the committed
// tracking teacher (pyramid/level1_distillation.hpp), or of level 2 or 3 over the frozen lower
// levels of a pyramid (pyramid/level_distillation.hpp), in a resumable run directory (the shared
// run loop: progress, log.jsonl, checkpoints, SIGINT, bit-exact --resume); every --eval-every
// iterations the level's tracking evaluation (encoder mean, both failure rules) goes to
// <run>/eval.jsonl and the best to best.ckpt.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "apps/cli.hpp"
#include "apps/parallel.hpp"
#include "apps/pyramid_setup.hpp"
#include "apps/teacher_setup.hpp"
#include "apps/tracking_eval.hpp"
#include "apps/training_run.hpp"
#include "pyramid/distill_config.hpp"
#include "pyramid/level1_distillation.hpp"
#include "pyramid/level_distillation.hpp"
#include "rl/env_shard.hpp"
#include "rl/tracking_task.hpp"

namespace mpyr::apps {
namespace {

namespace fs = std::filesystem;

// "phc" / "strict": the training clips' rows; with a held-out split also "phc_held_out" /
// "strict_held_out" (apps/tracking_eval.hpp). The score looks at the training clips alone.
rl::RunLoopOptions::Evaluation evaluate_level(const nn::Checkpoint& saved,
                                              const rl::TrackingEvaluator& evaluator, int level,
                                              const std::vector<int>& held_out) {
  pyramid::PyramidModel model = pyramid::PyramidModel::load(saved);
  rl::RunLoopOptions::Evaluation result;
  for (const FailureRule rule : {FailureRule::Phc, FailureRule::Strict}) {
    const TrackingEvaluation evaluation =
        append_eval_rows(evaluate_pyramid_level(evaluator, model, level, pyramid::LatentChoice::EncoderMean, rule), held_out,
                         rl::failure_rule_name(rule), result.json_members);
    if (rule == FailureRule::Phc)
      result.score = evaluation.success_rate - 1e-6 * evaluation.g_mpjpe_mm;
  }
  return result;
}

struct PyramidRunOptions {
  TrainingRunOptions run;
  int level = 1;
  std::string teacher = default_teacher_path(), pyramid = default_pyramid_path();
  std::optional<std::string> config;
  rl::ReferenceSwitchConfig switches;
  TeacherOptions options;
};

int train_pyramid(PyramidRunOptions& o, const cli::Invocation& call) {
  TrainingRunOptions& run = o.run;
  nn::Communicator& ranks = world();
  run.communicator = &ranks;
  const bool level_given = call.given("level");
  int level = o.level;
  const std::string& teacher_path = o.teacher;
  const std::string& pyramid_path = o.pyramid;
  const auto& config_file = o.config;
  const bool switches_given = call.given("switches");
  const rl::ReferenceSwitchConfig& switches = o.switches;
  TeacherOptions& options = o.options;
  finish_run_env_options(call, run, options);
  if (run.directory.empty())
    throw cli::UsageError("train pyramid: give --out DIR (new run) or --resume DIR");
  if (run.resume && switches_given)
    throw cli::UsageError("train pyramid: --switches starts a new run; a resumed run keeps its checkpoint's");

  pyramid::DistillConfig config = pyramid::defaults_for(level);
  config.seed = options.engine.seed;
  if (config_file) config = pyramid::load_distill_config(*config_file, config);
  if (config.level != level)
    throw cli::UsageError("train pyramid: --level " + std::to_string(level) +
                          " but the config says level " + std::to_string(config.level));
  // the frozen levels (levels 2, 3) are checked before a new run directory is written
  std::optional<pyramid::PyramidModel> lower;
  const auto load_lower = [&] {
    // A pyramid with more levels gives its lowest ones (e.g. level 2 redistilled over the
    // committed pyramid's level 1).
    const std::string path = pyramid_checkpoint_path(pyramid_path);
    lower = pyramid::PyramidModel::load(path);
    if (lower->num_levels() < level - 1)
      throw cli::UsageError("train pyramid: --level " + std::to_string(level) +
                            " is distilled over the frozen levels 1.." + std::to_string(level - 1) +
                            "; " + pyramid_path + " has " + std::to_string(lower->num_levels()) +
                            " level(s)");
    if (lower->num_levels() > level - 1) lower = pyramid::PyramidModel::load(path, level - 1);
  };
  if (!run.resume && level > 1) load_lower();
  run.command_line = call.command_line();
  const std::string stored = prepare_run_directory(run, pyramid::to_string(config));
  if (run.resume) {  // a run's config.txt holds every key: the level is the stored one
    config = pyramid::parse_distill_config(stored, run.directory + "/config.txt");
    if (level_given && config.level != level)
      throw cli::UsageError("train pyramid: " + run.directory + " distils level " +
                            std::to_string(config.level) + ", not --level " +
                            std::to_string(level));
    level = config.level;
    if (level > 1)  // the frozen levels the run was started over, from its own checkpoint
      lower = pyramid::PyramidModel::load(fs::path(run.directory) / "checkpoint.ckpt", level - 1);
  }

  const engine::Model model = load_model(options.engine);
  auto motions = load_motions(options.motions, model);
  const rl::EnvShard shard = rl::env_shard(options.envs, ranks.rank(), ranks.size());
  rl::TrackingTaskConfig task_config;
  task_config.seed = config.seed;
  task_config.first_env = static_cast<uint64_t>(shard.first);
  task_config.held_out_clips = held_out_clips(options, *motions);  // a resumed run: its checkpoint's
  task_config.switches = switches;                                  // likewise
  auto task = std::make_shared<rl::TrackingTask>(model, motions, task_config);
  rl::HumanoidEnv env(model, tracking_env_config(options, shard.count), task);
  std::unique_ptr<rl::Learner> learner;
  std::optional<rl::GaussianPolicy> teacher;
  if (level == 1) {
    teacher.emplace(load_teacher(teacher_path));
    learner = std::make_unique<pyramid::Level1Distillation>(env, *teacher, config, ranks);
  } else {
    if (config.action_weight > 0.0)
      teacher.emplace(load_teacher(teacher_path));  // the action term's labels
    learner = std::make_unique<pyramid::LevelDistillation>(env, *task, std::move(*lower), config,
                                                           teacher ? &*teacher : nullptr, ranks);
  }
  const rl::TrackingEvaluator evaluator = make_tracking_evaluator(options, config.seed, motions);
  run.evaluate = [&](const nn::Checkpoint& saved) {
    return evaluate_level(saved, evaluator, level, task->config().held_out_clips);
  };
  print_ranks("train pyramid", ranks, options.envs);
  if (ranks.is_root())
    std::fprintf(stderr,
               "train pyramid: level %d (%s profile), %s %s, %d envs, %d clips (%zu held out), %d threads\n",
               level, config.profile.c_str(), level == 1 ? "teacher" : "frozen levels from",
               (level == 1 ? teacher_path : pyramid_path).c_str(), options.envs,
               motions->clip_count(), task_config.held_out_clips.size(), options.engine.threads);
  rl::run_loop(*learner, run_loop_options(run));
  if (ranks.is_root())
    std::printf("run %s: %lld iterations; log %s/log.jsonl; checkpoint %s/checkpoint.ckpt\n",
              run.directory.c_str(), static_cast<long long>(learner->iterations()),
              run.directory.c_str(), run.directory.c_str());
  return 0;
}

cli::Run setup(CLI::App& app) {
  auto o = std::make_shared<PyramidRunOptions>();
  TrainingRunOptions& run = o->run;
  add_run_options(app, run, "train pyramid", 1000);
  cli::add_int(app, "level", o->level, 1, 3,
               "the level distilled (a resumed run: its own, checked when given)");
  cli::add_string(app, "teacher", o->teacher, "the tracking teacher (level 1)", "DIR");
  cli::add_string(app, "pyramid", o->pyramid,
                  "the frozen lower levels (levels 2, 3): an exported pyramid, whose levels below --level are used", "DIR");
  cli::add_optional(app, "config", o->config, "distillation settings (TOML, docs/configs.md)",
                    "FILE.toml");
  run.evaluate_every = 50;
  cli::add_int(app, "eval-every", run.evaluate_every, 0, 100000000,
               "iterations between tracking evaluations (0: none)");
  cli::add_number(app, "switches", o->switches.share, 0.0, 1.0,
                  "share of episodes that switch clip (a new run)");
  add_teacher_options(app, o->options, 2048);
  return [o](const cli::Invocation& call) { return train_pyramid(*o, call); };
}

const cli::Registrar registrar(
    {"train pyramid",
     "distil a pyramid level from the tracking teacher in closed loop (resumable run directory)",
     setup});

}  // namespace
}  // namespace mpyr::apps
