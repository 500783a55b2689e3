// PPO on a HumanoidEnv as a learner of the run loop (rl/run_loop.hpp): one iteration is a rollout
// and an update; the log line holds samples/s split into simulation, task, inference and update,
// rewards, episode statistics and the losses. The checkpoint holds the learner and the env, so a
// resumed run continues bit-exactly. With several ranks (rl/ppo.hpp) the rewards, episode
// statistics and losses are the whole run's, the timings rank 0's, and rank 0 alone records.
#pragma once

#include <string>

#include "rl/humanoid_env.hpp"
#include "rl/ppo.hpp"
#include "rl/run_loop.hpp"

namespace mpyr::rl {

class PpoLearner final : public Learner {
 public:
  // record_path: when set, the first record_envs envs of the last iteration's rollout.
  PpoLearner(HumanoidEnv& env, Ppo& ppo, std::string record_path = {}, int record_envs = 4)
      : env_(env), ppo_(ppo), record_path_(std::move(record_path)), record_envs_(record_envs) {}

  int64_t iterations() const override { return ppo_.iterations(); }
  IterationResult iterate(LogLine& log, bool last) override;
  void save(nn::Checkpoint& checkpoint) const override;
  void load(const nn::Checkpoint& checkpoint) override;
  void save_policy(nn::Checkpoint& checkpoint) const override { ppo_.save_policy(checkpoint); }

 private:
  HumanoidEnv& env_;
  Ppo& ppo_;
  std::string record_path_;
  int record_envs_;
};

}  // namespace mpyr::rl
