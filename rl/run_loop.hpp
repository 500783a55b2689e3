// One run loop for every learner (PPO, closed-loop distillation of a pyramid level, downstream
// training): a run directory, a progress line with rate and ETA, one JSON line per iteration in
// <dir>/log.jsonl, atomic checkpoints that --resume continues from bit-exactly, SIGINT (finish the
// iteration, checkpoint, stop), and periodic evaluation into <dir>/eval.jsonl with the best
// evaluation's checkpoint kept as <dir>/best.ckpt and its line as <dir>/best.json.
// The loop knows nothing of what a learner does: it calls iterate, save and load.
// Data parallel (docs/distributed.md): every rank runs the loop over its own learner (whose collectives
// make the ranks one run); rank 0 alone writes the log, the evaluations, the progress line and
// the checkpoints, which hold every rank's state (nn/rank_checkpoint.hpp) and resume only with the
// same number of ranks. The evaluation runs on every rank (its side effects, e.g. clip weights,
// reach every rank's env; rank 0's score decides). An interrupt on any rank (SIGINT, or SIGUSR1,
// which mpirun forwards to every rank) stops every rank after the same iteration.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "nn/checkpoint.hpp"
#include "nn/communicator.hpp"

namespace mpyr::rl {

// The score of a run's best evaluation so far: the "score" member of <directory>/best.json, read
// with nlohmann::json; -inf without the file or without the member (a best.json from before it
// held one). Text that is not JSON, or a score that is not a number, is a std::runtime_error
// naming the file and what was expected.
double best_score_so_far(const std::string& directory);

// The named values of one log line, in the order added, written as one JSON object. Written with
// snprintf, not nlohmann::json: each value keeps its printf precision ("%.4f" losses, "%.0f"
// counts), which the plots, the docs' tables and the tests' regexes read, while nlohmann's dump
// writes every double in its shortest round-trip form, never to a fixed number of decimals.
// Reading log.jsonl, eval.jsonl and best.json is nlohmann's (best_score_so_far in run_loop.cpp).
class LogLine {
 public:
  // value printed with printf's format (e.g. "%.4f"); non-finite values are written as null.
  LogLine& add(std::string_view name, double value, const char* format = "%.6g");
  LogLine& add_count(std::string_view name, int64_t value);
  // {"name": value, ...}
  std::string json() const;
  // the members alone, without braces (to splice into another object)
  const std::string& members() const { return members_; }

 private:
  std::string members_;
};

// What one iteration did, for the loop's totals and throughput.
struct IterationResult {
  int64_t env_steps = 0;  // control steps collected, all envs
  double seconds = 0.0;   // training wall time of the iteration (rollout + update)
};

class Learner {
 public:
  virtual ~Learner() = default;
  virtual int64_t iterations() const = 0;
  // One iteration (rollout and update); appends its log values after the loop's own. last: the
  // run's final iteration (a learner may record its rollout then).
  virtual IterationResult iterate(LogLine& log, bool last) = 0;
  // Everything a bit-exact resume needs (learner and env state).
  virtual void save(nn::Checkpoint& checkpoint) const = 0;
  virtual void load(const nn::Checkpoint& checkpoint) = 0;
  // What an evaluation needs of the learner (the policy or model alone).
  virtual void save_policy(nn::Checkpoint& checkpoint) const = 0;
};

// Totals over every part of a run (resumed ones included), kept in its checkpoint as run.totals.
struct RunTotals {
  double wall_s = 0.0;     // training wall time
  double env_steps = 0.0;  // control steps, all envs
};
// Zeros for checkpoints written before the totals were kept.
RunTotals load_run_totals(const nn::Checkpoint& checkpoint);

struct RunLoopOptions {
  std::string directory;     // exists (apps prepare it with its config and provenance)
  bool resume = false;       // load <dir>/checkpoint.ckpt first
  int64_t iterations = 100;  // total, counting those of the run being resumed
  int64_t checkpoint_every = 10;
  std::string label = "train";
  // Every evaluate_every iterations (0: never) evaluate(policy) gives the JSON members (without
  // braces) of one <dir>/eval.jsonl line, after "iteration", "total_env_steps", "wall_s" and
  // "eval_s", and a score: a checkpoint is also written to best.ckpt when its score beats every
  // earlier one of the run (best.json keeps that line). evaluate sees a copy of the policy, so
  // training continues exactly as without it unless evaluate itself changes the learner's env (it
  // runs before that iteration's checkpoint); its time is not training wall time.
  struct Evaluation {
    std::string json_members;
    double score = 0.0;  // higher is better
  };
  int64_t evaluate_every = 0;
  std::function<Evaluation(const nn::Checkpoint& policy)> evaluate;
  // The ranks of a data-parallel run; null: one process.
  nn::Communicator* communicator = nullptr;
};

// Runs until `iterations` are done (or SIGINT, after which the current iteration finishes and a
// checkpoint is written). Returns the number of iterations done in this call.
int64_t run_loop(Learner& learner, const RunLoopOptions& options);

}  // namespace mpyr::rl
