// AR(1) smoothness penalty on latent sequences (paper appendix: weight 0.005, phi 0.99).
// Under an AR(1) prior z_t = phi z_{t-1} + noise, the negative log-likelihood of a sequence is
// proportional to sum ||z_t - phi z_{t-1}||^2; the penalty is its mean over transitions.
#pragma once

#include <cstdint>

namespace mpyr::nn {

// z: [steps, rows, dim] (step-major: rows are the environments of one step). Returns
// (1 / ((steps - 1) rows)) sum_{t >= 1} sum_rows ||z_t - phi z_{t-1}||^2 and, if d_z is not null,
// adds scale * dPenalty/dz into it. steps = 2 is the penalty between a previous and a current z.
template <class T>
double ar1_smoothness(const T* z, int steps, int rows, int dim, T phi, T* d_z = nullptr,
                      T scale = T(1));

}  // namespace mpyr::nn
