// PPO rollout collection at decision times and the update epochs (paper appendix: SMDP GAE,
// clipped ratio, value loss, entropy; hyper-parameters in ppo_config.hpp).
#include "rl/ppo.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "nn/categorical.hpp"
#include "nn/gaussian.hpp"
#include "nn/grad_clip.hpp"
#include "nn/random.hpp"
#include "nn/state_io.hpp"
#include "rl/gae.hpp"
#include "rl/option_likelihood.hpp"

namespace mpyr::rl {
namespace {

// A decision's columns that do not take effect (columns[j] == 0) score as if they were the mean:
// their log-density term is then a constant, the same at the rollout and at every update, so
// they change neither the likelihood ratio nor any gradient.
void hold_inactive_columns(const float* mean, const uint8_t* columns, int dim, float* action) {
  for (int j = 0; j < dim; ++j)
    if (!columns[j]) action[j] = mean[j];
}

std::vector<int> layer_sizes(int input, const std::vector<int>& hidden, int output) {
  std::vector<int> sizes = {input};
  sizes.insert(sizes.end(), hidden.begin(), hidden.end());
  sizes.push_back(output);
  return sizes;
}

// Random streams of one run, keyed by purpose and counters so no draw depends on another.
constexpr uint64_t kActorInit = 1, kCriticInit = 2, kActionNoise = 3, kShuffle = 4, kChoiceNoise = 5;

GaussianPolicy make_policy(int obs_dim, int action_dim, const PpoConfig& config) {
  if (config.selector_choices == 0)
    return GaussianPolicy(obs_dim, action_dim, config.actor_hidden, config.log_std, config.obs_clip);
  return GaussianPolicy(obs_dim, action_dim - 1, config.actor_hidden, config.log_std, config.obs_clip,
                        config.selector_choices, config.selector_hidden);
}

int64_t selector_size(GaussianPolicy& policy) {
  return policy.has_selector() ? static_cast<int64_t>(policy.selector().parameters().size()) : 0;
}


}  // namespace

Ppo::Ppo(int obs_dim, int action_dim, int num_envs, PpoConfig config, nn::Communicator& communicator)
    : config_(std::move(config)),
      reducer_(communicator),
      obs_dim_(obs_dim),
      action_dim_(action_dim),
      num_envs_(num_envs),
      global_envs_(static_cast<int>(nn::total_count(reducer_.counts(num_envs)))),
      policy_(make_policy(obs_dim, action_dim, config_)),
      gaussian_dim_(policy_.gaussian_dim()),
      choices_(policy_.choices()),
      critic_({layer_sizes(obs_dim, config_.critic_hidden, 1), nn::Activation::SiLU, nn::Activation::Identity}),
      actor_adam_(static_cast<int64_t>(policy_.actor().parameters().size())),
      critic_adam_(static_cast<int64_t>(critic_.parameters().size())),
      selector_adam_(selector_size(policy_)),
      storage_(num_envs, config_.horizon, obs_dim, action_dim, config_.gamma, config_.uses_imitation()) {
  if (choices_ > 0 && config_.uses_imitation())
    throw std::invalid_argument("Ppo: the imitation loss and an interface selector do not combine");
  policy_.init(nn::stream_key(kActorInit, config_.seed, 0));
  critic_.init(nn::stream_key(kCriticInit, config_.seed, 0));
  policy_.set_matmul_precision(config_.matmul_precision);  // throws where the CPU has no bf16 matmul
  critic_.set_matmul_precision(config_.matmul_precision);
  const int max_decisions = num_envs * storage_.slots_per_env();
  const int max_minibatch = std::min(config_.minibatch_size, max_decisions);
  policy_.reserve(num_envs);
  policy_.actor().reserve(std::max(num_envs, max_minibatch));
  critic_.reserve(std::max(num_envs, max_minibatch));
  acting_envs_.resize(static_cast<size_t>(num_envs));
  columns_.assign(static_cast<size_t>(num_envs) * action_dim, 1);
  gathered_raw_ = nn::Tensor<float>(num_envs, obs_dim);
  gathered_obs_ = nn::Tensor<float>(num_envs, obs_dim);
  noise_ = nn::Tensor<float>(num_envs, gaussian_dim_);
  sampled_ = nn::Tensor<float>(num_envs, gaussian_dim_);
  scored_ = nn::Tensor<float>(num_envs, gaussian_dim_);
  gathered_log_prob_.resize(static_cast<size_t>(num_envs));
  gathered_choice_.resize(static_cast<size_t>(num_envs));
  costed_rewards_.resize(static_cast<size_t>(num_envs));
  batch_obs_ = nn::Tensor<float>(num_envs, obs_dim);
  batch_actions_ = nn::Tensor<float>(num_envs, action_dim);
  if (config_.uses_imitation()) batch_guides_ = nn::Tensor<float>(num_envs, action_dim);
  for (auto* v : {&batch_log_prob_, &batch_value_, &truncation_value_, &next_value_}) v->assign(static_cast<size_t>(num_envs), 0.0f);
  // the update's decision indices run over every rank's decisions
  const int max_global_decisions = global_envs_ * storage_.slots_per_env();
  order_.resize(static_cast<size_t>(max_global_decisions));
  flat_advantage_.resize(static_cast<size_t>(max_global_decisions));
  if (reducer_.distributed()) local_advantage_.resize(static_cast<size_t>(max_decisions));
  mb_flat_.resize(static_cast<size_t>(max_minibatch));
  mb_obs_ = nn::Tensor<float>(max_minibatch, obs_dim);
  mb_actions_ = nn::Tensor<float>(max_minibatch, action_dim);
  mb_slots_.resize(static_cast<size_t>(max_minibatch));
  if (config_.uses_imitation()) mb_guides_ = nn::Tensor<float>(max_minibatch, action_dim);
  d_mean_ = nn::Tensor<float>(max_minibatch, gaussian_dim_);
  if (choices_ > 0) {
    mb_gaussian_ = nn::Tensor<float>(max_minibatch, gaussian_dim_);
    d_logits_ = nn::Tensor<float>(max_minibatch, choices_);
    mb_choice_.resize(static_cast<size_t>(max_minibatch));
    policy_.selector().reserve(std::max(num_envs, max_minibatch));
  }
  for (auto* v : {&mb_old_log_prob_, &mb_old_value_, &mb_return_, &mb_advantage_, &mb_log_prob_, &mb_entropy_,
                  &d_log_prob_, &d_value_, &d_entropy_})
    v->assign(static_cast<size_t>(max_minibatch), 0.0f);
}

void Ppo::gather_normalized(const float* batch_obs, const std::vector<int>& envs, int count, bool update_stats) {
  for (int i = 0; i < count; ++i)
    std::memcpy(gathered_raw_.row(i), batch_obs + static_cast<size_t>(envs[static_cast<size_t>(i)]) * obs_dim_,
                sizeof(float) * obs_dim_);
  if (update_stats && reducer_.distributed()) {  // a collective: every rank, even without rows
    const auto counts = reducer_.update(policy_.normalizer(), gathered_raw_.data(), count);
    acting_offset_ = nn::offset_of_rank(counts, reducer_.rank());
  } else if (update_stats && count > 0) {
    policy_.normalizer().update(gathered_raw_.data(), count);
  }
  policy_.normalizer().normalize(gathered_raw_.data(), gathered_obs_.data(), count);
}

void Ppo::collect_rollout(VecEnv& env) {
  if (env.num_envs() != num_envs_ || env.obs_dim() != obs_dim_ || env.action_dim() != action_dim_)
    throw std::invalid_argument("Ppo::collect_rollout: env shape differs from the one Ppo was built for");
  if (!started_) {
    current_ = env.reset(config_.seed);
    started_ = true;
  }
  const bool imitate = config_.uses_imitation();
  if (imitate && current_.guide_actions.size() != static_cast<size_t>(num_envs_) * action_dim_)
    throw std::invalid_argument("Ppo::collect_rollout: imitation_coef is set but the env gives no guide actions");
  storage_.begin_rollout();
  rollout_reward_sum_ = 0.0;
  for (int t = 0; t < config_.horizon; ++t) {
    // The policy is queried only for envs at a decision time.
    int acting = 0;
    for (int e = 0; e < num_envs_; ++e)
      if (current_.decision_mask[static_cast<size_t>(e)]) acting_envs_[static_cast<size_t>(acting++)] = e;
    gather_normalized(current_.observations.data(), acting_envs_, acting, true);
    // the selector's choice or the env's held columns leave some columns without effect
    const bool some_columns = choices_ > 0 || !current_.decision_columns.empty();
    if (acting > 0) {
      const float* mean = policy_.actor().forward(gathered_obs_.data(), acting);
      nn::Random noise_stream(config_.seed,
                              nn::stream_key(kActionNoise, static_cast<uint64_t>(iteration_), static_cast<uint64_t>(t)));
      // the step's rows over every rank draw from one stream, this rank's after the ranks' before
      noise_stream.discard_normals(static_cast<uint64_t>(acting_offset_) * static_cast<uint64_t>(gaussian_dim_));
      nn::fill_standard_normal(noise_.data(), static_cast<int64_t>(acting) * gaussian_dim_, noise_stream);
      const nn::DiagGaussian<float> policy{mean, policy_.log_std().data(), true, acting, gaussian_dim_};
      nn::gaussian_sample(policy, noise_.data(), sampled_.data());
      const float* logits = nullptr;
      if (choices_ > 0) {  // the interface choice, from its own stream
        logits = policy_.selector().forward(gathered_obs_.data(), acting);
        nn::Random choice_stream(config_.seed,
                                 nn::stream_key(kChoiceNoise, static_cast<uint64_t>(iteration_), static_cast<uint64_t>(t)));
        choice_stream.discard(static_cast<uint64_t>(acting_offset_));
        nn::categorical_sample(logits, acting, choices_, choice_stream, gathered_choice_.data());
      }
      const float* scored = sampled_.data();
      if (some_columns) {  // the likelihood of the columns in effect
        std::memcpy(scored_.data(), sampled_.data(), sizeof(float) * static_cast<size_t>(acting) * gaussian_dim_);
        for (int i = 0; i < acting; ++i) {
          const int e = acting_envs_[static_cast<size_t>(i)];
          uint8_t* columns = columns_.data() + static_cast<size_t>(e) * action_dim_;
          if (current_.decision_columns.empty()) std::fill_n(columns, action_dim_, static_cast<uint8_t>(1));
          else std::memcpy(columns, current_.decision_columns.data() + static_cast<size_t>(e) * action_dim_, static_cast<size_t>(action_dim_));
          if (choices_ > 0) {  // only the chosen interface's block takes effect
            const int block = policy_.block_dim(), chosen = gathered_choice_[static_cast<size_t>(i)];
            for (int j = 0; j < gaussian_dim_; ++j)
              if (j / block != chosen) columns[j] = 0;
          }
          hold_inactive_columns(mean + static_cast<size_t>(i) * gaussian_dim_, columns, gaussian_dim_, scored_.row(i));
        }
        scored = scored_.data();
      }
      if (choices_ > 0)  // the joint likelihood log p(g) + log N(block g), as the update scores it
        option_log_prob(policy, scored, logits, choices_, gathered_choice_.data(), gathered_log_prob_.data(),
                        static_cast<float*>(nullptr));
      else
        nn::gaussian_log_prob(policy, scored, gathered_log_prob_.data());
      const float* value = critic_.forward(gathered_obs_.data(), acting);
      for (int i = 0; i < acting; ++i) {
        const int e = acting_envs_[static_cast<size_t>(i)];
        std::memcpy(batch_obs_.row(e), gathered_obs_.row(i), sizeof(float) * obs_dim_);
        std::memcpy(batch_actions_.row(e), sampled_.row(i), sizeof(float) * gaussian_dim_);
        if (choices_ > 0) batch_actions_.row(e)[gaussian_dim_] = static_cast<float>(gathered_choice_[static_cast<size_t>(i)]);
        batch_log_prob_[static_cast<size_t>(e)] = gathered_log_prob_[static_cast<size_t>(i)];
        batch_value_[static_cast<size_t>(e)] = value[i];
        if (imitate)
          std::memcpy(batch_guides_.row(e), current_.guide_actions.data() + static_cast<size_t>(e) * action_dim_,
                      sizeof(float) * action_dim_);
      }
    }
    storage_.begin_decisions(current_.decision_mask.data(), batch_obs_.data(), batch_actions_.data(),
                             batch_log_prob_.data(), batch_value_.data(), imitate ? batch_guides_.data() : nullptr,
                             some_columns ? columns_.data() : nullptr);
    // Budgeted MoI: a decision taken at this step pays the option cost in its first reward.
    const double cost = config_.option_cost * option_cost_ramp_;
    if (cost > 0.0)
      for (int e = 0; e < num_envs_; ++e)
        costed_rewards_[static_cast<size_t>(e)] = current_.decision_mask[static_cast<size_t>(e)] ? static_cast<float>(cost) : 0.0f;
    current_ = env.step(batch_actions_.data());

    // Truncated episodes bootstrap from the value of their last observation.
    int truncated = 0;
    for (int e = 0; e < num_envs_; ++e)
      if (current_.truncated[static_cast<size_t>(e)]) acting_envs_[static_cast<size_t>(truncated++)] = e;
    if (truncated > 0) {
      gather_normalized(current_.final_observations.data(), acting_envs_, truncated, false);
      const float* value = critic_.forward(gathered_obs_.data(), truncated);
      for (int i = 0; i < truncated; ++i) truncation_value_[static_cast<size_t>(acting_envs_[static_cast<size_t>(i)])] = value[i];
    }
    const float* rewards = current_.rewards.data();
    if (cost > 0.0) {
      for (int e = 0; e < num_envs_; ++e)
        costed_rewards_[static_cast<size_t>(e)] = current_.rewards[static_cast<size_t>(e)] - costed_rewards_[static_cast<size_t>(e)];
      rewards = costed_rewards_.data();
    }
    storage_.add_step(rewards, current_.terminated.data(), current_.truncated.data(), truncation_value_.data());
    for (int e = 0; e < num_envs_; ++e) rollout_reward_sum_ += current_.rewards[static_cast<size_t>(e)];
  }
  // Decisions that end at the rollout boundary bootstrap from V(o_T); running ones carry over.
  int deciding = 0;
  for (int e = 0; e < num_envs_; ++e)
    if (current_.decision_mask[static_cast<size_t>(e)]) acting_envs_[static_cast<size_t>(deciding++)] = e;
  if (deciding > 0) {
    gather_normalized(current_.observations.data(), acting_envs_, deciding, false);
    const float* value = critic_.forward(gathered_obs_.data(), deciding);
    for (int i = 0; i < deciding; ++i) next_value_[static_cast<size_t>(acting_envs_[static_cast<size_t>(i)])] = value[i];
  }
  storage_.end_rollout(current_.decision_mask.data(), next_value_.data());
}

PpoUpdateStats Ppo::update() {
  PpoUpdateStats stats;
  stats.env_steps = static_cast<int64_t>(config_.horizon) * global_envs_;
  double reward_sum = rollout_reward_sum_;
  reducer_.sum(std::span<double>(&reward_sum, 1));
  stats.mean_reward = reward_sum / static_cast<double>(stats.env_steps);
  stats.option_cost = config_.option_cost * option_cost_ramp_;
  // the ramp opens after rollouts that earned more than the gate, for the next rollout on
  if (config_.option_cost > 0.0 && stats.mean_reward > config_.option_cost_gate)
    option_cost_ramp_ = std::min(1.0, option_cost_ramp_ + config_.option_cost_ramp);
  compute_advantages(storage_, config_.lambda);
  const auto completed = storage_.completed();
  // Decision indices over every rank: rank order, env-major within a rank (as one process's env
  // order), so this rank's decisions are [offset, offset + local_count).
  const int local_count = static_cast<int>(completed.size());
  const auto rank_counts = reducer_.counts(local_count);
  const int offset = static_cast<int>(nn::offset_of_rank(rank_counts, reducer_.rank()));
  const int count = static_cast<int>(nn::total_count(rank_counts));
  stats.decisions = count;
  if (choices_ > 0) {
    std::vector<double> choice_counts(static_cast<size_t>(choices_), 0.0);
    for (const int32_t slot : completed) choice_counts[static_cast<size_t>(storage_.action(slot)[gaussian_dim_])] += 1.0;
    reducer_.sum(std::span<double>(choice_counts));
    stats.choice_counts.assign(choice_counts.begin(), choice_counts.end());
  }
  if (count == 0) {
    ++iteration_;
    return stats;
  }
  // every rank normalises the whole update's advantages, in one process's order
  float* advantage = reducer_.distributed() ? local_advantage_.data() : flat_advantage_.data();
  for (int i = 0; i < local_count; ++i) advantage[i] = storage_.advantages()[static_cast<size_t>(completed[static_cast<size_t>(i)])];
  if (reducer_.distributed()) {
    std::vector<int64_t> counts(rank_counts.begin(), rank_counts.end());
    reducer_.communicator().all_gather_varying(std::span<const float>(advantage, static_cast<size_t>(local_count)),
                                               counts, std::span<float>(flat_advantage_.data(), static_cast<size_t>(count)));
  }
  if (config_.normalize_advantage) normalize_advantages(flat_advantage_.data(), count);

  const int minibatches = std::max(1, (count + config_.minibatch_size - 1) / config_.minibatch_size);
  const double actor_lr = config_.actor_lr.value(iteration_);
  const double critic_lr = config_.critic_lr.value(iteration_);
  const bool imitate = config_.uses_imitation();
  const double imitation_coef = imitate ? config_.imitation_coef.value(iteration_) : 0.0;
  stats.imitation_coef = imitation_coef;
  for (int i = 0; i < count; ++i) order_[static_cast<size_t>(i)] = i;
  for (int epoch = 0; epoch < config_.epochs; ++epoch) {
    // Fisher-Yates with a stream keyed by (iteration, epoch): same seed, same minibatches.
    nn::Random shuffle(config_.seed, nn::stream_key(kShuffle, static_cast<uint64_t>(iteration_), static_cast<uint64_t>(epoch)));
    for (int i = count - 1; i > 0; --i)
      std::swap(order_[static_cast<size_t>(i)], order_[shuffle.next_u64() % static_cast<uint64_t>(i + 1)]);
    for (int mb = 0; mb < minibatches; ++mb) {
      // Minibatch sizes differ by at most one when count is not a multiple of their number.
      const int begin = static_cast<int>(static_cast<int64_t>(count) * mb / minibatches);
      const int end = static_cast<int>(static_cast<int64_t>(count) * (mb + 1) / minibatches);
      const int global_batch = end - begin;
      // this rank's members of the minibatch, in the minibatch's order (all of it with one rank)
      int batch = 0;
      for (int i = begin; i < end; ++i) {
        const int flat = order_[static_cast<size_t>(i)];
        if (flat >= offset && flat < offset + local_count) mb_flat_[static_cast<size_t>(batch++)] = flat;
      }
      // a gather of whole rows: threads split the rows, any split copies the same values
#pragma omp parallel for schedule(static) if (static_cast<int64_t>(batch) * obs_dim_ > (1 << 18))
      for (int i = 0; i < batch; ++i) {
        const int flat = mb_flat_[static_cast<size_t>(i)];
        const int slot = completed[static_cast<size_t>(flat - offset)];
        const size_t s = static_cast<size_t>(slot), b = static_cast<size_t>(i);
        std::memcpy(mb_obs_.row(i), storage_.observation(slot), sizeof(float) * obs_dim_);
        std::memcpy(mb_actions_.row(i), storage_.action(slot), sizeof(float) * action_dim_);
        mb_slots_[b] = slot;
        if (imitate) std::memcpy(mb_guides_.row(i), storage_.guide(slot), sizeof(float) * action_dim_);
        mb_old_log_prob_[b] = storage_.log_probs()[s];
        mb_old_value_[b] = storage_.values()[s];
        mb_return_[b] = storage_.returns()[s];
        mb_advantage_[b] = flat_advantage_[static_cast<size_t>(flat)];
      }
      nn::Mlp<float>& actor = policy_.actor();
      PpoLossTerms terms;
      ImitationTerms imitation;
      if (batch > 0) {
        const float* mean = actor.forward(mb_obs_.data(), batch);
        // the Gaussian part of the rows (the whole row without a selector)
        float* gaussian_actions = mb_actions_.data();
        if (choices_ > 0) {
          for (int i = 0; i < batch; ++i) {
            std::memcpy(mb_gaussian_.row(i), mb_actions_.row(i), sizeof(float) * gaussian_dim_);
            mb_choice_[static_cast<size_t>(i)] = static_cast<int>(mb_actions_.row(i)[gaussian_dim_]);
          }
          gaussian_actions = mb_gaussian_.data();
        }
        for (int i = 0; i < batch; ++i)
          if (const uint8_t* columns = storage_.columns(mb_slots_[static_cast<size_t>(i)]))
            hold_inactive_columns(mean + static_cast<size_t>(i) * gaussian_dim_, columns, gaussian_dim_,
                                  gaussian_actions + static_cast<size_t>(i) * gaussian_dim_);
        const nn::DiagGaussian<float> policy{mean, policy_.log_std().data(), true, batch, gaussian_dim_};
        const float* logits = nullptr;
        if (choices_ > 0) {  // the joint likelihood log p(g) + log N(block g) (rl/option_likelihood.hpp)
          logits = policy_.selector().forward(mb_obs_.data(), batch);
          option_log_prob(policy, gaussian_actions, logits, choices_, mb_choice_.data(), mb_log_prob_.data(),
                          mb_entropy_.data());
        } else {
          nn::gaussian_log_prob(policy, gaussian_actions, mb_log_prob_.data());
          nn::gaussian_entropy(policy, mb_entropy_.data());
        }
        const float* value = critic_.forward(mb_obs_.data(), batch);
        terms = ppo_loss<float>(config_.loss, batch, mb_log_prob_.data(), mb_old_log_prob_.data(), mb_advantage_.data(),
                                value, mb_old_value_.data(), mb_return_.data(), mb_entropy_.data(), d_log_prob_.data(),
                                d_value_.data(), d_entropy_.data(), global_batch);
        std::fill(d_mean_.data(), d_mean_.data() + static_cast<size_t>(batch) * gaussian_dim_, 0.0f);
        if (choices_ > 0) {
          std::fill(d_logits_.data(), d_logits_.data() + static_cast<size_t>(batch) * choices_, 0.0f);
          option_log_prob_backward(policy, gaussian_actions, logits, choices_, mb_choice_.data(), d_log_prob_.data(),
                                   d_entropy_.data(), d_mean_.data(), d_logits_.data());
        } else {
          nn::gaussian_log_prob_backward(policy, gaussian_actions, d_log_prob_.data(), {d_mean_.data(), nullptr});
        }
        if (imitate)
          imitation = imitation_loss<float>(batch, action_dim_, mean, policy_.log_std().data(), mb_guides_.data(), imitation_coef,
                                            d_mean_.data(), global_batch);
        // The Gaussian's entropy depends only on the fixed log-std, so d_entropy reaches only the
        // selector.
        actor.backward(d_mean_.data(), nullptr, false);
        critic_.backward(d_value_.data(), nullptr, false);
        if (choices_ > 0) policy_.selector().backward(d_logits_.data(), nullptr, false);
      } else {  // none of this minibatch's rows are this rank's: it adds zero gradients
        std::ranges::fill(actor.gradients(), 0.0f);
        std::ranges::fill(critic_.gradients(), 0.0f);
        if (choices_ > 0) std::ranges::fill(policy_.selector().gradients(), 0.0f);
      }
      if (reducer_.distributed()) sum_over_ranks(terms, imitation);
      double norm = 0.0;
      if (choices_ > 0) {
        nn::Mlp<float>& selector = policy_.selector();
        norm = nn::clip_grad_norm<float>({actor.gradients(), critic_.gradients(), selector.gradients()}, config_.max_grad_norm);
        selector_adam_.step(selector.parameters(), selector.gradients(), actor_lr * lr_factor_);
      } else {
        norm = nn::clip_grad_norm<float>({actor.gradients(), critic_.gradients()}, config_.max_grad_norm);
      }
      actor_adam_.step(actor.parameters(), actor.gradients(), actor_lr * lr_factor_);
      critic_adam_.step(critic_.parameters(), critic_.gradients(), critic_lr * lr_factor_);
      if (config_.desired_kl > 0.0) {
        if (terms.approx_kl > 2.0 * config_.desired_kl) lr_factor_ /= 1.5;
        else if (terms.approx_kl < 0.5 * config_.desired_kl) lr_factor_ *= 1.5;
        lr_factor_ = std::clamp(lr_factor_, 0.01, 100.0);
      }

      const double w = 1.0 / (config_.epochs * minibatches);
      stats.loss.policy += w * terms.policy;
      stats.loss.value += w * terms.value;
      stats.loss.entropy += w * terms.entropy;
      stats.loss.total += w * terms.total;
      stats.loss.clip_fraction += w * terms.clip_fraction;
      stats.loss.approx_kl += w * terms.approx_kl;
      stats.grad_norm += w * norm;
      stats.imitation.loss += w * imitation.loss;
      stats.imitation.rms_error += w * imitation.rms_error;
      ++stats.minibatches;
    }
  }
  stats.lr_factor = lr_factor_;
  ++iteration_;
  return stats;
}

void Ppo::sum_over_ranks(PpoLossTerms& terms, ImitationTerms& imitation) {
  nn::Mlp<float>& actor = policy_.actor();
  if (choices_ > 0) reducer_.sum({actor.gradients(), critic_.gradients(), policy_.selector().gradients()});
  else reducer_.sum({actor.gradients(), critic_.gradients()});
  // each rank's terms are its rows' shares of the minibatch's means
  double values[8] = {terms.policy,        terms.value,     terms.entropy,  terms.total,
                      terms.clip_fraction, terms.approx_kl, imitation.loss, imitation.mean_square};
  reducer_.sum(std::span<double>(values));
  terms = {values[0], values[1], values[2], values[3], values[4], values[5]};
  imitation.loss = values[6];
  imitation.mean_square = values[7];
  imitation.rms_error = std::sqrt(values[7]);
}

void Ppo::save_learner(nn::Checkpoint& checkpoint) const {
  save_policy(checkpoint);
  nn::save_mlp(checkpoint, "ppo.critic", critic_);
  nn::save_adam(checkpoint, "ppo.actor_adam", actor_adam_);
  nn::save_adam(checkpoint, "ppo.critic_adam", critic_adam_);
  checkpoint.put("ppo.lr_factor", {1}, std::span<const double>(&lr_factor_, 1));
  storage_.save_carried(checkpoint, "ppo.carried");
  if (choices_ > 0) {
    nn::save_adam(checkpoint, "ppo.selector_adam", selector_adam_);
    checkpoint.put("ppo.option_cost_ramp", {1}, std::span<const double>(&option_cost_ramp_, 1));
  }
}

void Ppo::load_learner(const nn::Checkpoint& checkpoint) {
  load_policy(checkpoint);
  nn::load_mlp(checkpoint, "ppo.critic", critic_);
  nn::load_adam(checkpoint, "ppo.actor_adam", actor_adam_);
  nn::load_adam(checkpoint, "ppo.critic_adam", critic_adam_);
  lr_factor_ = 1.0;  // learners saved before the adaptive rate existed ran at factor 1
  if (checkpoint.contains("ppo.lr_factor")) checkpoint.get("ppo.lr_factor", {1}, std::span<double>(&lr_factor_, 1));
  // decisions running across the rollout boundary (learners saved before these were kept had
  // none: every decision of theirs lasted one step)
  if (checkpoint.contains("ppo.carried.running")) storage_.load_carried(checkpoint, "ppo.carried");
  if (choices_ > 0) {
    nn::load_adam(checkpoint, "ppo.selector_adam", selector_adam_);
    checkpoint.get("ppo.option_cost_ramp", {1}, std::span<double>(&option_cost_ramp_, 1));
  }
}

void Ppo::save_policy(nn::Checkpoint& checkpoint) const {
  policy_.save(checkpoint);
  const double iteration = static_cast<double>(iteration_);
  checkpoint.put("ppo.iteration", {1}, std::span<const double>(&iteration, 1));
}

void Ppo::load_policy(const nn::Checkpoint& checkpoint) {
  policy_.load_into(checkpoint);
  double iteration = 0.0;
  checkpoint.get("ppo.iteration", {1}, std::span<double>(&iteration, 1));
  iteration_ = static_cast<int64_t>(iteration);
}

}  // namespace mpyr::rl
