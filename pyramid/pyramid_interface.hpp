// What the pyramid's downstream action interfaces share (the fixed levels, Residual Interfaces,
// Mixture of Interfaces): the frozen model and its fused runtime from a top level, the checks of
// the env's observation width and the PD map, s^p gathered from the observations' first columns,
// the decode-and-write of every control step, option boundaries as the decision mask, and the
// runtime's state in the env checkpoint.
#pragma once

#include <string>

#include "nn/tensor.hpp"
#include "pyramid/pyramid_runtime.hpp"
#include "rl/action_interface.hpp"

namespace mpyr::pyramid {

class PyramidInterface : public rl::ActionInterface {
 public:
  // Decisions at the runtime's boundaries (episode starts begin a new block).
  void next_decisions(const uint8_t* ended, int num_envs, uint8_t* decision_mask) override;
  void save(nn::Checkpoint& checkpoint, const std::string& prefix) const override;
  void load(const nn::Checkpoint& checkpoint, const std::string& prefix) override;

 protected:
  // name: the interface's class name for messages; model outlives the interface; obs_dim: the
  // env's observation width (s^p in its first columns).
  PyramidInterface(const char* name, PyramidModel& model, int top, int num_envs, int obs_dim,
                   rl::PdActionMap map);
  // Throws when stepped with another batch than built for; copies s^p of every env into proprio_.
  void gather_proprio(const float* observations, int num_envs);
  // One fused pass over every env, then the teacher's PD mapping into state.target.
  void decode_into(engine::BatchState<float>& state);

  const char* name_;
  PyramidModel& model_;
  int obs_dim_, proprio_dim_;
  rl::PdActionMap map_;
  PyramidRuntime runtime_;
  nn::Tensor<float> proprio_, inputs_, actions_;
};

}  // namespace mpyr::pyramid
