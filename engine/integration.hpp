// Last stage of step(): semi-implicit Euler. v <- v + h a, then q <- q (+) h v, with the free and
// ball joints' quaternions rotated by the body-frame angular velocity and renormalised.
#pragma once

#include "engine/model.hpp"

namespace mpyr::engine {

template <class L>
void integrate(const Model& model, double timestep, const L* qacc, L* qpos, L* qvel);

}  // namespace mpyr::engine
