// Auxiliary imitation loss for PPO's actor (behaviour cloning of an env's guide actions, e.g. the
// reference pose a tracking task asks for): L_I = (1/B) sum_b sum_a (mu_ba - g_ba)^2 / (2 sigma_a^2),
// the Gaussian policy's negative log-likelihood of the guide up to a constant, so it is measured in
// the same units as the log-ratios of the PPO surrogate. Annealed to 0 it only shapes the start of
// training (docs/teacher.md).
#pragma once

namespace mpyr::rl {

struct ImitationTerms {
  double loss = 0.0;        // L_I
  double rms_error = 0.0;   // sqrt(mean over b, a of (mu - g)^2), in action units
  double mean_square = 0.0; // mean over b, a of (mu - g)^2 (what ranks sum before the root)
};

// mean, guide, d_mean: [batch, dim]; log_std: [dim]. Adds coef * dL_I/dmu into d_mean (when
// coef != 0) and returns the unweighted terms. mean_over (0: batch) as in ppo_loss: the rows of
// the minibatch the means run over, of which this call holds `batch`.
template <class T>
ImitationTerms imitation_loss(int batch, int dim, const T* mean, const T* log_std, const T* guide, double coef,
                              T* d_mean, int mean_over = 0);

}  // namespace mpyr::rl
