// Per type-pair constants of a contact model: the mixing rules for two
// materials and a small table, filled once when the particle types are known
// (and again only if they change), so the per-contact loop reads precomputed
// numbers and never allocates.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "ovoid/errors.hpp"
#include "ovoid/particles.hpp"

namespace ovoid::contact {

// What a contact law needs to know of one particle type.
struct TypeMaterial {
  double mass = 0;              // kg
  double min_inertia = 0;       // smallest principal moment, kg m^2
  double youngs_modulus = 0;    // E, Pa
  double poisson_ratio = 0;     // nu, -
  double friction = 0;          // mu_s, -
  double rolling_friction = 0;  // mu_r, m
  double restitution = 0;       // e, -
  bool operator==(const TypeMaterial& o) const {
    return mass == o.mass && min_inertia == o.min_inertia && youngs_modulus == o.youngs_modulus &&
           poisson_ratio == o.poisson_ratio && friction == o.friction &&
           rolling_friction == o.rolling_friction && restitution == o.restitution;
  }
};

inline TypeMaterial type_material(const ParticleType& t) {
  const Material& m = t.material;
  return {t.mass, std::min({t.inertia.x, t.inertia.y, t.inertia.z}), m.youngs_modulus,
          m.poisson_ratio, m.friction, m.rolling_friction, m.restitution};
}

// Throws std::invalid_argument naming the type, the property and the value
// when a material cannot give a finite contact law.
inline void check_material(const ParticleType& t) {
  const Material& m = t.material;
  auto bad = [&](const char* what, double v, const char* accepted) {
    throw std::invalid_argument("particle type '" + t.name + "': " + what + " = " +
                                std::to_string(v) + " is not accepted; it must be " + accepted);
  };
  if (!(t.mass > 0)) bad("mass (kg)", t.mass, "> 0 (set density and semi-axes)");
  if (!(std::min({t.inertia.x, t.inertia.y, t.inertia.z}) > 0))
    bad("smallest moment of inertia (kg m^2)", std::min({t.inertia.x, t.inertia.y, t.inertia.z}), "> 0");
  if (!(m.youngs_modulus > 0)) bad("youngs_modulus (Pa)", m.youngs_modulus, "> 0");
  if (!(m.poisson_ratio > -1 && m.poisson_ratio < 0.5)) bad("poisson_ratio", m.poisson_ratio, "in (-1, 0.5)");
  if (!(m.friction >= 0)) bad("friction", m.friction, ">= 0");
  if (!(m.rolling_friction >= 0)) bad("rolling_friction (m)", m.rolling_friction, ">= 0");
  if (!(m.restitution >= 0 && m.restitution <= 1)) bad("restitution", m.restitution, "in [0, 1]");
}

// Constants every ovoid contact law shares for one pair of types (or a type
// and a wall: same material as the particle, infinite mass and inertia).
struct PairBase {
  double effective_mass = 0;     // m_ij: 1/m_ij = 1/m_i + 1/m_j; wall: m_i, kg
  double effective_modulus = 0;  // E*: 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j, Pa
  double modulus_ratio = 0;      // E*/(4 G*), 1/G* = (2-nu_i)/G_i + (2-nu_j)/G_j, -
  double friction = 0;           // mu_s: mean of the two, -
  double rolling_friction = 0;   // mu_r: mean of the two, m
  double restitution = 0;        // e: mean of the two, -
  double rolling_inertia = 0;    // 1 / (1/I_min,i + 1/I_min,j) (wall: I_min,i), kg m^2
};

inline double shear_modulus(double youngs, double poisson) { return youngs / (2 * (1 + poisson)); }

inline PairBase mix_pair(const TypeMaterial& i, const TypeMaterial& j, bool wall) {
  PairBase p;
  p.effective_mass = wall ? i.mass : 1 / (1 / i.mass + 1 / j.mass);
  const double inv_e = (1 - i.poisson_ratio * i.poisson_ratio) / i.youngs_modulus +
                       (1 - j.poisson_ratio * j.poisson_ratio) / j.youngs_modulus;
  p.effective_modulus = 1 / inv_e;
  const double inv_g = (2 - i.poisson_ratio) / shear_modulus(i.youngs_modulus, i.poisson_ratio) +
                       (2 - j.poisson_ratio) / shear_modulus(j.youngs_modulus, j.poisson_ratio);
  // Mindlin: initial tangential stiffness 8 G* a against normal 2 E* a; for one
  // material E*/(4 G*) = (2 - nu) / (2 (1 - nu)), the seed's delta_t,max factor.
  p.modulus_ratio = p.effective_modulus * inv_g / 4;
  p.friction = 0.5 * (i.friction + j.friction);
  p.rolling_friction = 0.5 * (i.rolling_friction + j.rolling_friction);
  p.restitution = 0.5 * (i.restitution + j.restitution);
  p.rolling_inertia = 1 / (1 / i.min_inertia + (wall ? 0.0 : 1 / j.min_inertia));
  return p;
}

// Table of per-pair constants, indexed by the two type indices (and one row
// for walls). refresh() is cheap when nothing changed: it compares the types'
// materials in place, without allocating.
template <class Pair>
class PairTable {
 public:
  // make(const TypeMaterial& i, const TypeMaterial& j, bool wall) -> Pair
  template <class Make>
  void refresh(const ParticleStore& store, Make&& make) {
    if (matches(store)) return;
    const std::size_t n = store.types.size();
    key_.clear();
    for (const auto& t : store.types) {
      check_material(t);
      key_.push_back(type_material(t));
    }
    pairs_.clear();
    walls_.clear();
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = 0; b < n; ++b) pairs_.push_back(make(key_[a], key_[b], false));
      walls_.push_back(make(key_[a], key_[a], true));
    }
    n_ = n;
  }
  const Pair& pair(std::uint32_t a, std::uint32_t b) const { return pairs_[a * n_ + b]; }
  const Pair& wall(std::uint32_t a) const { return walls_[a]; }
  std::size_t types() const { return n_; }

 private:
  bool matches(const ParticleStore& store) const {
    if (store.types.size() != key_.size() || key_.empty()) return false;
    for (std::size_t a = 0; a < key_.size(); ++a)
      if (!(type_material(store.types[a]) == key_[a])) return false;
    return true;
  }
  std::vector<TypeMaterial> key_;
  std::vector<Pair> pairs_, walls_;
  std::size_t n_ = 0;
};

// Refreshes a model's table for the store of this call; a material the law
// cannot use becomes an InputError that names the model, type and value.
template <class Table, class Make>
void refresh_table(const char* model, const ParticleStore* store, Table& table, Make&& make) {
  if (!store) throw RunError(std::string(model) + ": compute() called without a particle store");
  try {
    table.refresh(*store, make);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string(model) + ": " + e.what());
  }
}

// Calls f(type_a, type_b, wall) for every unordered pair of types and every
// type against a wall (then type_b is type_a): for time-step estimates.
template <class F>
void for_each_type_pair(const ParticleStore& store, F&& f) {
  const std::size_t n = store.types.size();
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a; b < n; ++b) f(store.types[a], store.types[b], false);
    f(store.types[a], store.types[a], true);
  }
}

}  // namespace ovoid::contact
