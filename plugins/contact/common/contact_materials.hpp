// The material keys ovoid's contact models declare, and the values the kernel
// hands them (ContactModel::set_materials) read into plain numbers. Each key
// has one bound, in its declaration: the kernel checks a run file against it
// and the model checks what it is given against the same declaration.
#pragma once
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "ovoid/contact.hpp"
#include "ovoid/params.hpp"

namespace ovoid::contact {

// One particle type's material as the model reads it; keys a model does not
// declare stay 0 and are not used by its law.
struct Material {
  double youngs_modulus = 0;       // E, Pa
  double poisson_ratio = 0;        // nu, -
  double friction = 0;             // sliding friction mu_s, -
  double rolling_friction = 0;     // mu_r, m
  double rolling_friction_dv = 0;  // mu_r / d_v, - (used when rolling_friction is 0)
  double restitution = 0;          // normal coefficient of restitution e, -
  // mu_r of a particle of volume-equivalent diameter d_v (m).
  double rolling_friction_for(double d_v) const {
    return rolling_friction > 0 ? rolling_friction : rolling_friction_dv * d_v;
  }
};

// One wall as the model reads it: a value not given takes the touching
// particle's. A rigid wall has no compliance (infinite E) in the mixing.
struct WallSide {
  std::string name;
  bool rigid = false;
  std::optional<double> youngs_modulus, poisson_ratio, friction, rolling_friction,
      rolling_friction_dv, restitution;
  bool operator==(const WallSide& o) const {
    return rigid == o.rigid && youngs_modulus == o.youngs_modulus && poisson_ratio == o.poisson_ratio &&
           friction == o.friction && rolling_friction == o.rolling_friction &&
           rolling_friction_dv == o.rolling_friction_dv && restitution == o.restitution;
  }
};

struct SceneMaterials {
  std::vector<Material> types;
  std::vector<WallSide> walls;
};

// Declarations. `min_restitution` is the smallest e the model's damping
// accepts (> 0 when `restitution_above_min`).
inline void declare_elastic_keys(MaterialKeys& k) {
  k.push_back({real("youngs_modulus", "1e7", "Pa", "Young's modulus E (at most 1e13 Pa, stiffer than any solid)")
                     .range(0, 1e13).excluding_min(),
               "1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j (and the shear moduli likewise); "
               "a rigid wall adds nothing"});
  k.push_back({real("poisson_ratio", "0.3", "-", "Poisson ratio nu").range(-1, 0.5).excluding_min(),
               "with E in E* and G*"});
  k.push_back({boolean("rigid", "", "the wall does not deform: E* = E/(1 - nu^2) of the particle alone"),
               "walls only: the wall's side of E* and G* is zero compliance", false, true});
}

inline void declare_surface_keys(MaterialKeys& k, double min_restitution, bool restitution_above_min) {
  k.push_back({real("friction", "0.3", "-", "sliding friction mu_s").at_least(0),
               "types: mean of the two; a wall that gives it: its value against every particle"});
  k.push_back({real("rolling_friction", "0", "m", "rolling friction mu_r (a length)").at_least(0),
               "types: mean of the two; a wall that gives it: its value"});
  k.push_back({real("rolling_friction_dv", "0", "-",
                    "rolling friction as a multiple of the particle's d_v (seed: 0.01), instead of "
                    "rolling_friction").at_least(0),
               "as rolling_friction; a wall's multiplies the touching particle's d_v"});
  ParamBuilder e = real("restitution", "0.5", "-", "normal coefficient of restitution e").range(min_restitution, 1);
  if (restitution_above_min) e.excluding_min();
  k.push_back({e, "types: mean of the two; a wall that gives it: its value against every particle"});
}

namespace detail {
// The value of a declared key, checked against its declaration (callers
// other than the kernel's run-file validator, e.g. tests, reach the model too).
inline std::optional<double> checked(const MaterialKeys& keys, const ParamSet& p, const std::string& where,
                                     const char* name) {
  for (const auto& k : keys) {
    if (k.spec.name != name || !p.has(name)) continue;
    const std::string raw = p.values().at(name);
    if (const std::string bad = check_value(k.spec, raw); !bad.empty())
      throw std::invalid_argument(where + " " + name + " = " + raw + " is not accepted; it must be " + bad);
    return k.spec.type == ParamType::boolean ? (p.boolean(name) ? 1.0 : 0.0) : p.real(name);
  }
  return std::nullopt;
}

inline void one_rolling_friction(const std::string& where, std::optional<double> abs, std::optional<double> rel) {
  if (abs.value_or(0) > 0 && rel.value_or(0) > 0)
    throw std::invalid_argument(where + " give rolling_friction (m) or rolling_friction_dv (multiple of d_v), "
                                "not both");
}
}  // namespace detail

// Reads the scene's materials in the model's keys; throws std::invalid_argument
// naming the section and key for a value outside its bound or a refused mix.
inline SceneMaterials read_materials(const MaterialKeys& keys, const ContactMaterials& given) {
  SceneMaterials out;
  for (const ParamSet& p : given.types) {
    const std::string where = "[" + p.section() + "]";
    auto value = [&](const char* name) { return detail::checked(keys, p, where, name).value_or(0.0); };
    Material m;
    m.youngs_modulus = value("youngs_modulus");
    m.poisson_ratio = value("poisson_ratio");
    m.friction = value("friction");
    m.rolling_friction = value("rolling_friction");
    m.rolling_friction_dv = value("rolling_friction_dv");
    m.restitution = value("restitution");
    detail::one_rolling_friction(where, m.rolling_friction, m.rolling_friction_dv);
    out.types.push_back(m);
  }
  for (const WallMaterial& w : given.walls) {
    const std::string where = "[" + w.values.section() + "] (wall " + w.name + ")";
    auto value = [&](const char* name) { return detail::checked(keys, w.values, where, name); };
    WallSide s;
    s.name = w.name;
    s.rigid = value("rigid").value_or(0) != 0;
    s.youngs_modulus = value("youngs_modulus");
    s.poisson_ratio = value("poisson_ratio");
    s.friction = value("friction");
    s.rolling_friction = value("rolling_friction");
    s.rolling_friction_dv = value("rolling_friction_dv");
    s.restitution = value("restitution");
    if (s.rigid && (s.youngs_modulus || s.poisson_ratio))
      throw std::invalid_argument(where + " rigid = true takes no youngs_modulus or poisson_ratio (a rigid wall "
                                  "does not deform); give either rigid = true or the wall's E and nu");
    detail::one_rolling_friction(where, s.rolling_friction, s.rolling_friction_dv);
    out.walls.push_back(s);
  }
  return out;
}

}  // namespace ovoid::contact
