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

inline ContactKinematics kinematics(const ParticleStore& p, const ContactBatch& b, std::size_t k) {
  ContactKinematics c;
  const std::uint32_t i = b.i[k];
  c.normal = b.normal[k];
  c.overlap = std::max(b.overlap[k], 0.0);  // a pair reported apart gets no force
  c.r_star = b.r_star[k];
  c.arm_i = b.contact_point[k] - p.position[i];
  Vec3 g = p.velocity[i] + cross(p.angular_velocity[i], c.arm_i);
  c.relative_spin = p.angular_velocity[i];
  if (!b.is_wall) {  // a wall is fixed: no velocity, no spin, no centre
    const std::uint32_t j = b.j[k];
    c.arm_j = b.contact_point[k] - p.position[j];
    if (b.shift_j) c.arm_j -= b.shift_j[k];  // j's periodic image next to i
    g -= p.velocity[j] + cross(p.angular_velocity[j], c.arm_j);
    c.relative_spin -= p.angular_velocity[j];
  }
  c.approach = dot(g, c.normal);
  c.slip = g - c.approach * c.normal;
  return c;
}

// Tangential displacement of this step from the stored one: first turned into
// the current tangent plane (projected, length kept, so a spring stays a
// spring when the normal rotates), then advanced by g_t dt.
inline Vec3 advance_tangential_displacement(const double* history, Vec3 normal, Vec3 slip,
                                            double dt) {
  Vec3 d{history[0], history[1], history[2]};
  const double length2 = norm2(d);
  if (length2 > 0) {
    const Vec3 in_plane = d - dot(d, normal) * normal;
    const double in_plane2 = norm2(in_plane);
    d = in_plane2 > 0 ? std::sqrt(length2 / in_plane2) * in_plane : Vec3{};
  }
  return d + dt * slip;
}

inline void store_history(double* history, Vec3 d) {
  history[0] = d.x;
  history[1] = d.y;
  history[2] = d.z;
}

// Caps |d| at max_length (slip); returns true when it was capped. The unit
// direction (zero for a zero displacement) and the length after capping are
// returned too.
inline bool cap_length(Vec3& d, double max_length, Vec3& direction, double& length) {
  length = norm(d);
  direction = length > 0 ? (1.0 / length) * d : Vec3{};
  if (length < max_length) return false;
  length = max_length;
  d = max_length * direction;
  return true;
}

// Coulomb bound on the whole tangential force: |F_t| <= limit (N).
inline Vec3 cap_force(Vec3 f, double limit) {
  const double f2 = norm2(f);
  return f2 > limit * limit ? (limit / std::sqrt(f2)) * f : f;
}

// Rolling-friction torque on i (j receives the opposite): magnitude
// mu_r |F_n| against the relative spin w_i - w_j. Limited so that one step of
// dt cannot reverse the relative spin (with the smallest moments of inertia,
// the most mobile axis): it then only removes energy, never injects it.
inline Vec3 rolling_torque_on_i(Vec3 relative_spin, double normal_force, double rolling_friction,
                                double inverse_inertia_sum, double dt) {
  const double spin = norm(relative_spin);
  if (!(spin > 0) || !(rolling_friction > 0)) return {};
  double magnitude = rolling_friction * normal_force;
  if (dt > 0) magnitude = std::min(magnitude, spin / (dt * inverse_inertia_sum));
  return (-magnitude / spin) * relative_spin;
}

// What a law returns for one contact.
struct ContactForce {
  Vec3 on_i;                // total contact force on i, N
  double normal_force = 0;  // |F_n| (normal elastic + damping), N: scales rolling friction
};

// Runs law(pair, kinematics, history_of_this_contact, dt) -> ContactForce over
// the batch and writes force and torques: R_c x F on both bodies (the normal
// force does not pass through an ellipsoid's centre) plus rolling friction.
// Pair must have a member `base` (PairBase). Outputs are per contact, so the
// loop is threaded without races.
template <class Table, class Law>
void compute_batch(const ContactContext& ctx, const ContactBatch& b, const Table& table,
                   int history_width, const Law& law) {
  const ParticleStore& p = *ctx.particles;
  const long n = static_cast<long>(b.count);
#pragma omp parallel for schedule(static) if (n > 512)
  for (long kk = 0; kk < n; ++kk) {
    const std::size_t k = static_cast<std::size_t>(kk);
    const ContactKinematics kin = kinematics(p, b, k);
    const std::uint32_t ti = p.type[b.i[k]];
    const auto& pair = b.is_wall ? table.wall(ti) : table.pair(ti, p.type[b.j[k]]);
    double* history = b.history + k * static_cast<std::size_t>(history_width);
    const ContactForce f = law(pair, kin, history, ctx.dt);
    const Vec3 roll = rolling_torque_on_i(kin.relative_spin, f.normal_force,
                                          pair.base.rolling_friction,
                                          pair.base.inverse_inertia_sum, ctx.dt);
    b.force_on_i[k] = f.on_i;
    b.torque_on_i[k] = cross(kin.arm_i, f.on_i) + roll;
    if (!b.is_wall) b.torque_on_j[k] = cross(kin.arm_j, -f.on_i) - roll;
    else if (b.torque_on_j) b.torque_on_j[k] = Vec3{};
  }
}

}  // namespace ovoid::contact
