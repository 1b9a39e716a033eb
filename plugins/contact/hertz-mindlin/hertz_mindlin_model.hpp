// The hertz-mindlin contact model: the seed's Table 1 law for spheres and
// ellipsoids (the kernel supplies n, delta_n, C_ij and R* of each contact).
// Per type-pair constants (E*, m_ij, c_n from e, mu_s, mu_r) are made once,
// on the first compute() that sees the particle types.
#pragma once
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>

#include "contact_common.hpp"
#include "contact_pairs.hpp"
#include "hertz_mindlin_law.hpp"
#include "ovoid/contact.hpp"
#include "ovoid/params.hpp"
#include "stepped_impact.hpp"

namespace ovoid::contact::hertz {

class HertzMindlin final : public ContactModel {
 public:
  static void declare(ParamSpecs& s) {
    s.push_back(choice("damping", "restitution", {"restitution", "coefficient"},
                       "restitution: c_n from each type's restitution e (exact for this law); "
                       "coefficient: c_n = normal_damping"));
    s.push_back(real("normal_damping", "0.2", "-",
                     "c_n of Table 1, used when damping = coefficient (0.2 gives e ~ 0.50)")
                    .range(0, 10));
    s.push_back(real("tangential_damping", "auto", "-",
                     "c_t of Table 1; auto: equal to the pair's c_n")
                    .range(0, 10)
                    .allow_auto());
  }

  // [type.NAME] and wall keys: E, nu, friction, rolling friction, restitution
  // (down to the smallest e the damping map inverts), and rigid walls.
  static void declare_material(MaterialKeys& k) {
    declare_elastic_keys(k);
    declare_surface_keys(k, min_restitution, false);
  }

  HertzMindlin(const ParamSet& p, const PluginContext&)
      : from_restitution_(p.text("damping") == "restitution"),
        normal_damping_(p.real("normal_damping")),
        tangential_damping_(p.is_auto("tangential_damping") ? -1.0 : p.real("tangential_damping")) {
    check_coefficient("normal_damping", normal_damping_);
    if (!p.is_auto("tangential_damping")) check_coefficient("tangential_damping", tangential_damping_);
  }

  int history_width() const override { return 3; }

  void set_materials(const ContactMaterials& m) override {
    MaterialKeys keys;
    declare_material(keys);
    table_.set_materials(read_materials(keys, m));
  }

  // The pair table is filled here, once per step, so that the concurrent
  // compute() calls only read it (compute() refreshes too, for a caller that
  // skips begin_step: then the table is already current and is only read).
  void begin_step(const ContactContext& ctx) override { refresh(ctx); }

  void compute(const ContactContext& ctx, const ContactBatch& b) override {
    refresh(ctx);
    compute_batch(ctx, b, table_,
                  [](const HertzPair& c, const ContactKinematics& k, const ContactHistory& h, double dt) {
                    return force(c, k, h, dt);
                  });
  }

  // Per type pair and wall: the Hertz contact time at the approach speed
  // (twice the impact speed for two particles, the impact speed on a wall),
  // R* from each type's largest radius of curvature (the flattest, stiffest
  // spot), and the steps per contact its restitution needs (at least 50, more
  // until a head-on impact integrated as the kernel does rebounds within 1 %
  // of e, stepped_impact.hpp); Rayleigh time from each type's smallest
  // semi-axis. recommended = min over pairs of t_c / steps, and 0.3 t_R;
  // hard_limit = t_c / 3 of the shortest contact.
  TimeStepLimit time_step_limit(const ParticleStore& store, double impact_speed) const override {
    if (!(impact_speed > 0) || !std::isfinite(impact_speed))
      throw std::invalid_argument("hertz-mindlin: impact speed " + std::to_string(impact_speed) +
                                  " m/s is not accepted; it must be a finite number > 0");
    const double inf = std::numeric_limits<double>::infinity();
    double contact_time = inf, contact_step = inf, rayleigh = inf, steps = 0, step_restitution = 1;
    double shortest_restitution = 1, shortest_damping = 0;
    std::string contact_pair, step_pair, rayleigh_type;
    for_each_contact_kind(store, table_, [&](const ParticleType& a, const ParticleType& b, const TypeMaterial& i,
                                             const TypeMaterial& j, bool wall, bool rigid, const std::string& name) {
      PairBase base = mix_pair(i, j, wall);
      mix_elastic(base, i, j, rigid);
      const double ra = largest_curvature_radius(a.a, a.b, a.c);
      const double rb = largest_curvature_radius(b.a, b.b, b.c);
      const double r_star = wall ? ra : ra * rb / (ra + rb);
      const double approach = wall ? impact_speed : 2 * impact_speed;
      const double t = hertz_contact_time(base.effective_mass, r_star, base.effective_modulus, approach);
      const double c_n = pair_damping(base.restitution);
      const double e = c_n == 0 ? 1.0 : restitution_of_damping(c_n);
      const double n = e > 0 ? steps_for_restitution(impact_acceleration(c_n), kUnitContactTime, e, 0.01, 50) : 50;
      if (t < contact_time) {
        contact_time = t;
        contact_pair = name;
        shortest_restitution = e;
        shortest_damping = c_n;
      }
      if (t / n < contact_step) {
        contact_step = t / n;
        steps = n;
        step_pair = name;
        step_restitution = e;
      }
      const double tr = rayleigh_time(std::min({a.a, a.b, a.c}), a.density, i.youngs_modulus, i.poisson_ratio);
      if (tr < rayleigh) {
        rayleigh = tr;
        rayleigh_type = a.name;
      }
    });
    TimeStepLimit limit;
    if (contact_time == inf) {
      limit.recommended = limit.hard_limit = inf;
      limit.reason = "no particle types";
      return limit;
    }
    limit.hard_limit = contact_time / 3;
    limit.recommended = std::min(contact_step, 0.3 * rayleigh);
    limit.contact_time = contact_time;
    limit.contact_pair = contact_pair;
    if (shortest_restitution > 0)
      limit.restitution_error =
          restitution_error_table(impact_acceleration(shortest_damping), kUnitContactTime, shortest_restitution);
    std::ostringstream o;
    o.precision(4);
    if (contact_step <= 0.3 * rayleigh)
      o << "Hertz contact time / " << steps << " (restitution " << step_restitution << " within 1 %): t_c = "
        << contact_step * steps << " s (" << step_pair << ")";
    else
      o << "0.3 Rayleigh time";
    o << "; shortest contact " << contact_time << " s (" << contact_pair << ", approach speed "
      << impact_speed << " m/s on a wall, " << 2 * impact_speed << " m/s between particles), t_R = " << rayleigh
      << " s (type " << rayleigh_type << ")";
    limit.reason = o.str();
    return limit;
  }

  void report(Figures& out) const override {
    if (table_.types() == 0) return;
    out.set("normal_damping", table_.pair(0, 0).normal_damping, "-");
    out.set("tangential_damping", table_.pair(0, 0).tangential_damping, "-");
  }

 private:
  void refresh(const ContactContext& ctx) {
    refresh_table("hertz-mindlin", ctx.particles, table_,
                  [this](const TypeMaterial& i, const TypeMaterial& j, bool wall, bool rigid) {
                    return make_pair_constants(i, j, wall, rigid);
                  });
  }

  // c_n of a pair with restitution e: the map's (a bisection, a few ms) or the given one.
  double pair_damping(double e) const { return from_restitution_ ? damping_for_restitution(e) : normal_damping_; }

  static void check_coefficient(const char* name, double v) {
    if (!(v >= 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("hertz-mindlin: ") + name + " = " + std::to_string(v) +
                                  " is not accepted; it must be a finite number >= 0");
  }

  HertzPair make_pair_constants(const TypeMaterial& i, const TypeMaterial& j, bool wall, bool rigid) {
    PairBase base = mix_pair(i, j, wall);
    mix_elastic(base, i, j, rigid);
    const double c_n = from_restitution_ ? damping_for(base.restitution) : normal_damping_;
    return make_pair(base, c_n, tangential_damping_ >= 0 ? tangential_damping_ : c_n);
  }

  // One bisection per distinct restitution (a few ms each).
  double damping_for(double e) {
    auto it = damping_cache_.find(e);
    if (it != damping_cache_.end()) return it->second;
    const double c = damping_for_restitution(e);
    damping_cache_.emplace(e, c);
    return c;
  }

  bool from_restitution_;
  double normal_damping_;
  double tangential_damping_;  // < 0: auto, equal to c_n
  PairTable<HertzPair> table_;
  std::map<double, double> damping_cache_;
};

}  // namespace ovoid::contact::hertz
