#include "sim/integrator.hpp"

#include <cmath>

namespace ovoid {

namespace {
// Exact rotation about body axis k by angle theta = dt L_k / I_k: the
// quaternion turns by theta, and the body-frame L turns by -theta.
// cos and sin of x; for |x| < 0.01 (the usual DEM step) by Taylor series,
// exact to round-off and without a sincos call.
void half_angle(double x, double& c, double& s) {
  if (std::fabs(x) < 1e-2) {
    const double x2 = x * x;
    s = x * (1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42)));
    c = 1 - x2 / 2 * (1 - x2 / 12 * (1 - x2 / 30));
  } else {
    c = std::cos(x);
    s = std::sin(x);
  }
}

// q <- q (c, s e_k), written out per axis: the generic product would spend
// twelve of its sixteen multiplications on zeros.
template <int k>
Quat turn_about(Quat q, double c, double s) {
  if constexpr (k == 0)
    return {c * q.w - s * q.x, c * q.x + s * q.w, c * q.y + s * q.z, c * q.z - s * q.y};
  else if constexpr (k == 1)
    return {c * q.w - s * q.y, c * q.x - s * q.z, c * q.y + s * q.w, c * q.z + s * q.x};
  else
    return {c * q.w - s * q.z, c * q.x + s * q.y, c * q.y - s * q.x, c * q.z + s * q.w};
}

template <int k>
void rotate_about_body_axis(Quat& q, Vec3& L, Vec3 inverse_inertia, double dt) {
  constexpr int a = (k + 1) % 3, b = (k + 2) % 3;
  const double theta = dt * L[k] * inverse_inertia[k];
  double c, s;
  half_angle(0.5 * theta, c, s);
  q = turn_about<k>(q, c, s);
  const double ct = 1 - 2 * s * s, st = 2 * s * c;  // double-angle: no second sincos
  const double La = L[a], Lb = L[b];
  L[a] = ct * La + st * Lb;
  L[b] = -st * La + ct * Lb;
}
// Rotation by angle about a unit axis, with the Taylor series for small angles.
Quat small_rotation(Vec3 axis, double angle) {
  double c, s;
  half_angle(0.5 * angle, c, s);
  return {c, s * axis.x, s * axis.y, s * axis.z};
}

// free_rotation with the inverse moments, as the particle types carry them.
void turn_freely(Quat& q, Vec3& L, Vec3 inverse_inertia, double dt) {
  rotate_about_body_axis<0>(q, L, inverse_inertia, 0.5 * dt);
  rotate_about_body_axis<1>(q, L, inverse_inertia, 0.5 * dt);
  rotate_about_body_axis<2>(q, L, inverse_inertia, dt);
  rotate_about_body_axis<1>(q, L, inverse_inertia, 0.5 * dt);
  rotate_about_body_axis<0>(q, L, inverse_inertia, 0.5 * dt);
  q = normalized(q);
}
}  // namespace

void free_rotation(Quat& q, Vec3& L, Vec3 inertia, double dt) {
  turn_freely(q, L, {1 / inertia.x, 1 / inertia.y, 1 / inertia.z}, dt);
}

void Integrator::kick(ParticleStore& p, double h, Vec3 g) {
  const std::size_t n = p.owned();
  const bool fluid = p.has_fluid();
  #pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const ParticleType& t = p.types[p.type[i]];
    const double inv_m = 1.0 / t.mass;
    Vec3 v = p.velocity[i] + h * (p.force[i] * inv_m + g);
    if (fluid) {
      const double a = h * p.drag_coefficient[i] * inv_m;
      v = (v + a * p.gas_velocity[i]) / (1.0 + a);
    }
    p.velocity[i] = v;
    if (t.is_sphere) {  // isotropic inertia: no frame change needed
      p.angular_velocity[i] += (h * t.inverse_inertia.x) * p.torque[i];
      continue;
    }
    // Angular: dL/dt = T in the world frame, omega = R I^-1 R^T L, so at
    // fixed orientation omega gains h R I^-1 R^T T.
    const Quat q = p.orientation[i];
    const Vec3 Tb = rotate_inverse(q, p.torque[i]);
    const Vec3 inv = t.inverse_inertia;
    p.angular_velocity[i] += h * rotate(q, Vec3{Tb.x * inv.x, Tb.y * inv.y, Tb.z * inv.z});
  }
}

void Integrator::drift(ParticleStore& p, double dt) {
  const std::size_t n = p.owned();
  #pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const ParticleType& t = p.types[p.type[i]];
    p.position[i] += dt * p.velocity[i];
    if (t.is_sphere) {  // a sphere's free rotation is a steady spin about omega
      const Vec3 w = p.angular_velocity[i];
      const double rate = norm(w);
      if (rate == 0) continue;
      const Quat r = small_rotation((1.0 / rate) * w, rate * dt);
      p.orientation[i] = normalized(r * p.orientation[i]);
      continue;
    }
    Quat q = p.orientation[i];
    Vec3 Lb = rotate_inverse(q, p.angular_velocity[i]);
    if (norm2(Lb) == 0) continue;
    Lb = {Lb.x * t.inertia.x, Lb.y * t.inertia.y, Lb.z * t.inertia.z};
    const Vec3 inv = t.inverse_inertia;
    turn_freely(q, Lb, inv, dt);
    p.orientation[i] = q;
    p.angular_velocity[i] = rotate(q, Vec3{Lb.x * inv.x, Lb.y * inv.y, Lb.z * inv.z});
  }
}

}  // namespace ovoid
