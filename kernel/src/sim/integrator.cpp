#include "sim/integrator.hpp"

#include <algorithm>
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

// The five body-axis turns are the integrator's longest dependency chain.
// Particles are turned kLanes at a time, one array per component, so that
// the compiler runs the lanes side by side in vector registers; the
// arithmetic per lane is that of rotate_about_body_axis.
constexpr int kLanes = 8;
struct RotationLanes {
  double w[kLanes], x[kLanes], y[kLanes], z[kLanes];  // orientation quaternion
  double L[3][kLanes];                                 // body-frame angular momentum, kg m^2/s
  double inverse_inertia[3][kLanes];                   // 1/(kg m^2)
};

template <int k>
void turn_lanes(RotationLanes& r, double dt) {
  constexpr int a = (k + 1) % 3, b = (k + 2) % 3;
  double c[kLanes], s[kLanes];
  bool large = false;
  #pragma omp simd reduction(|| : large)
  for (int l = 0; l < kLanes; ++l) {
    const double x = 0.5 * dt * r.L[k][l] * r.inverse_inertia[k][l];
    const double x2 = x * x;  // Taylor series as in half_angle(), for every lane
    s[l] = x * (1 - x2 / 6 * (1 - x2 / 20 * (1 - x2 / 42)));
    c[l] = 1 - x2 / 2 * (1 - x2 / 12 * (1 - x2 / 30));
    large = large || !(std::fabs(x) < 1e-2);
  }
  if (large)  // rare: a lane spinning faster than 0.02 rad per step
    for (int l = 0; l < kLanes; ++l) half_angle(0.5 * dt * r.L[k][l] * r.inverse_inertia[k][l], c[l], s[l]);
  #pragma omp simd
  for (int l = 0; l < kLanes; ++l) {
    const Quat q = turn_about<k>(Quat{r.w[l], r.x[l], r.y[l], r.z[l]}, c[l], s[l]);
    r.w[l] = q.w; r.x[l] = q.x; r.y[l] = q.y; r.z[l] = q.z;
    const double ct = 1 - 2 * s[l] * s[l], st = 2 * s[l] * c[l];
    const double La = r.L[a][l], Lb = r.L[b][l];
    r.L[a][l] = ct * La + st * Lb;
    r.L[b][l] = -st * La + ct * Lb;
  }
}

void turn_lanes_freely(RotationLanes& r, double dt) {
  turn_lanes<0>(r, 0.5 * dt);
  turn_lanes<1>(r, 0.5 * dt);
  turn_lanes<2>(r, dt);
  turn_lanes<1>(r, 0.5 * dt);
  turn_lanes<0>(r, 0.5 * dt);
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
  for (std::size_t first = 0; first < n; first += kLanes) {
    RotationLanes r;
    std::size_t index[kLanes];
    int used = 0;
    for (std::size_t i = first; i < std::min(first + kLanes, n); ++i) {
      const ParticleType& t = p.types[p.type[i]];
      p.position[i] += dt * p.velocity[i];
      if (t.is_sphere) {  // a sphere's free rotation is a steady spin about omega
        const Vec3 w = p.angular_velocity[i];
        const double rate = norm(w);
        if (rate == 0) continue;
        const Quat q = small_rotation((1.0 / rate) * w, rate * dt);
        p.orientation[i] = normalized(q * p.orientation[i]);
        continue;
      }
      const Quat q = p.orientation[i];
      const Vec3 Lb = rotate_inverse(q, p.angular_velocity[i]);
      if (norm2(Lb) == 0) continue;
      const Vec3 inv = t.inverse_inertia;
      r.w[used] = q.w; r.x[used] = q.x; r.y[used] = q.y; r.z[used] = q.z;
      r.L[0][used] = Lb.x * t.inertia.x; r.L[1][used] = Lb.y * t.inertia.y; r.L[2][used] = Lb.z * t.inertia.z;
      r.inverse_inertia[0][used] = inv.x; r.inverse_inertia[1][used] = inv.y; r.inverse_inertia[2][used] = inv.z;
      index[used++] = i;
    }
    if (used == 0) continue;
    for (int l = used; l < kLanes; ++l) {  // idle lanes: a body at rest
      r.w[l] = 1; r.x[l] = r.y[l] = r.z[l] = 0;
      for (int d = 0; d < 3; ++d) r.L[d][l] = r.inverse_inertia[d][l] = 0;
    }
    turn_lanes_freely(r, dt);
    for (int l = 0; l < used; ++l) {
      const std::size_t i = index[l];
      const Quat q = normalized(Quat{r.w[l], r.x[l], r.y[l], r.z[l]});
      p.orientation[i] = q;
      const Vec3 omega_body{r.L[0][l] * r.inverse_inertia[0][l], r.L[1][l] * r.inverse_inertia[1][l],
                            r.L[2][l] * r.inverse_inertia[2][l]};
      p.angular_velocity[i] = rotate(q, omega_body);
    }
  }
}

}  // namespace ovoid
