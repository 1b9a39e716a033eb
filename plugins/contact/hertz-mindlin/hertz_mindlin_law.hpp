// The seed's Table 1 contact law (Hertz normal, Mindlin tangential with
// delta_t,max, Coulomb limit) for one contact, and the contact-time
// estimates behind the time-step limit. Pure functions: the plugin and its
// tests share them.
#pragma once
#include <algorithm>
#include <cmath>

#include "contact_common.hpp"
#include "contact_pairs.hpp"
#include "hertz_damping.hpp"

namespace ovoid::contact::hertz {

struct HertzPair {
  PairBase base;
  double normal_damping = 0;      // c_n, -
  double tangential_damping = 0;  // c_t, -
  double slip_ratio = 0;          // delta_t,max / delta_n = mu_s E*/(4 G*), -
  // The damping coefficients of Table 1 over their contact-dependent roots,
  // made once per type pair (below): eta_n = normal_damping_scale sqrt(a),
  // eta_t = tangential_damping_scale sqrt(a sqrt(1 - delta_t/delta_t,max)),
  // a = sqrt(R* delta_n); kg/(s m^(1/2)).
  double normal_damping_scale = 0;
  double tangential_damping_scale = 0;
};

// Table 1: eta_n = c_n (8 m_ij E* a)^(1/2) and
// eta_t = c_t (6 mu_s m_ij F_cn (1 - delta_t/delta_t,max)^(1/2) / delta_t,max)^(1/2)
// with F_cn = 4/3 E* a delta_n and delta_t,max = slip_ratio delta_n, so
// eta_t = c_t (8 mu_s m_ij E* / slip_ratio)^(1/2) (a (1 - delta_t/delta_t,max)^(1/2))^(1/2).
inline HertzPair make_pair(const PairBase& base, double normal_damping, double tangential_damping) {
  HertzPair p;
  p.base = base;
  p.normal_damping = normal_damping;
  p.tangential_damping = tangential_damping;
  p.slip_ratio = base.friction * base.modulus_ratio;
  const double m_e = base.effective_mass * base.effective_modulus;
  p.normal_damping_scale = normal_damping * std::sqrt(8 * m_e);
  p.tangential_damping_scale =
      p.slip_ratio > 0 ? tangential_damping * std::sqrt(8 * base.friction * m_e / p.slip_ratio) : 0.0;
  return p;
}

// Tangential force on i (Table 1): Mindlin elastic + damping while
// |delta_t| < delta_t,max, Coulomb mu_s |F_cn| at and beyond it (the history
// is then held at delta_t,max so the stored displacement cannot grow). The
// whole tangential force never exceeds mu_s |F_cn|.
inline Vec3 tangential_force(const HertzPair& c, const ContactKinematics& k, double f_cn,
                             double contact_radius, const ContactHistory& history, double dt) {
  const double max_displacement = c.slip_ratio * k.overlap;  // delta_t,max, m
  const CappedDisplacement t =
      cap_length(advance_tangential_displacement(history, k.normal, k.slip, dt), max_displacement);
  store_history(history, t.displacement);
  const double coulomb = c.base.friction * f_cn;
  // 1 - delta_t/delta_t,max in (0, 1]; 0 when sliding or frictionless
  const double stuck = 1 - t.length / positive(max_displacement);
  const double s = t.sliding ? 0.0 : stuck;
  const double root = std::sqrt(s);
  const double elastic = coulomb * (1 - s * root);
  const double eta_t = c.tangential_damping_scale * std::sqrt(contact_radius * root);
  return select(t.sliding, (-coulomb) * t.direction,
                cap_force((-elastic) * t.direction - eta_t * k.slip, coulomb));
}

// Force on i of one contact. The normal force is elastic + damping and is
// not clamped to be repulsive (the restitution map assumes so).
inline ContactForce force(const HertzPair& c, const ContactKinematics& k, const ContactHistory& history,
                          double dt) {
  const double contact_radius = std::sqrt(k.r_star * k.overlap);  // a = sqrt(R* delta_n), m
  const double e_star = c.base.effective_modulus;
  const double f_cn = 4.0 / 3.0 * e_star * contact_radius * k.overlap;
  // Seed: c_n (8 m_ij E* sqrt(R* delta_n))^{1/2}, a damping coefficient in kg/s.
  const double eta_n = c.normal_damping_scale * std::sqrt(contact_radius);
  const double f_n = f_cn + eta_n * k.approach;  // > 0 pushes i away from j
  ContactForce out;
  out.on_i = (-f_n) * k.normal + tangential_force(c, k, f_cn, contact_radius, history, dt);
  out.normal_force = std::abs(f_n);
  return out;
}

// Largest overlap of an undamped Hertz impact (Johnson 1985, eq. 11.23):
// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5}, m.
inline double hertz_max_overlap(double effective_mass, double r_star, double e_star,
                                double impact_speed) {
  return std::pow(15 * effective_mass * impact_speed * impact_speed /
                      (16 * e_star * std::sqrt(r_star)), 0.4);
}

// Duration of an undamped Hertz impact (Johnson 1985, eq. 11.24):
// t_c = 2 delta_max / v * integral_0^1 (1 - x^{5/2})^{-1/2} dx = 2.943 delta_max / v,
// i.e. t_c = 2.868 (m*^2 / (R* E*^2 v))^{1/5}, s.
inline double hertz_contact_time(double effective_mass, double r_star, double e_star,
                                 double impact_speed) {
  const double pi = std::acos(-1.0);
  const double integral = 0.4 * std::tgamma(0.4) * std::sqrt(pi) / std::tgamma(0.9);
  return 2 * integral * hertz_max_overlap(effective_mass, r_star, e_star, impact_speed) /
         impact_speed;
}

// Rayleigh-wave time t_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766), s.
inline double rayleigh_time(double radius, double density, double youngs, double poisson) {
  const double pi = std::acos(-1.0);
  return pi * radius * std::sqrt(density / shear_modulus(youngs, poisson)) /
         (0.1631 * poisson + 0.8766);
}

// Largest principal radius of curvature of an ellipsoid surface, m: s_max^2 /
// s_min at the tip of the shortest semi-axis (the flattest spot, where the
// contact is stiffest and shortest). A sphere gives its radius.
inline double largest_curvature_radius(double a, double b, double c) {
  const double lo = std::min({a, b, c}), hi = std::max({a, b, c});
  return hi * hi / lo;
}

}  // namespace ovoid::contact::hertz
