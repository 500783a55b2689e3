// A training run directory and PPO training through the shared run loop (rl/run_loop.hpp,
// rl/ppo_learner.hpp): the command line's options, the directory's config and provenance; the
// loop writes a JSONL log (one object per iteration: samples/s split into simulation, inference
// and update, rewards, episode statistics, losses) and atomic checkpoints that `--resume`
// continues from bit-exactly. Layout: <dir>/config.txt, <dir>/invocations.tsv, <dir>/log.jsonl, <dir>/checkpoint.ckpt,
// and, when the run evaluates its policy periodically, <dir>/eval.jsonl and <dir>/best.ckpt with
// <dir>/best.json (the checkpoint of the best evaluation so far and its eval.jsonl line).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "apps/cli.hpp"
#include "apps/teacher_setup.hpp"
#include "rl/humanoid_env.hpp"
#include "rl/ppo.hpp"
#include "rl/run_loop.hpp"

namespace mpyr::apps {

struct TrainingRunOptions {
  std::string directory;
  bool resume = false;
  long iterations = 100;       // total, counting those of the run being resumed
  long checkpoint_every = 10;  // iterations
  std::string label = "train";
  std::string command_line;  // recorded in <dir>/invocations.tsv with the source commit
  std::string record_path;  // when set, the first record_envs envs of the last iteration's rollout
  int record_envs = 4;
  // Every evaluate_every iterations (0: never) evaluate(policy) gives the JSON members (without
  // braces) of one <dir>/eval.jsonl line, after "iteration", "total_env_steps", "wall_s" and
  // "eval_s", and a score: a checkpoint is also written to best.ckpt when its score beats every
  // earlier one of the run (best.json keeps that line). evaluate sees a copy of the policy, so
  // training continues exactly as without it unless evaluate itself changes the env (it runs
  // before that iteration's checkpoint); its time is not training wall time.
  using Evaluation = rl::RunLoopOptions::Evaluation;
  long evaluate_every = 0;
  std::function<Evaluation(const nn::Checkpoint& policy)> evaluate;
  // The ranks of a data-parallel run (apps/parallel.hpp), set by the commands that support one;
  // null: one process. Rank 0 alone writes into the run directory.
  nn::Communicator* communicator = nullptr;
};

using rl::load_run_totals;
using rl::RunTotals;
// How many envs the run in `directory` steps over all its ranks, and with how many ranks (from its
// checkpoint); {0, 0} when it has none yet.
struct RunShape {
  int envs = 0, ranks = 0;
};
RunShape run_shape(const std::string& directory);
int run_env_count(const std::string& directory);

// Runs until `iterations` PPO iterations are done (or SIGINT, after which the current iteration
// finishes and a checkpoint is written). Returns the number of iterations done in this call.
long run_training(rl::HumanoidEnv& env, rl::Ppo& ppo, const TrainingRunOptions& options);

// Prepares the directory: a new run writes config.txt (refusing to overwrite an existing run);
// a resumed run reads the config back from it, so that both halves use the same settings. Either
// way the invocation is appended to <dir>/invocations.tsv (apps/provenance.hpp). With several
// ranks rank 0 does it and sends the config (or its error) to the others.
rl::PpoConfig prepare_run_directory(const TrainingRunOptions& options, const rl::PpoConfig& config);
// The same for any learner's config text: a new run writes `config_text` to <dir>/config.txt, a
// resumed one returns the stored text.
std::string prepare_run_directory(const TrainingRunOptions& options, const std::string& config_text);
// Declares --out DIR (a new run) or --resume DIR, --iterations (default `iterations`) and
// --checkpoint-every (10) on `app`, bound to a run's options labelled `label`.
void add_run_options(CLI::App& app, TrainingRunOptions& run, const std::string& label,
                     long iterations);
// The tracking env options of a run (apps/teacher_setup.hpp: add_teacher_options with
// `default_envs`, after the parse finish_run_env_options): a resumed run steps its checkpoint's
// env count unless --envs says otherwise, which is refused naming both counts, and resumes with
// the ranks it was written by (refused naming both counts otherwise). --envs is the run's count
// over every rank (rl/env_shard.hpp splits it).
void finish_run_env_options(const cli::Invocation& call, const TrainingRunOptions& run,
                            TeacherOptions& options);
// An export's copies of a run's log.jsonl and eval.jsonl, as <prefix>.log.jsonl and
// <prefix>.evals.jsonl in `out_dir` (log.jsonl / evals.jsonl for an empty prefix), so that its
// curves can be plotted from the export; absent ones are skipped with a note naming `command`.
// Returns the names written.
std::vector<std::string> copy_run_logs(const std::string& run_dir, const std::string& out_dir, const std::string& prefix,
                                       const std::string& command);
// An export's policy.ckpt in `out_dir` (created): the learner checkpoint's policy alone
// (rl/gaussian_policy.hpp) with the iteration it was trained to, which is returned.
double export_policy_checkpoint(const nn::Checkpoint& learner, const std::string& out_dir);
// The loop's options from the command line's.
rl::RunLoopOptions run_loop_options(const TrainingRunOptions& options);

}  // namespace mpyr::apps
