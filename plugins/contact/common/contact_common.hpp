// Pieces every ovoid contact law shares: the relative motion at a contact,
// the tangential-displacement history, the rolling-friction torque and the
// loop over a batch that turns one force on i into the outputs.
//
// Convention of all laws here: n points from i to j, and
//   g = (v_i + w_i x R_c,i) - (v_j + w_j x R_c,j) = -V_ij
// is the velocity of i's contact point relative to j's (V_ij = V_j - V_i as in
// the seed's Table 1). Every force on i is then "minus something along g":
// g.n > 0 while the bodies approach, and the tangential displacement
// delta_t = integral of g_t dt is that of i relative to j.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <omp.h>

#include "ovoid/contact.hpp"
#include "ovoid/vec3.hpp"

namespace ovoid::contact {

struct ContactKinematics {
  Vec3 normal;          // n, unit, from i to j
  double overlap = 0;   // delta_n, m
  double r_star = 0;    // R*, m
  Vec3 arm_i, arm_j;    // R_c,i = C - x_i and R_c,j = C - x_j (zero for a wall), m
  double approach = 0;  // g . n: normal approach speed (> 0 closing), m/s
  Vec3 slip;            // g_t = g - (g.n) n, m/s
  Vec3 relative_spin;   // w_i - w_j, rad/s
};

// The laws below are written without branches (a ? b : c of values that are
// all computed): the batch loop then runs several contacts at once in vector
// lanes. Every select keeps the value the branching form would give.
// A division is computed before the select, never inside it (a division in a
// branch stays a branch), with a denominator kept positive.
inline Vec3 select(bool c, Vec3 a, Vec3 b) { return {c ? a.x : b.x, c ? a.y : b.y, c ? a.z : b.z}; }
inline double positive(double x) { return std::max(x, std::numeric_limits<double>::min()); }
// Component-wise particle loads: the vectoriser gives up on struct copies.
inline Vec3 load(const Vec3* in) { return {in->x, in->y, in->z}; }

// Wall: j is a fixed plane (no velocity, spin or centre). Shifted: j's
// periodic image next to i is x_j + shift_j.
template <bool Wall, bool Shifted>
inline ContactKinematics kinematics(const ParticleStore& p, const ContactBatch& b, std::size_t k) {
  ContactKinematics c;
  const std::uint32_t i = b.i[k];
  c.normal = b.normal[k];
  c.overlap = std::max(b.overlap[k], 0.0);  // a pair reported apart gets no force
  c.r_star = b.r_star[k];
  const Vec3 point = b.contact_point[k];
  c.arm_i = point - load(&p.position[i]);
  c.relative_spin = load(&p.angular_velocity[i]);
  Vec3 g = load(&p.velocity[i]) + cross(c.relative_spin, c.arm_i);
  if constexpr (!Wall) {
    const std::uint32_t j = b.j[k];
    c.arm_j = point - load(&p.position[j]);
    if constexpr (Shifted) c.arm_j -= b.shift_j[k];
    const Vec3 spin_j = load(&p.angular_velocity[j]);
    g -= load(&p.velocity[j]) + cross(spin_j, c.arm_j);
    c.relative_spin -= spin_j;
  }
  c.approach = dot(g, c.normal);
  c.slip = g - c.approach * c.normal;
  return c;
}

// Tangential displacement of this step from the stored one: first turned into
// the current tangent plane (projected, length kept, so a spring stays a
// spring when the normal rotates), then advanced by g_t dt.
inline Vec3 advance_tangential_displacement(const ContactHistory& history, Vec3 normal, Vec3 slip,
                                            double dt) {
  const Vec3 d{history[0], history[1], history[2]};
  const Vec3 in_plane = d - dot(d, normal) * normal;
  const double in_plane2 = norm2(in_plane);
  // zero history, or a displacement along n: no spring left to turn
  const double ratio = norm2(d) / positive(in_plane2);
  const double stretch2 = in_plane2 > 0 ? ratio : 0.0;
  return std::sqrt(stretch2) * in_plane + dt * slip;
}

inline void store_history(const ContactHistory& history, Vec3 d) {
  history[0] = d.x;
  history[1] = d.y;
  history[2] = d.z;
}

// A tangential displacement capped at max_length: `sliding` when it was
// capped (always when max_length <= 0: no spring to keep, displacement 0).
struct CappedDisplacement {
  Vec3 displacement;  // after capping, m
  Vec3 direction;     // unit, zero for a zero displacement
  double length = 0;  // |displacement|, m
  bool sliding = false;
};

inline CappedDisplacement cap_length(Vec3 d, double max_length) {
  CappedDisplacement c;
  const double length = norm(d);
  c.direction = (1.0 / positive(length)) * d;  // zero for d = 0
  c.sliding = !(length < max_length);
  c.length = c.sliding ? std::max(max_length, 0.0) : length;
  c.displacement = select(c.sliding, c.length * c.direction, d);
  return c;
}

// Coulomb bound on the whole tangential force: |F_t| <= limit (N).
inline Vec3 cap_force(Vec3 f, double limit) {
  const double f2 = norm2(f);
  const double scale = limit / std::sqrt(positive(f2));
  return (f2 > limit * limit ? scale : 1.0) * f;
}

// Rolling-friction torque on i (j receives the opposite): magnitude
// mu_r |F_n| against the relative spin w_i - w_j. Limited so that one step
// cannot reverse the relative spin (with the smallest moments of inertia, the
// most mobile axis): it then only removes energy, never injects it. The limit
// is |w| rolling_inertia / dt (none for dt = 0: inverse_dt = 0).
inline Vec3 rolling_torque_on_i(Vec3 relative_spin, double normal_force, double rolling_friction,
                                double rolling_inertia, double inverse_dt) {
  const double per_spin = std::max(rolling_friction, 0.0) * normal_force / positive(norm(relative_spin));
  const double limit = inverse_dt > 0 ? rolling_inertia * inverse_dt : per_spin;
  return (-std::min(per_spin, limit)) * relative_spin;  // zero for no spin
}

// What a law returns for one contact.
struct ContactForce {
  Vec3 on_i;                // total contact force on i, N
  double normal_force = 0;  // |F_n| (normal elastic + damping), N: scales rolling friction
};

// Runs law(pair, kinematics, history_of_this_contact, dt) -> ContactForce over
// the contacts [begin, end) and writes force and torques: R_c x F on both
// bodies (the normal force does not pass through an ellipsoid's centre) plus
// rolling friction. Outputs are per contact, so the loop is threaded without
// races, and vectorised (a law without branches runs in vector lanes).
// Uniform: one particle type (and for walls, every wall of one material), so
// the pair constants are the same for every contact and are read once, not
// gathered per lane.
// flatten: the law is inlined whatever its size (a call would keep the loop
// out of vector lanes).
template <bool Wall, bool Shifted, bool Uniform, class Table, class Law>
[[gnu::flatten]] void contact_loop(const ContactContext& ctx, const ContactBatch& b, const Table& table,
                                   const Law& law, std::size_t begin, std::size_t end) {
  const ParticleStore& p = *ctx.particles;
  const double dt = ctx.dt;
  const auto& only = Wall ? table.wall(0, 0) : table.pair(0, 0);
  const double inverse_dt = dt > 0 ? 1 / dt : 0.0;
  // Each contact reads its own history and writes its own outputs.
#pragma GCC ivdep
  for (std::size_t k = begin; k < end; ++k) {
    const ContactKinematics kin = kinematics<Wall, Shifted>(p, b, k);
    const auto& pair = Uniform ? only
                       : Wall  ? table.wall(p.type[b.i[k]], b.j[k])
                               : table.pair(p.type[b.i[k]], p.type[b.j[k]]);
    const ContactHistory history = b.history_of(k);
    const ContactForce f = law(pair, kin, history, dt);
    const Vec3 roll = rolling_torque_on_i(kin.relative_spin, f.normal_force, pair.base.rolling_friction,
                                          pair.base.rolling_inertia, inverse_dt);
    b.force_on_i.set(k, f.on_i);
    b.torque_on_i.set(k, cross(kin.arm_i, f.on_i) + roll);
    if constexpr (!Wall) b.torque_on_j.set(k, cross(kin.arm_j, -f.on_i) - roll);
  }
}

template <bool Wall, bool Shifted, class Table, class Law>
void compute_contacts(const ContactContext& ctx, const ContactBatch& b, const Table& table, const Law& law) {
  if (b.count == 0) return;
  const bool uniform = table.types() == 1 && (!Wall || table.uniform_walls());
  auto contacts = [&](std::size_t begin, std::size_t end) {
    if (uniform) contact_loop<Wall, Shifted, true>(ctx, b, table, law, begin, end);
    else contact_loop<Wall, Shifted, false>(ctx, b, table, law, begin, end);
  };
  const std::size_t n = b.count;
  if (n <= 512 || omp_in_parallel()) {  // the kernel's chunks, from its threads
    contacts(0, n);
    return;
  }
#pragma omp parallel
  {
    const std::size_t threads = static_cast<std::size_t>(omp_get_num_threads());
    const std::size_t t = static_cast<std::size_t>(omp_get_thread_num());
    contacts(n * t / threads, n * (t + 1) / threads);
  }
}

// The batch loop of every law: picks the wall, pair or periodic-pair loop.
// Pair must have a member `base` (PairBase).
template <class Table, class Law>
void compute_batch(const ContactContext& ctx, const ContactBatch& b, const Table& table, const Law& law) {
  if (b.is_wall) {
    compute_contacts<true, false>(ctx, b, table, law);
    if (b.torque_on_j)
      for (std::size_t k = 0; k < b.count; ++k) b.torque_on_j.set(k, Vec3{});
  } else if (b.shift_j) {
    compute_contacts<false, true>(ctx, b, table, law);
  } else {
    compute_contacts<false, false>(ctx, b, table, law);
  }
}

}  // namespace ovoid::contact
