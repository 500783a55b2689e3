// Semi-implicit Euler over the lane type.
#include "engine/integration.hpp"

#include "engine/lane_math.hpp"

namespace mpyr::engine {

namespace {

// q <- q * exp(h w / 2) for a body-frame angular velocity w.
template <class L>
void integrate_quaternion(L* q, const L* w, const L& h) {
  const Vec3<L> omega{w[0], w[1], w[2]};
  const L speed = lane_sqrt(squared_norm(omega));
  const L angle = speed * h;
  // axis = omega / speed, guarded: a zero rotation leaves q unchanged.
  const L tiny = splat<L>(1e-12);
  const auto moving = speed > tiny;
  const L inv = splat<L>(1.0) / select(moving, speed, splat<L>(1.0));
  const Vec3<L> axis = select(moving, inv * omega, splat3<L>(1.0, 0.0, 0.0));
  const Quat<L> dq = axis_angle(axis, select(moving, angle, splat<L>(0.0)));
  const Quat<L> r = normalized(Quat<L>{q[0], q[1], q[2], q[3]} * dq);
  q[0] = r.w;
  q[1] = r.x;
  q[2] = r.y;
  q[3] = r.z;
}

}  // namespace

template <class L>
void integrate(const Model& model, double timestep, const L* qacc, L* qpos, L* qvel) {
  const L h = splat<L>(timestep);
  for (int d = 0; d < model.nv; ++d) qvel[d] += h * qacc[d];
  for (int j = 0; j < model.njoint(); ++j) {
    const int qa = model.joint_qpos_adr[j], da = model.joint_dof_adr[j];
    switch (model.joint_type[j]) {
      case JointType::Free:
        for (int k = 0; k < 3; ++k) qpos[qa + k] += h * qvel[da + k];
        integrate_quaternion(qpos + qa + 3, qvel + da + 3, h);
        break;
      case JointType::Ball:
        integrate_quaternion(qpos + qa, qvel + da, h);
        break;
      case JointType::Hinge:
        qpos[qa] += h * qvel[da];
        break;
    }
  }
}

template void integrate<double>(const Model&, double, const double*, double*, double*);
template void integrate<FloatPack>(const Model&, double, const FloatPack*, FloatPack*, FloatPack*);

}  // namespace mpyr::engine
