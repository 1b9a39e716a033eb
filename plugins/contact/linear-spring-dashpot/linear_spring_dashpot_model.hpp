// The linear-spring-dashpot contact model: k_n and k_t springs, dashpots from
// each type pair's restitution, Coulomb friction and rolling friction. Per
// type-pair constants are made once, on the first compute() that sees the
// particle types.
#pragma once
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "contact_common.hpp"
#include "contact_pairs.hpp"
#include "linear_spring_dashpot_law.hpp"
#include "ovoid/contact.hpp"
#include "ovoid/params.hpp"
#include "stepped_impact.hpp"

namespace ovoid::contact::linear {

class LinearSpringDashpot final : public ContactModel {
 public:
  static void declare(ParamSpecs& s) {
    s.push_back(real("normal_stiffness", "", "N/m", "k_n: normal spring, F_n = k_n delta_n")
                    .positive()
                    .required());
    s.push_back(real("tangential_stiffness", "auto", "N/m",
                     "k_t: tangential spring; auto: 2/7 k_n (equal normal and tangential "
                     "periods for a sphere)")
                    .positive()
                    .allow_auto());
  }

  // [type.NAME] and wall keys: the law reads friction, rolling friction and
  // restitution (its stiffness is k_n, k_t above; no E or nu). e = 0 would
  // need infinite damping, so e > 0.
  static void declare_material(MaterialKeys& k) { declare_surface_keys(k, 0, true); }

  LinearSpringDashpot(const ParamSet& p, const PluginContext&)
      : normal_stiffness_(p.real("normal_stiffness")),
        tangential_stiffness_(p.is_auto("tangential_stiffness") ? 2.0 / 7.0 * normal_stiffness_
                                                                 : p.real("tangential_stiffness")) {
    check_stiffness("normal_stiffness", normal_stiffness_);
    check_stiffness("tangential_stiffness", tangential_stiffness_);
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
                  [](const LinearPair& c, const ContactKinematics& k, const ContactHistory& h, double dt) {
                    return force(c, k, h, dt);
                  });
  }

  // Undamped contact time pi / sqrt(k_n / m_ij) per pair (walls: m_ij = m_i),
  // independent of the impact speed, and the steps per contact its
  // restitution needs (at least 50, more until a head-on impact integrated
  // as the kernel does rebounds within 1 % of e, stepped_impact.hpp).
  // recommended = min over pairs of t_c / steps; hard_limit = t_c / 3 of the
  // shortest (omega dt = 1.05, inside Verlet's stability bound 2).
  TimeStepLimit time_step_limit(const ParticleStore& store, double impact_speed) const override {
    if (!(impact_speed > 0) || !std::isfinite(impact_speed))
      throw std::invalid_argument("linear-spring-dashpot: impact speed " + std::to_string(impact_speed) +
                                  " m/s is not accepted; it must be a finite number > 0");
    const double inf = std::numeric_limits<double>::infinity();
    double t_c = inf, step = inf, steps = 0, shortest_restitution = 1;
    std::string which = "no particle types", step_pair;
    for_each_contact_kind(store, table_, [&](const ParticleType&, const ParticleType&, const TypeMaterial& i,
                                             const TypeMaterial& j, bool wall, bool, const std::string& name) {
      const PairBase base = mix_pair(i, j, wall);
      const double t = contact_time(normal_stiffness_, base.effective_mass);
      const double e = base.restitution;
      const double n = e > 0 ? steps_for_restitution(oscillator(e), kPi, e, 0.01, 50) : 50;
      if (t < t_c) {
        t_c = t;
        which = name;
        shortest_restitution = e;
      }
      if (t / n < step) {
        step = t / n;
        steps = n;
        step_pair = name;
      }
    });
    TimeStepLimit limit;
    limit.recommended = step;
    limit.hard_limit = t_c / 3;
    limit.contact_time = t_c;
    limit.contact_pair = which;
    if (t_c < inf && shortest_restitution > 0)
      limit.restitution_error = restitution_error_table(oscillator(shortest_restitution), kPi, shortest_restitution);
    std::ostringstream o;
    o.precision(4);
    o << "linear contact time / " << steps << " (restitution within 1 %): t_c = " << step * steps << " s ("
      << step_pair << ", k_n = " << normal_stiffness_ << " N/m); shortest contact " << t_c << " s (" << which << ")";
    limit.reason = o.str();
    return limit;
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;
  // The law's head-on impact at unit approach speed and omega = 1: X'' = -X - 2 zeta X'.
  struct Oscillator {
    double two_zeta = 0;
    double operator()(double x, double v) const { return -x - two_zeta * v; }
  };
  static Oscillator oscillator(double e) { return {2 * damping_ratio(e)}; }

  void refresh(const ContactContext& ctx) {
    refresh_table("linear-spring-dashpot", ctx.particles, table_,
                  [this](const TypeMaterial& i, const TypeMaterial& j, bool wall, bool) {
                    return make_pair(mix_pair(i, j, wall), normal_stiffness_, tangential_stiffness_);
                  });
  }

  static void check_stiffness(const char* name, double v) {
    if (!(v > 0) || !std::isfinite(v))
      throw std::invalid_argument(std::string("linear-spring-dashpot: ") + name + " = " +
                                  std::to_string(v) + " N/m is not accepted; it must be a finite number > 0");
  }

  double normal_stiffness_;
  double tangential_stiffness_;
  PairTable<LinearPair> table_;
};

}  // namespace ovoid::contact::linear
