// VaeTrainer: forward, the three loss terms, backward, clipping and Adam for one minibatch.
#include "pyramid/vae_trainer.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>
#include <utility>

#include "nn/gaussian.hpp"
#include "nn/grad_clip.hpp"
#include "nn/state_io.hpp"
#include "pyramid/distill_losses.hpp"

namespace mpyr::pyramid {
namespace {

nn::Adam<float> adam_for(const nn::Mlp<float>& network) {
  return nn::Adam<float>(static_cast<int64_t>(network.parameters().size()));
}

// One decoder input row: [latent; s^p; one-hot phase (when the level has phases)].
void write_decoder_row(float* row, const float* latent, int latent_dim, const float* proprio, int proprio_dim,
                       int phases, int phase) {
  std::memcpy(row, latent, sizeof(float) * latent_dim);
  std::memcpy(row + latent_dim, proprio, sizeof(float) * proprio_dim);
  if (phases > 0) {
    std::fill(row + latent_dim + proprio_dim, row + latent_dim + proprio_dim + phases, 0.0f);
    row[latent_dim + proprio_dim + phase] = 1.0f;
  }
}

// Rows of the action term: the children's, or action_rows with a parent each.
int action_row_count(const VaeMinibatch& batch) {
  if (batch.action_targets == nullptr) return 0;
  return batch.action_parent ? batch.action_rows : batch.children;
}

}  // namespace

VaeTrainer::VaeTrainer(LatentLevel& level, std::vector<LatentLevel*> frozen_path, nn::Communicator& communicator)
    : level_(level),
      frozen_path_(std::move(frozen_path)),
      reducer_(communicator),
      encoder_adam_(adam_for(level.encoder())),
      prior_adam_(adam_for(level.prior())),
      decoder_adam_(adam_for(level.decoder())) {}

VaeStepTerms VaeTrainer::step(const VaeMinibatch& batch, const VaeWeights& weights) {
  nn::Mlp<float>& encoder = level_.encoder();
  nn::Mlp<float>& prior = level_.prior();
  nn::Mlp<float>& decoder = level_.decoder();
  const int rows = batch.blocks, children = batch.children;
  const bool local_rows = rows > 0 && children > 0;
  // the whole minibatch's blocks, children, AR(1) pairs and action rows (this rank's alone with
  // one rank)
  int all_blocks = rows, all_children = children, all_pairs = 0, all_action_rows = action_row_count(batch);
  if (reducer_.distributed()) {
    double counts[4] = {static_cast<double>(rows), static_cast<double>(children),
                        static_cast<double>(ar1_pairs(batch.continues, rows)), static_cast<double>(all_action_rows)};
    reducer_.sum(std::span<double>(counts));
    all_blocks = static_cast<int>(counts[0]);
    all_children = static_cast<int>(counts[1]);
    all_pairs = static_cast<int>(counts[2]);
    all_action_rows = static_cast<int>(counts[3]);
  }
  if (all_blocks == 0 || all_children == 0) return {};
  VaeStepTerms terms;
  if (local_rows) {
    terms = gradients(batch, weights, all_blocks, all_children, all_pairs, all_action_rows);
  } else {  // none of the minibatch's rows are this rank's: it adds zero gradients
    for (nn::Mlp<float>* network : {&encoder, &prior, &decoder})
      std::ranges::fill(network->gradients(), 0.0f);
  }
  if (reducer_.distributed()) {
    reducer_.sum({encoder.gradients(), prior.gradients(), decoder.gradients()});
    double values[4] = {terms.reconstruction, terms.kl, terms.ar1, terms.action};
    reducer_.sum(std::span<double>(values));
    terms = {values[0], values[1], values[2], 0.0, values[3]};
  }
  terms.grad_norm = nn::clip_grad_norm<float>(
      {encoder.gradients(), prior.gradients(), decoder.gradients()}, weights.max_grad_norm);
  encoder_adam_.step(encoder.parameters(), encoder.gradients(), weights.lr);
  prior_adam_.step(prior.parameters(), prior.gradients(), weights.lr);
  decoder_adam_.step(decoder.parameters(), decoder.gradients(), weights.lr);
  return terms;
}

VaeStepTerms VaeTrainer::gradients(const VaeMinibatch& batch, const VaeWeights& weights, int all_blocks,
                                   int all_children, int all_pairs, int all_action_rows) {
  const LevelSpec& spec = level_.spec();
  nn::Mlp<float>& encoder = level_.encoder();
  nn::Mlp<float>& prior = level_.prior();
  nn::Mlp<float>& decoder = level_.decoder();
  const int rows = batch.blocks, children = batch.children, d = spec.latent_dim;
  const int p = spec.proprio_dim, in_width = spec.encoder_input(), dec_width = spec.decoder_input();
  const int out = spec.output_dim;
  VaeStepTerms terms;
  for (nn::Tensor<float>* t : {&mean_q_, &log_std_q_, &mean_p_, &log_std_p_, &z_, &d_z_, &d_mean_q_,
                               &d_log_std_q_, &d_mean_p_, &d_log_std_p_})
    t->resize(rows, d);
  prior_in_.resize(rows, p);
  d_heads_q_.resize(rows, 2 * d);
  d_heads_p_.resize(rows, 2 * d);
  decoder_in_.resize(children, dec_width);
  d_decoder_in_.resize(children, dec_width);
  d_out_.resize(children, out);
  kl_.assign(static_cast<size_t>(rows), 0.0f);
  d_kl_.assign(static_cast<size_t>(rows), static_cast<float>(weights.kl / all_blocks));

  // forward: posterior, prior (on the block's s^p), reparameterised latent, decoded children
  for (int r = 0; r < rows; ++r)
    std::memcpy(prior_in_.row(r), batch.encoder_inputs + static_cast<size_t>(r) * in_width,
                sizeof(float) * p);
  const float* heads_q = encoder.forward(batch.encoder_inputs, rows);
  const float* heads_p = prior.forward(prior_in_.data(), rows);
  split_gaussian_head(spec, heads_q, rows, mean_q_.data(), log_std_q_.data());
  split_gaussian_head(spec, heads_p, rows, mean_p_.data(), log_std_p_.data());
  const nn::DiagGaussian<float> q{mean_q_.data(), log_std_q_.data(), false, rows, d};
  const nn::DiagGaussian<float> pr{mean_p_.data(), log_std_p_.data(), false, rows, d};
  nn::gaussian_sample(q, batch.noise, z_.data());
  for (int c = 0; c < children; ++c) {
    const int b = batch.child_block ? batch.child_block[c] : c;
    const float* proprio = batch.child_proprio
                               ? batch.child_proprio + static_cast<size_t>(c) * p
                               : batch.encoder_inputs + static_cast<size_t>(b) * in_width;
    write_decoder_row(decoder_in_.row(c), z_.row(b), d, proprio, p, spec.phases,
                      spec.phases > 0 ? batch.child_phase[c] : 0);
  }
  const float* decoded = decoder.forward(decoder_in_.data(), children);

  // losses and their gradients
  std::fill(d_out_.data(), d_out_.data() + static_cast<size_t>(children) * out, 0.0f);
  terms.reconstruction = reconstruction_l2<float>(decoded, batch.targets, children, out,
                                                  d_out_.data(), 1.0f, all_children);
  if (batch.action_targets != nullptr && weights.action > 0.0 && all_action_rows > 0)
    terms.action = action_term(batch, decoded, weights.action, all_action_rows);
  decoder.backward(d_out_.data(), d_decoder_in_.data(), false);
  std::fill(d_z_.data(), d_z_.data() + static_cast<size_t>(rows) * d, 0.0f);
  for (int c = 0; c < children; ++c) {  // a block's latent feeds every one of its children
    float* dz = d_z_.row(batch.child_block ? batch.child_block[c] : c);
    const float* g = d_decoder_in_.row(c);
    for (int j = 0; j < d; ++j) dz[j] += g[j];
  }
  for (nn::Tensor<float>* t : {&d_mean_q_, &d_log_std_q_, &d_mean_p_, &d_log_std_p_})
    std::fill(t->data(), t->data() + static_cast<size_t>(rows) * d, 0.0f);
  nn::gaussian_sample_backward(q, batch.noise, d_z_.data(),
                               {d_mean_q_.data(), d_log_std_q_.data()});
  nn::gaussian_kl(q, pr, kl_.data());
  for (int r = 0; r < rows; ++r) terms.kl += kl_[static_cast<size_t>(r)];
  terms.kl /= all_blocks;
  nn::gaussian_kl_backward(q, pr, d_kl_.data(), {d_mean_q_.data(), d_log_std_q_.data()},
                           {d_mean_p_.data(), d_log_std_p_.data()});
  terms.ar1 = ar1_masked_l2<float>(mean_q_.data(), batch.continues, rows, d,
                                   static_cast<float>(weights.ar1_phi), d_mean_q_.data(),
                                   static_cast<float>(weights.ar1), all_pairs);
  split_gaussian_head_backward(spec, heads_q, rows, d_mean_q_.data(), d_log_std_q_.data(),
                               d_heads_q_.data());
  split_gaussian_head_backward(spec, heads_p, rows, d_mean_p_.data(), d_log_std_p_.data(),
                               d_heads_p_.data());
  encoder.backward(d_heads_q_.data(), nullptr, false);
  prior.backward(d_heads_p_.data(), nullptr, false);
  return terms;
}

double VaeTrainer::action_term(const VaeMinibatch& batch, const float* decoded, double weight,
                               int all_action_rows) {
  const int levels = static_cast<int>(frozen_path_.size());
  if (levels != level_.spec().level - 1)
    throw std::logic_error("VaeTrainer: the action term needs the frozen levels " +
                           std::to_string(level_.spec().level - 1) + "..1 below level " +
                           std::to_string(level_.spec().level) + ", got " + std::to_string(levels));
  const int rows = action_row_count(batch), out = level_.spec().output_dim;
  path_in_.resize(static_cast<size_t>(levels));
  path_d_in_.resize(static_cast<size_t>(levels));
  path_d_out_.resize(static_cast<size_t>(levels));
  // forward: each frozen decoder on the output above it, the row's s^p and its phase
  const float* above = decoded;
  int above_width = out;
  for (int k = 0; k < levels; ++k) {
    LatentLevel& frozen = *frozen_path_[static_cast<size_t>(k)];
    const LevelSpec& fs = frozen.spec();
    const float* proprio = fs.level == 1 ? batch.action_proprio1 : batch.action_proprio2;
    if (proprio == nullptr || (fs.phases > 0 && batch.action_phase == nullptr))
      throw std::logic_error("VaeTrainer: the action term's rows lack level " + std::to_string(fs.level) +
                             "'s s^p or phases");
    nn::Mlp<float>& decoder = frozen.decoder();
    const int p = fs.proprio_dim;
    nn::Tensor<float>& in = path_in_[static_cast<size_t>(k)];
    in.resize(rows, decoder.input_size());
    for (int r = 0; r < rows; ++r) {
      const int source = k == 0 && batch.action_parent ? batch.action_parent[r] : r;
      write_decoder_row(in.row(r), above + static_cast<size_t>(source) * above_width, above_width,
                        proprio + static_cast<size_t>(r) * p, p, fs.phases, fs.phases > 0 ? batch.action_phase[r] : 0);
    }
    above = decoder.forward(in.data(), rows);  // frozen: its own gradients are computed and unused
    above_width = decoder.output_size();
  }
  nn::Tensor<float>& d_actions = path_d_out_[static_cast<size_t>(levels - 1)];
  d_actions.resize(rows, above_width);
  std::fill(d_actions.data(), d_actions.data() + static_cast<size_t>(rows) * above_width, 0.0f);
  const double loss = reconstruction_l2<float>(above, batch.action_targets, rows, above_width, d_actions.data(),
                                               static_cast<float>(weight), all_action_rows);
  // backward through the path; the topmost input gradient lands on the trained decoder's output
  for (int k = levels - 1; k >= 0; --k) {
    nn::Mlp<float>& decoder = frozen_path_[static_cast<size_t>(k)]->decoder();
    nn::Tensor<float>& d_in = path_d_in_[static_cast<size_t>(k)];
    d_in.resize(rows, decoder.input_size());
    decoder.backward(path_d_out_[static_cast<size_t>(k)].data(), d_in.data(), false);
    const int width = k == 0 ? out : frozen_path_[static_cast<size_t>(k - 1)]->decoder().output_size();
    if (k > 0) {
      nn::Tensor<float>& d_above = path_d_out_[static_cast<size_t>(k - 1)];
      d_above.resize(rows, width);
      for (int r = 0; r < rows; ++r) std::memcpy(d_above.row(r), d_in.row(r), sizeof(float) * width);
      continue;
    }
    for (int r = 0; r < rows; ++r) {
      float* d = d_out_.row(batch.action_parent ? batch.action_parent[r] : r);
      const float* g = d_in.row(r);
      for (int j = 0; j < width; ++j) d[j] += g[j];
    }
  }
  return loss;
}

void VaeTrainer::save(nn::Checkpoint& checkpoint, const std::string& prefix) const {
  nn::save_adam(checkpoint, prefix + ".encoder_adam", encoder_adam_);
  nn::save_adam(checkpoint, prefix + ".prior_adam", prior_adam_);
  nn::save_adam(checkpoint, prefix + ".decoder_adam", decoder_adam_);
}

void VaeTrainer::load(const nn::Checkpoint& checkpoint, const std::string& prefix) {
  nn::load_adam(checkpoint, prefix + ".encoder_adam", encoder_adam_);
  nn::load_adam(checkpoint, prefix + ".prior_adam", prior_adam_);
  nn::load_adam(checkpoint, prefix + ".decoder_adam", decoder_adam_);
}

}  // namespace mpyr::pyramid
