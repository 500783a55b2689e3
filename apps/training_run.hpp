// A training run directory and its loop: PPO iterations on a HumanoidEnv with a progress line,
// a JSONL log (one object per iteration: samples/s split into simulation, inference and update,
// rewards, episode statistics, losses), and atomic checkpoints that `--resume` continues from
// bit-exactly. Layout: <dir>/config.txt, <dir>/invocations.tsv, <dir>/log.jsonl, <dir>/checkpoint.ckpt,
// and, when the run evaluates its policy periodically, <dir>/eval.jsonl and <dir>/best.ckpt with
// <dir>/best.json (the checkpoint of the best evaluation so far and its eval.jsonl line).
#pragma once

#include <functional>
#include <string>

#include "rl/humanoid_env.hpp"
#include "rl/ppo.hpp"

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
  struct Evaluation {
    std::string json_members;
    double score = 0.0;  // higher is better
  };
  long evaluate_every = 0;
  std::function<Evaluation(const nn::Checkpoint& policy)> evaluate;
};

// Totals over every part of a run (resumed ones included), kept in its checkpoint as run.totals.
struct RunTotals {
  double wall_s = 0.0;     // training wall time
  double env_steps = 0.0;  // control steps, all envs
};
// Zeros for checkpoints written before the totals were kept.
RunTotals load_run_totals(const nn::Checkpoint& checkpoint);
// How many envs the run in `directory` steps (from its checkpoint); 0 when it has none yet.
int run_env_count(const std::string& directory);

// Runs until `iterations` PPO iterations are done (or SIGINT, after which the current iteration
// finishes and a checkpoint is written). Returns the number of iterations done in this call.
long run_training(rl::HumanoidEnv& env, rl::Ppo& ppo, const TrainingRunOptions& options);

// Prepares the directory: a new run writes config.txt (refusing to overwrite an existing run);
// a resumed run reads the config back from it, so that both halves use the same settings. Either
// way the invocation is appended to <dir>/invocations.tsv (apps/provenance.hpp).
rl::PpoConfig prepare_run_directory(const TrainingRunOptions& options, const rl::PpoConfig& config);

}  // namespace mpyr::apps
