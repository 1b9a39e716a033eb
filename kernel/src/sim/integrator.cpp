#include "sim/integrator.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace ovoid {

namespace {
// cos x and sin(x)/x for |x| < 0.01 (the usual DEM step) by Taylor series in
// x^2: exact to round-off, no sincos call, and branch-free for vector lanes.
// (Multiplications by the reciprocals: a division by a constant stays a division.)
inline double cos_series(double x2) {
  return 1 - x2 * (1.0 / 2) * (1 - x2 * (1.0 / 12) * (1 - x2 * (1.0 / 30)));
}
inline double sinc_series(double x2) {
  return 1 - x2 * (1.0 / 6) * (1 - x2 * (1.0 / 20) * (1 - x2 * (1.0 / 42)));
}
inline void half_angle_series(double x, double& c, double& s) {
  const double x2 = x * x;
  s = x * sinc_series(x2);
  c = cos_series(x2);
}
bool series_holds(double x) { return std::fabs(x) < 1e-2; }

void half_angle(double x, double& c, double& s) {
  if (series_holds(x)) {
    half_angle_series(x, c, s);
  } else {
    c = std::cos(x);
    s = std::sin(x);
  }
}

// Rotation by angle about a unit axis, with the Taylor series for small angles.
Quat small_rotation(Vec3 axis, double angle) {
  double c, s;
  half_angle(0.5 * angle, c, s);
  return {c, s * axis.x, s * axis.y, s * axis.z};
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

// The five body-axis turns are the integrator's longest dependency chain.
// Bodies are turned kLanes at a time, one array per component, so that the
// compiler runs the lanes side by side in vector registers.
constexpr int kLanes = 8;
struct RotationLanes {
  double w[kLanes], x[kLanes], y[kLanes], z[kLanes];  // orientation quaternion
  double L[3][kLanes];                                 // body-frame angular momentum, kg m^2/s
  double inverse_inertia[3][kLanes];                   // 1/(kg m^2)

  // Lanes from `used` on: a body at rest, which the turns leave as it is.
  void idle_from(int used) {
    for (int l = used; l < kLanes; ++l) {
      w[l] = 1;
      x[l] = y[l] = z[l] = 0;
      for (int d = 0; d < 3; ++d) L[d][l] = inverse_inertia[d][l] = 0;
    }
  }
};

// Exact rotation about body axis k by theta = dt L_k / I_k in every lane: the
// quaternion turns by theta, and the body-frame L turns by -theta.
template <int k>
void turn_lanes(RotationLanes& r, double dt) {
  constexpr int a = (k + 1) % 3, b = (k + 2) % 3;
  double c[kLanes], s[kLanes];
  unsigned large = 0;  // an integer reduction: GCC does not vectorise one of bools
  #pragma omp simd reduction(| : large)
  for (int l = 0; l < kLanes; ++l) {
    const double x = 0.5 * dt * r.L[k][l] * r.inverse_inertia[k][l];
    half_angle_series(x, c[l], s[l]);
    large |= !series_holds(x);
  }
  if (large)  // rare: a lane turning by more than 0.02 rad in this step
    for (int l = 0; l < kLanes; ++l) half_angle(0.5 * dt * r.L[k][l] * r.inverse_inertia[k][l], c[l], s[l]);
  #pragma omp simd
  for (int l = 0; l < kLanes; ++l) {
    const Quat q = turn_about<k>(Quat{r.w[l], r.x[l], r.y[l], r.z[l]}, c[l], s[l]);
    r.w[l] = q.w; r.x[l] = q.x; r.y[l] = q.y; r.z[l] = q.z;
    const double ct = 1 - 2 * s[l] * s[l], st = 2 * s[l] * c[l];  // double angle: no second sincos
    const double La = r.L[a][l], Lb = r.L[b][l];
    r.L[a][l] = ct * La + st * Lb;
    r.L[b][l] = -st * La + ct * Lb;
  }
}

// x' half, y' half, z' full, y' half, x' half.
void turn_lanes_freely(RotationLanes& r, double dt) {
  turn_lanes<0>(r, 0.5 * dt);
  turn_lanes<1>(r, 0.5 * dt);
  turn_lanes<2>(r, dt);
  turn_lanes<1>(r, 0.5 * dt);
  turn_lanes<0>(r, 0.5 * dt);
}
}  // namespace

void free_rotation(Quat& q, Vec3& L, Vec3 inertia, double dt) {
  RotationLanes r;  // one body in lane 0: the same code path as the drift
  r.w[0] = q.w; r.x[0] = q.x; r.y[0] = q.y; r.z[0] = q.z;
  r.L[0][0] = L.x; r.L[1][0] = L.y; r.L[2][0] = L.z;
  r.inverse_inertia[0][0] = 1 / inertia.x; r.inverse_inertia[1][0] = 1 / inertia.y;
  r.inverse_inertia[2][0] = 1 / inertia.z;
  r.idle_from(1);
  turn_lanes_freely(r, dt);
  q = normalized(Quat{r.w[0], r.x[0], r.y[0], r.z[0]});
  L = {r.L[0][0], r.L[1][0], r.L[2][0]};
}

namespace {
bool spheres_only(const ParticleStore& p) {
  for (const auto& t : p.types)
    if (!t.is_sphere) return false;
  return true;
}

// Loads and stores component by component: the vectoriser does not gather
// or scatter whole structs.
inline Vec3 load(const Vec3& v) { return {v.x, v.y, v.z}; }
inline Quat load(const Quat& q) { return {q.w, q.x, q.y, q.z}; }
inline void add_to(Vec3& to, Vec3 v) { to.x += v.x; to.y += v.y; to.z += v.z; }

// Per-type 1/m and 1/I, kg^-1 and (kg m^2)^-1: the kick multiplies. On the
// stack for the usual few types.
class InverseMassTables {
 public:
  explicit InverseMassTables(const std::vector<ParticleType>& types) {
    const std::size_t n = types.size();
    double* at = n <= kStack ? stack_ : (heap_.resize(4 * n), heap_.data());
    for (std::size_t t = 0; t < n; ++t) {
      at[t] = 1.0 / types[t].mass;
      at[n + t] = types[t].inverse_inertia.x;
      at[2 * n + t] = types[t].inverse_inertia.y;
      at[3 * n + t] = types[t].inverse_inertia.z;
    }
    mass = at;
    inertia[0] = at + n; inertia[1] = at + 2 * n; inertia[2] = at + 3 * n;
  }
  const double* mass;        // 1/m per type
  const double* inertia[3];  // 1/I_x', 1/I_y', 1/I_z' per type

 private:
  static constexpr std::size_t kStack = 16;
  double stack_[4 * kStack];
  std::vector<double> heap_;
};

// Half kick of [begin, end) in vector lanes. Spheres (isotropic inertia)
// need no frame change: omega gains h T / I. Fluid: the drag is implicit,
// v' = (v + h (F/m + g) + a u) / (1 + a) with a = h K / m.
template <bool Spheres, bool Fluid>
void kick_in_lanes(ParticleStore& p, std::size_t begin, std::size_t end, double h, Vec3 g) {
  const InverseMassTables inverse(p.types);
  const std::uint32_t* type = p.type.data();
  const Vec3* force = p.force.data();
  const Vec3* torque = p.torque.data();
  const Quat* orientation = p.orientation.data();
  const double* drag = p.drag_coefficient.data();
  const Vec3* gas = p.gas_velocity.data();
  Vec3* velocity = p.velocity.data();
  Vec3* spin = p.angular_velocity.data();
  #pragma GCC ivdep
  for (std::size_t i = begin; i < end; ++i) {
    const std::uint32_t t = type[i];
    const double inv_m = inverse.mass[t];
    const Vec3 v = load(velocity[i]) + (h * inv_m) * load(force[i]) + h * g;
    if constexpr (Fluid) {
      const double a = h * drag[i] * inv_m;
      const Vec3 w = (v + a * load(gas[i])) / (1.0 + a);
      velocity[i].x = w.x; velocity[i].y = w.y; velocity[i].z = w.z;
    } else {
      velocity[i].x = v.x; velocity[i].y = v.y; velocity[i].z = v.z;
    }
    if constexpr (Spheres) {
      add_to(spin[i], (h * inverse.inertia[0][t]) * load(torque[i]));
    } else {
      // dL/dt = T in the world frame, omega = R I^-1 R^T L: at fixed
      // orientation omega gains h R I^-1 R^T T.
      const Quat q = load(orientation[i]);
      const Vec3 Tb = rotate_inverse(q, load(torque[i]));
      const Vec3 turned{Tb.x * inverse.inertia[0][t], Tb.y * inverse.inertia[1][t], Tb.z * inverse.inertia[2][t]};
      add_to(spin[i], h * rotate(q, turned));
    }
  }
}
}  // namespace

void Integrator::kick(ParticleStore& p, std::size_t begin, std::size_t end, double h, Vec3 g) {
  const bool spheres = spheres_only(p);
  if (p.has_fluid())
    spheres ? kick_in_lanes<true, true>(p, begin, end, h, g) : kick_in_lanes<false, true>(p, begin, end, h, g);
  else
    spheres ? kick_in_lanes<true, false>(p, begin, end, h, g) : kick_in_lanes<false, false>(p, begin, end, h, g);
}

// A sphere's free rotation is a steady spin about omega:
// q <- (cos x, (sin x / x) (dt/2) omega) q with x = |omega| dt / 2.
// By the series both factors need only x^2: no square root, no division, no
// branch, so a loop of these runs in vector lanes. Valid while |x| < 0.01.
inline Quat spun_sphere_by_series(Quat q, Vec3 w, double dt) {
  const double x2 = 0.25 * dt * dt * norm2(w);
  const double k = 0.5 * dt * sinc_series(x2);
  const Quat t = Quat{cos_series(x2), k * w.x, k * w.y, k * w.z} * q;
  // |t|^2 = 1 + e with e at round-off: one Newton step for 1/|t|, (3 - |t|^2)/2,
  // leaves an error of order e^2 with no square root or division.
  const double r = 0.5 * (3 - (t.w * t.w + t.x * t.x + t.y * t.y + t.z * t.z));
  return {r * t.w, r * t.x, r * t.y, r * t.z};
}
inline void spin_sphere_by_series(Quat& q, Vec3 w, double dt) { q = spun_sphere_by_series(q, w, dt); }
inline bool sphere_spin_is_small(Vec3 w, double dt) { return 0.25 * dt * dt * norm2(w) < 1e-4; }

void spin_sphere(Quat& q, Vec3 w, double dt) {
  if (sphere_spin_is_small(w, dt)) return spin_sphere_by_series(q, w, dt);
  const double half = 0.5 * dt * norm(w);  // > 0.01 here
  q = normalized(small_rotation((0.5 * dt / half) * w, 2 * half) * q);
}

// A scene of spheres only needs none of the lanes below. Blocks of 32
// spheres take the vector series unless one of them spins fast (rare).
void drift_spheres(ParticleStore& p, std::size_t begin, std::size_t end, double dt) {
  Vec3* position = p.position.data();
  Quat* orientation = p.orientation.data();
  const Vec3* velocity = p.velocity.data();
  const Vec3* spin = p.angular_velocity.data();
  constexpr std::size_t block = 32;  // several vectors' worth, few fall-backs
  for (std::size_t first = begin; first < end; first += block) {
    const std::size_t last = std::min(first + block, end);
    unsigned fast = 0;  // an integer reduction: GCC does not vectorise one of bools
    #pragma omp simd reduction(| : fast)
    for (std::size_t i = first; i < last; ++i) {
      position[i] += dt * velocity[i];
      fast |= !sphere_spin_is_small(spin[i], dt);
    }
    if (!fast) {
      // Component by component, so that the lanes are particles (not the
      // four components of one quaternion, a chain of dependent steps).
      #pragma GCC ivdep
      for (std::size_t i = first; i < last; ++i) {
        Quat& q = orientation[i];
        const Quat t = spun_sphere_by_series(Quat{q.w, q.x, q.y, q.z}, Vec3{spin[i].x, spin[i].y, spin[i].z}, dt);
        q.w = t.w; q.x = t.x; q.y = t.y; q.z = t.z;
      }
    } else {
      for (std::size_t i = first; i < last; ++i) spin_sphere(orientation[i], spin[i], dt);
    }
  }
}

void Integrator::drift(ParticleStore& p, std::size_t begin, std::size_t end, double dt) {
  if (spheres_only(p)) return drift_spheres(p, begin, end, dt);
  for (std::size_t first = begin; first < end; first += kLanes) {
    RotationLanes r;
    std::size_t index[kLanes];
    int used = 0;
    for (std::size_t i = first; i < std::min(first + kLanes, end); ++i) {
      const ParticleType& t = p.types[p.type[i]];
      p.position[i] += dt * p.velocity[i];
      if (t.is_sphere) {
        spin_sphere(p.orientation[i], p.angular_velocity[i], dt);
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
    r.idle_from(used);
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
