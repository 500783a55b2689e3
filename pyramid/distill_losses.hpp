// The loss terms of closed-loop distillation (paper appendix "Closed-Loop Interface Distillation";
// PULSE's _optimize_kin), each returning its value and adding scale * its gradient:
//   reconstruction  (1/B) sum_b || x_b - target_b ||_2     (unsquared L2 norm per row, as PULSE)
//   KL              (1/B) sum_b KL(q_b || p_b)              (nn::gaussian_kl, diagonal Gaussians)
//   AR(1)           (1/P) sum_(b, b-1 valid) || mu_b - phi mu_(b-1) ||_2 over the P valid pairs
// Rows of a minibatch are env-major in time order (row b follows row b-1 of the same env when
// continues[b] != 0), so AR(1) pairs never cross an episode start or another env.
#pragma once

namespace mpyr::pyramid {

// x, target: [rows, dim]; d_x (may be null) += scale * d/dx. A row with zero error contributes
// no gradient (the norm's subgradient 0). mean_over (0: rows) is what the mean divides by: a rank
// of a data-parallel run holds `rows` of a minibatch's mean_over, and the ranks' terms sum to it.
template <class T>
double reconstruction_l2(const T* x, const T* target, int rows, int dim, T* d_x, T scale = T(1),
                         int mean_over = 0);

// mean: [rows, dim]; continues: [rows], nonzero where row b-1 is the previous step of the same
// episode (continues[0] is ignored). Returns 0 without valid pairs. d_mean may be null.
// mean_over (0: the valid pairs) as above, counted in pairs.
template <class T>
double ar1_masked_l2(const T* mean, const unsigned char* continues, int rows, int dim, T phi,
                     T* d_mean, T scale = T(1), int mean_over = 0);
// The valid pairs of ar1_masked_l2: rows b >= 1 with continues[b] != 0.
int ar1_pairs(const unsigned char* continues, int rows);

}  // namespace mpyr::pyramid
