// PyramidInterface: the checks, the proprioception gather, the fused decode and the checkpoint of
// the pyramid's action interfaces.
#include "pyramid/pyramid_interface.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

namespace mpyr::pyramid {

PyramidInterface::PyramidInterface(const char* name, PyramidModel& model, int top, int num_envs,
                                   int obs_dim, rl::PdActionMap map)
    : name_(name),
      model_(model),
      obs_dim_(obs_dim),
      proprio_dim_(model.level(1).spec().proprio_dim),
      map_(std::move(map)),
      runtime_(model, top, num_envs) {
  if (obs_dim_ < proprio_dim_)
    throw std::invalid_argument(std::string(name_) + ": observations of " +
                                std::to_string(obs_dim_) + " columns cannot hold the " +
                                std::to_string(proprio_dim_) +
                                "-d proprioception the decoders read");
  if (map_.size() != model.level(1).spec().output_dim)
    throw std::invalid_argument(std::string(name_) + ": D1 emits " +
                                std::to_string(model.level(1).spec().output_dim) +
                                " actions, the PD map has " + std::to_string(map_.size()));
  proprio_ = nn::Tensor<float>(num_envs, proprio_dim_);
  inputs_ = nn::Tensor<float>(num_envs, proprio_dim_);
  actions_ = nn::Tensor<float>(num_envs, map_.size());
}

void PyramidInterface::gather_proprio(const float* observations, int num_envs) {
  if (num_envs != runtime_.num_envs())
    throw std::invalid_argument(std::string(name_) + ": built for " +
                                std::to_string(runtime_.num_envs()) + " envs, stepped with " +
                                std::to_string(num_envs));
  for (int e = 0; e < num_envs; ++e)
    std::memcpy(proprio_.row(e), observations + static_cast<size_t>(e) * obs_dim_,
                sizeof(float) * proprio_dim_);
}

void PyramidInterface::decode_into(engine::BatchState<float>& state) {
  runtime_.step(proprio_.data(), actions_.data());
  rl::write_pd_targets(map_, actions_.data(), runtime_.num_envs(), state);
}

void PyramidInterface::next_decisions(const uint8_t* ended, int num_envs, uint8_t* decision_mask) {
  runtime_.begin_episodes(ended);
  const auto boundary = runtime_.top_boundary();
  std::copy(boundary.begin(), boundary.begin() + num_envs, decision_mask);
}

void PyramidInterface::save(nn::Checkpoint& checkpoint, const std::string& prefix) const {
  runtime_.save(checkpoint, prefix + ".runtime");
}

void PyramidInterface::load(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  runtime_.load(checkpoint, prefix + ".runtime");
}

}  // namespace mpyr::pyramid
