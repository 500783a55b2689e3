// Size profiles of the pyramid levels.
#include "pyramid/level_spec.hpp"

#include <stdexcept>

namespace mpyr::pyramid {

LevelSizes level_sizes(const std::string& profile, int level) {
  if (profile == "paper") {
    // Appendix, decoder table: task encoders (1536, 1024, 512); latent heads (2048, 1024, 512),
    // except the first decoder's action head (3096, 2048, 1024). PULSE's prior has the encoder's
    // trunk.
    return {{1536, 1024, 512},
            {1536, 1024, 512},
            level == 1 ? std::vector<int>{3096, 2048, 1024} : std::vector<int>{2048, 1024, 512}};
  }
  if (profile == "compact") {
    // Sized for 2 CPU cores (docs/pyramid.md, "Compact profile"): the whole distillation step
    // (teacher, encoder, prior, decoder forward and backward) in about the simulation's time.
    return {{512, 256}, {256, 256}, {512, 512}};
  }
  throw std::invalid_argument("pyramid profile '" + profile + "': expected compact or paper");
}

}  // namespace mpyr::pyramid
