// What one pyramid level reads, what it emits and how many control steps one of its decisions
// covers (paper, "Recursive Temporal Interfaces"). Level 1: D1(z1, s^p) -> 69 PD actions every
// control step; level l > 1: D_l(z_l, s^p, phase j) -> a child latent z_(l-1) at each of its
// M_l child boundaries. The encoder q_l(z | s^p, goal) and the prior p_l(z | s^p) share the
// proprioception s^p; the goal is what the tracking latent controller sees of the reference.
#pragma once

#include <string>
#include <vector>

namespace mpyr::pyramid {

struct LevelSpec {
  int level = 1;          // 1, 2, 3
  int horizon = 1;        // H_l: control steps per decision (1, 5, 10)
  int phases = 0;         // M_l = H_l / H_(l-1) children per block; 0 for level 1 (no phase input)
  int latent_dim = 32;    // z_l
  int output_dim = 69;    // what the decoder emits: actions (level 1) or a child latent
  int proprio_dim = 358;  // s^p, the first columns of the tracking observation
  int goal_dim = 576;     // the encoder's goal columns after s^p
  // Control-step offsets of the reference frames whose reference observations (576 each) form
  // the goal: {1} for level 1 (the teacher's goal, the next frame); e.g. {5} ("future single,
  // horizon 5") for level 2.
  std::vector<int> goal_offsets = {1};
  double logvar_min = -5.0, logvar_max = 2.0;  // log-variance clamp of encoder and prior (PULSE)

  // Input widths of the three networks.
  int encoder_input() const { return proprio_dim + goal_dim; }
  int prior_input() const { return proprio_dim; }
  int decoder_input() const { return latent_dim + proprio_dim + phases; }
  // H_(l-1): control steps between two child decisions (1 for level 1 and 2, 5 for level 3).
  int child_horizon() const { return phases > 0 ? horizon / phases : 1; }
};

// Hidden sizes of one level's networks (SiLU; the heads are linear).
struct LevelSizes {
  std::vector<int> encoder, prior, decoder;
};

// The size profiles: "paper" (the appendix's decoder table) and "compact" (sized for the 2-core
// CPU budget, docs/pyramid.md). Throws std::invalid_argument naming the profile otherwise.
LevelSizes level_sizes(const std::string& profile, int level);

}  // namespace mpyr::pyramid
