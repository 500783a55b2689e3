// HumanoidEnv: actions to PD targets, lockstep physics, task scoring and automatic resets.
#include "rl/humanoid_env.hpp"

#include <algorithm>
#include <chrono>
#include <cstring>

#include "nn/rank_reduce.hpp"
#include "rl/stopwatch.hpp"

namespace mpyr::rl {

HumanoidEnv::HumanoidEnv(const engine::Model& model, HumanoidEnvConfig config,
                         std::shared_ptr<HumanoidTask> task,
                         std::shared_ptr<ActionInterface> interface)
    : config_(std::move(config)),
      task_(std::move(task)),
      simulator_(model, config_.physics),
      state_(simulator_.make_state(config_.num_envs)),
      actions_(PdActionMap::from_model(simulator_.model(), config_.action_scale)),
      interface_(interface ? std::move(interface) : std::make_shared<RawPdInterface>(actions_)) {
  const size_t n = config_.num_envs;
  observations_.assign(n * task_->obs_dim(), 0.0f);
  final_observations_.assign(n * task_->obs_dim(), 0.0f);
  rewards_.assign(n, 0.0f);
  terminated_.assign(n, 0);
  truncated_.assign(n, 0);
  decision_mask_.assign(n, 1);
  ended_.assign(n, 0);
  episode_step_.assign(n, 0);
  episode_index_.assign(n, 0);
  episode_return_.assign(n, 0.0);
  reset_envs_.reserve(n);
  if (task_->provides_guide()) {
    guide_targets_.assign(n * actions_.size(), 0.0f);
    guide_actions_.assign(n * actions_.size(), 0.0f);
  }
}

void HumanoidEnv::update_guide_actions() {
  if (guide_actions_.empty()) return;
  task_->guide_targets(guide_targets_.data());
  actions_.actions_for(guide_targets_.data(), config_.num_envs, guide_actions_.data());
}

VecEnvStep HumanoidEnv::view() const {
  VecEnvStep step{observations_,       rewards_,       terminated_,   truncated_,
                  final_observations_, decision_mask_, guide_actions_};
  if (has_columns_) step.decision_columns = decision_columns_;
  return step;
}

void HumanoidEnv::update_decision_columns() {
  decision_columns_.resize(static_cast<size_t>(config_.num_envs) * interface_->action_dim());
  has_columns_ = interface_->decision_columns(decision_mask_.data(), config_.num_envs,
                                              decision_columns_.data());
}

VecEnvStep HumanoidEnv::reset(uint64_t seed) {
  seed_ = seed;
  const int n = config_.num_envs;
  std::vector<int> all(n);
  for (int e = 0; e < n; ++e) all[e] = e;
  simulator_.reset(state_, all);
  std::fill(ended_.begin(), ended_.end(), 1);
  std::fill(episode_step_.begin(), episode_step_.end(), 0);
  std::fill(episode_index_.begin(), episode_index_.end(), 0);
  std::fill(episode_return_.begin(), episode_return_.end(), 0.0);
  std::fill(rewards_.begin(), rewards_.end(), 0.0f);
  std::fill(terminated_.begin(), terminated_.end(), 0);
  std::fill(truncated_.begin(), truncated_.end(), 0);
  interface_->next_decisions(ended_.data(), n, decision_mask_.data());  // every env decides
  update_decision_columns();
  const auto start = std::chrono::steady_clock::now();
  task_->begin_episodes(ended_.data(), episode_index_.data(), state_);
  task_->observe(state_, episode_step_.data(), nullptr, observations_.data());
  update_guide_actions();
  task_seconds_ += seconds_since(start);
  return view();
}

VecEnvStep HumanoidEnv::step(const float* actions) {
  const int n = config_.num_envs;
  interface_->targets(actions, decision_mask_.data(), observations_.data(), n, state_);
  auto start = std::chrono::steady_clock::now();
  simulator_.step(state_, config_.substeps);
  physics_seconds_ += seconds_since(start);

  start = std::chrono::steady_clock::now();
  for (int e = 0; e < n; ++e) episode_step_[e] += 1;
  std::fill(terminated_.begin(), terminated_.end(), 0);
  std::fill(truncated_.begin(), truncated_.end(), 0);
  task_->score(state_, episode_step_.data(), rewards_.data(), terminated_.data(),
               truncated_.data());
  if (recorder_) {  // the state this step ended in, before any reset
    const size_t recorded = std::min<size_t>(n, recorder_->trajectory().env_count);
    recorder_->capture(state_);
    recorder_->capture_channel("reward", std::span<const float>(rewards_.data(), recorded));
    task_->record(*recorder_);
  }
  task_->observe(state_, episode_step_.data(), nullptr, observations_.data());
  reset_envs_.clear();
  const size_t dim = task_->obs_dim();
  for (int e = 0; e < n; ++e) {
    const bool flagged = state_.flagged[e] != 0;
    if (flagged) terminated_[e] = 1;
    truncated_[e] =
        !terminated_[e] && (truncated_[e] || episode_step_[e] >= config_.max_episode_steps);
    episode_return_[e] += rewards_[e];
    ended_[e] = terminated_[e] || truncated_[e];
    if (!ended_[e]) continue;
    std::memcpy(final_observations_.data() + e * dim, observations_.data() + e * dim,
                dim * sizeof(float));
    stats_.episodes += 1;
    stats_.terminated += terminated_[e] && !flagged;
    stats_.truncated += truncated_[e];
    stats_.flagged += flagged;
    stats_.length_sum += episode_step_[e];
    stats_.return_sum += episode_return_[e];
    reset_envs_.push_back(e);
    episode_step_[e] = 0;
    episode_index_[e] += 1;
    episode_return_[e] = 0.0;
  }
  if (!reset_envs_.empty()) {
    simulator_.reset(state_, reset_envs_);
    task_->begin_episodes(ended_.data(), episode_index_.data(), state_);
    task_->observe(state_, episode_step_.data(), ended_.data(), observations_.data());
  }
  update_guide_actions();
  task_seconds_ += seconds_since(start);
  interface_->next_decisions(ended_.data(), n, decision_mask_.data());
  update_decision_columns();
  return view();
}

}  // namespace mpyr::rl

namespace mpyr::rl {

namespace {
template <class T>
std::vector<double> as_doubles(const T& values) {
  return std::vector<double>(values.begin(), values.end());
}
template <class T>
void from_doubles(const std::vector<double>& in, T& values) {
  for (size_t i = 0; i < in.size(); ++i) values[i] = static_cast<typename T::value_type>(in[i]);
}
}  // namespace

void HumanoidEnv::save(nn::Checkpoint& c, const std::string& prefix) const {
  const engine::BatchState<float>& s = state_;
  auto put_floats = [&](const std::string& name, std::span<const float> data) {
    c.put(prefix + name, {static_cast<int64_t>(data.size())}, data);
  };
  auto put_doubles = [&](const std::string& name, const std::vector<double>& data) {
    c.put(prefix + name, {static_cast<int64_t>(data.size())}, std::span<const double>(data));
  };
  put_floats(".qpos", s.qpos);
  put_floats(".qvel", s.qvel);
  put_floats(".target", s.target);
  put_floats(".applied_force", s.applied_force);
  std::vector<float> contact_id, contact_impulse;
  s.export_contacts(contact_id, contact_impulse);
  put_floats(".contact_id", contact_id);
  put_floats(".contact_impulse", contact_impulse);
  put_doubles(".flagged", as_doubles(s.flagged));
  put_doubles(".contact_count", as_doubles(s.contact_count));
  put_doubles(".contact_overflow", as_doubles(s.contact_overflow));
  put_doubles(".physics_steps", as_doubles(s.steps));
  put_floats(".observations", observations_);
  put_floats(".final_observations", final_observations_);
  if (!guide_actions_.empty()) put_floats(".guide_actions", guide_actions_);
  put_floats(".rewards", rewards_);
  put_doubles(".terminated", as_doubles(terminated_));
  put_doubles(".truncated", as_doubles(truncated_));
  put_doubles(".decision_mask", as_doubles(decision_mask_));
  put_doubles(".episode_step", as_doubles(episode_step_));
  put_doubles(".episode_index", as_doubles(episode_index_));
  put_doubles(".episode_return", episode_return_);
  const std::vector<double> meta = {static_cast<double>(seed_)};
  put_doubles(".seed", meta);
  task_->save(c, prefix + ".task");
  interface_->save(c, prefix + ".interface");
}

void HumanoidEnv::load(const nn::Checkpoint& c, const std::string& prefix) {
  engine::BatchState<float>& s = state_;
  auto get_floats = [&](const std::string& name, std::span<float> data) {
    c.get(prefix + name, {static_cast<int64_t>(data.size())}, data);
  };
  auto get_doubles = [&](const std::string& name, size_t size) {
    std::vector<double> data(size);
    c.get(prefix + name, {static_cast<int64_t>(size)}, std::span<double>(data));
    return data;
  };
  get_floats(".qpos", s.qpos);
  get_floats(".qvel", s.qvel);
  get_floats(".target", s.target);
  get_floats(".applied_force", s.applied_force);
  {
    // The contact record, slot-major over envs (any slot count: older runs kept 16 or 32 per env).
    const int64_t ids = c.contains(prefix + ".contact_id") && !c.at(prefix + ".contact_id").shape.empty()
                            ? c.at(prefix + ".contact_id").shape[0]
                            : -1;
    if (ids < 0 || ids % s.stride != 0)
      throw nn::CheckpointError(c.source() + ": " + prefix + ".contact_id: expected a multiple of " +
                                std::to_string(s.stride) + " entries (contact slots x envs), found " +
                                (ids < 0 ? std::string("none") : std::to_string(ids)));
    const int slots = static_cast<int>(ids / s.stride);
    std::vector<float> contact_id(static_cast<size_t>(ids)), contact_impulse(3 * static_cast<size_t>(ids));
    get_floats(".contact_id", contact_id);
    get_floats(".contact_impulse", contact_impulse);
    s.import_contacts(slots, contact_id, contact_impulse);
  }
  from_doubles(get_doubles(".flagged", s.flagged.size()), s.flagged);
  from_doubles(get_doubles(".contact_count", s.contact_count.size()), s.contact_count);
  from_doubles(get_doubles(".contact_overflow", s.contact_overflow.size()), s.contact_overflow);
  from_doubles(get_doubles(".physics_steps", s.steps.size()), s.steps);
  get_floats(".observations", observations_);
  get_floats(".final_observations", final_observations_);
  if (!guide_actions_.empty()) get_floats(".guide_actions", guide_actions_);
  get_floats(".rewards", rewards_);
  from_doubles(get_doubles(".terminated", terminated_.size()), terminated_);
  from_doubles(get_doubles(".truncated", truncated_.size()), truncated_);
  from_doubles(get_doubles(".decision_mask", decision_mask_.size()), decision_mask_);
  from_doubles(get_doubles(".episode_step", episode_step_.size()), episode_step_);
  from_doubles(get_doubles(".episode_index", episode_index_.size()), episode_index_);
  episode_return_ = get_doubles(".episode_return", episode_return_.size());
  seed_ = static_cast<uint64_t>(get_doubles(".seed", 1)[0]);
  task_->load(c, prefix + ".task");
  interface_->load(c, prefix + ".interface");
  update_decision_columns();  // a function of the loaded interface state and decision mask
}

HumanoidEnv::EpisodeStats episodes_over_ranks(const HumanoidEnv::EpisodeStats& local,
                                              nn::Communicator& communicator) {
  if (communicator.size() == 1) return local;
  double values[6] = {static_cast<double>(local.episodes), static_cast<double>(local.terminated),
                      static_cast<double>(local.truncated), static_cast<double>(local.flagged),
                      local.length_sum, local.return_sum};
  nn::RankReducer(communicator).sum(std::span<double>(values));
  HumanoidEnv::EpisodeStats total;
  total.episodes = static_cast<int64_t>(values[0]);
  total.terminated = static_cast<int64_t>(values[1]);
  total.truncated = static_cast<int64_t>(values[2]);
  total.flagged = static_cast<int64_t>(values[3]);
  total.length_sum = values[4];
  total.return_sum = values[5];
  return total;
}

}  // namespace mpyr::rl
