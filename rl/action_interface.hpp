// The action interface plug-in of HumanoidEnv, chosen at construction: it turns the policy's
// decisions into PD targets, says which envs take a new decision before the next step (so
// decisions spanning several control steps exist: pyramid levels, Mixture of Interfaces) and keeps
// its per-env state in the env checkpoint. One virtual call per batch step, never one per env.
// The raw interface maps 69 actions in [-1, 1] to PD targets every step (PHC's mapping); the
// pyramid's interfaces live in pyramid/.
#pragma once

#include <cstdint>
#include <string>

#include "engine/batch_state.hpp"
#include "nn/checkpoint.hpp"
#include "rl/pd_action.hpp"

namespace mpyr::rl {

class ActionInterface {
 public:
  virtual ~ActionInterface() = default;
  // Width of one env's decision row.
  virtual int action_dim() const = 0;
  // PD targets of every env for the next control step into targets [nu, stride] (the batch
  // state's coordinate-major layout, targets = state.target). decisions [num_envs, action_dim]:
  // row e is read only where deciding[e] != 0. observations: the env's current observations
  // [num_envs, obs_dim] (what a latent decoder conditions on).
  virtual void targets(const float* decisions, const uint8_t* deciding, const float* observations,
                       int num_envs, engine::BatchState<float>& state) = 0;
  // After the step: which envs decide before the next one. ended[e]: env e's episode just ended
  // (it decides anew). Writes decision_mask [num_envs].
  virtual void next_decisions(const uint8_t* ended, int num_envs, uint8_t* decision_mask) = 0;
  // After next_decisions: which columns of the coming decisions take effect, [num_envs,
  // action_dim] into columns; returns false (columns untouched) when all of them always do.
  virtual bool decision_columns(const uint8_t* /*decision_mask*/, int /*num_envs*/,
                                uint8_t* /*columns*/) const {
    return false;
  }
  // Per-env interface state for checkpoints; none by default.
  virtual void save(nn::Checkpoint&, const std::string& /*prefix*/) const {}
  virtual void load(const nn::Checkpoint&, const std::string& /*prefix*/) {}
};

// PD targets of num_envs rows of actions [num_envs, map.size()] in [-1, 1] into state.target:
// what every interface ends in (the raw one directly, the pyramid's after decoding).
void write_pd_targets(const PdActionMap& map, const float* actions, int num_envs,
                      engine::BatchState<float>& state);

// z0: actions in [-1, 1] per hinge, PD target = offset + scale * action, a decision every step.
class RawPdInterface final : public ActionInterface {
 public:
  explicit RawPdInterface(PdActionMap map) : map_(std::move(map)) {}
  int action_dim() const override { return map_.size(); }
  void targets(const float* decisions, const uint8_t* deciding, const float* observations,
               int num_envs, engine::BatchState<float>& state) override;
  void next_decisions(const uint8_t* ended, int num_envs, uint8_t* decision_mask) override;
  const PdActionMap& map() const { return map_; }

 private:
  PdActionMap map_;
};

}  // namespace mpyr::rl
