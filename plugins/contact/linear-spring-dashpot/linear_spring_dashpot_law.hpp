// Linear spring-dashpot contact law for one contact: normal spring k_n and
// dashpot from the restitution e, tangential spring k_t with Coulomb limit
// (Cundall & Strack 1979). Pure functions: the plugin and its tests share them.
#pragma once
#include <cmath>

#include "contact_common.hpp"
#include "contact_pairs.hpp"

namespace ovoid::contact::linear {

// Damping ratio zeta of a linear oscillator that rebounds with restitution e:
// e = exp(-pi zeta / sqrt(1 - zeta^2))  <=>  zeta = -ln e / sqrt(pi^2 + ln^2 e).
// Exact when the force is not clamped and the contact ends at delta_n = 0.
inline double damping_ratio(double e) {
  if (e >= 1) return 0;
  const double l = std::log(e), pi = std::acos(-1.0);
  return -l / std::sqrt(pi * pi + l * l);
}

struct LinearPair {
  PairBase base;
  double normal_stiffness = 0;      // k_n, N/m
  double tangential_stiffness = 0;  // k_t, N/m
  double normal_damping = 0;        // gamma_n = 2 zeta sqrt(k_n m_ij), kg/s
  double tangential_damping = 0;    // gamma_t = 2 zeta sqrt(k_t m_ij), kg/s
};

inline LinearPair make_pair(const PairBase& base, double k_n, double k_t) {
  LinearPair p;
  p.base = base;
  p.normal_stiffness = k_n;
  p.tangential_stiffness = k_t;
  const double zeta = damping_ratio(base.restitution);
  p.normal_damping = 2 * zeta * std::sqrt(k_n * base.effective_mass);
  p.tangential_damping = 2 * zeta * std::sqrt(k_t * base.effective_mass);
  return p;
}

// Tangential force on i: spring + dashpot while the spring force is below
// mu_s |F_cn|; beyond, Coulomb mu_s |F_cn| and the spring is held at the
// length that carries exactly that force.
inline Vec3 tangential_force(const LinearPair& c, const ContactKinematics& k, double f_cn,
                             const ContactHistory& history, double dt) {
  const double coulomb = c.base.friction * f_cn;
  const CappedDisplacement t = cap_length(advance_tangential_displacement(history, k.normal, k.slip, dt),
                                          coulomb / c.tangential_stiffness);
  store_history(history, t.displacement);
  return select(t.sliding, (-coulomb) * t.direction,
                cap_force((-c.tangential_stiffness) * t.displacement - c.tangential_damping * k.slip, coulomb));
}

// Force on i of one contact; the normal force is not clamped to be repulsive.
inline ContactForce force(const LinearPair& c, const ContactKinematics& k, const ContactHistory& history,
                          double dt) {
  const double f_cn = c.normal_stiffness * k.overlap;
  const double f_n = f_cn + c.normal_damping * k.approach;  // > 0 pushes i away from j
  ContactForce out;
  out.on_i = (-f_n) * k.normal + tangential_force(c, k, f_cn, history, dt);
  out.normal_force = std::abs(f_n);
  return out;
}

// Contact time of the undamped linear oscillator, pi / sqrt(k_n / m_ij), s:
// the shortest (damping lengthens it to pi / (omega sqrt(1 - zeta^2))).
inline double contact_time(double normal_stiffness, double effective_mass) {
  return std::acos(-1.0) / std::sqrt(normal_stiffness / effective_mass);
}

}  // namespace ovoid::contact::linear
