// Edit locality (issue 15's editing benchmark): how long a one-decision edit at level l keeps the
// motion different. Every env starts on a clip's reference state at time 0 and tracks the clip
// through level l (the tracking encoder's mean at each level-l boundary, pyramid/clip_encoder.hpp:
// the level's tracking latent controller). Env 0 is never edited; at the boundary `edit_step`,
// env d = 1 .. directions decodes z + size sigma(s^p) (*) u_d instead of z for that one decision,
// with sigma the level's prior standard deviation at the env's state and u_d a seeded random
// unit direction (so the edit is `size` long in prior-normalised units); afterwards the encoder
// takes over again. The decay curve is the mean over directions of the mean body distance to env
// 0 after each step from the edit; an edit's locality is the number of control steps after the
// edit until that distance falls below `tolerance` for good (within the window; an edit that
// never settles counts as the whole window and is reported as unsettled). size 0: every env is
// env 0 to the bit, locality 0.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "engine/model.hpp"
#include "humanoid/motion_library.hpp"
#include "pyramid/pyramid_model.hpp"
#include "rl/humanoid_env.hpp"

namespace mpyr::pyramid {

struct EditConfig {
  int level = 1;
  int clip = 0;          // motion-library clip tracked from its time 0
  int edit_step = 10;    // control step of the edited decision: a multiple of H_l
  int window = 60;       // control steps observed after the edit
  double size = 2.0;     // edit length in prior standard deviations (>= 0)
  int directions = 8;    // edited envs
  double tolerance = 0.01;  // m: the body distance below which the motion is the unedited one
  uint64_t seed = 1;
};

struct EditResult {
  int level = 0, horizon = 0, edit_step = 0, window = 0;
  std::string clip;
  // [window]: mean over the settled-or-not directions of the body distance to the unedited env
  // after step edit_step + 1 + i (m)
  std::vector<double> decay_m;
  std::vector<int> locality;    // [directions] control steps until settled (window if never)
  std::vector<uint8_t> settled;  // [directions]
  double peak_m = 0.0;          // the largest mean distance of the decay curve
  double mean_locality = 0.0;   // mean of locality over directions
  int diverged = 0;             // envs whose physics diverged (left out of everything)
};

// Throws std::invalid_argument for a level the pyramid lacks, a clip outside the library, an
// edit step that is not a non-negative multiple of H_l, window or directions < 1, a negative size,
// a tolerance <= 0, or a clip shorter than edit_step + window control steps.
EditResult edit_locality(const engine::Model& model,
                         std::shared_ptr<const humanoid::MotionLibrary> motions,
                         rl::HumanoidEnvConfig env, PyramidModel& pyramid,
                         const EditConfig& config);

std::string edit_json(const EditResult& result);

}  // namespace mpyr::pyramid
