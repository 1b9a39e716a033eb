// Per type-pair constants of a contact model: the mixing rules for two
// materials (or a material and a wall) and a small table, filled once when the particle types are known
// (and again only if they change), so the per-contact loop reads precomputed
// numbers and never allocates.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "contact_materials.hpp"
#include "ovoid/errors.hpp"
#include "ovoid/particles.hpp"

namespace ovoid::contact {

// What a contact law needs to know of one particle type (or of a wall's side
// of a contact with one).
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

inline TypeMaterial type_material(const ParticleType& t, const Material& m) {
  return {t.mass, std::min({t.inertia.x, t.inertia.y, t.inertia.z}), m.youngs_modulus,
          m.poisson_ratio, m.friction, m.rolling_friction_for(t.d_v), m.restitution};
}

// The wall's side of a contact with a particle of type t (material m): the
// wall's own values where it gives them, the particle's elsewhere.
inline TypeMaterial wall_material(const ParticleType& t, const Material& m, const WallSide& w) {
  TypeMaterial s = type_material(t, m);
  s.youngs_modulus = w.youngs_modulus.value_or(s.youngs_modulus);
  s.poisson_ratio = w.poisson_ratio.value_or(s.poisson_ratio);
  s.friction = w.friction.value_or(s.friction);
  if (w.rolling_friction.value_or(0) > 0 || w.rolling_friction_dv.value_or(0) > 0)
    s.rolling_friction = w.rolling_friction.value_or(0) > 0 ? *w.rolling_friction : *w.rolling_friction_dv * t.d_v;
  else if (w.rolling_friction || w.rolling_friction_dv)
    s.rolling_friction = 0;  // given as 0: no rolling friction against this wall
  s.restitution = w.restitution.value_or(s.restitution);
  return s;
}

// Throws std::invalid_argument naming the type when its mass or inertia
// cannot give a finite contact law (the material values are checked against
// their declared bounds when the model reads them).
inline void check_type(const ParticleType& t) {
  auto bad = [&](const char* what, double v, const char* accepted) {
    throw std::invalid_argument("particle type '" + t.name + "': " + what + " = " +
                                std::to_string(v) + " is not accepted; it must be " + accepted);
  };
  if (!(t.mass > 0)) bad("mass (kg)", t.mass, "> 0 (set density and semi-axes)");
  if (!(std::min({t.inertia.x, t.inertia.y, t.inertia.z}) > 0))
    bad("smallest moment of inertia (kg m^2)", std::min({t.inertia.x, t.inertia.y, t.inertia.z}), "> 0");
}

// Constants every ovoid contact law shares for one pair of types (or a type
// and a wall: infinite mass and inertia).
struct PairBase {
  double effective_mass = 0;     // m_ij: 1/m_ij = 1/m_i + 1/m_j; wall: m_i, kg
  double effective_modulus = 0;  // E*: 1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j, Pa (mix_elastic)
  double modulus_ratio = 0;      // E*/(4 G*), 1/G* = (2-nu_i)/G_i + (2-nu_j)/G_j, - (mix_elastic)
  double friction = 0;           // mu_s: mean of the two; wall: the wall's, -
  double rolling_friction = 0;   // mu_r: mean of the two; wall: the wall's, m
  double restitution = 0;        // e: mean of the two; wall: the wall's, -
  double rolling_inertia = 0;    // 1 / (1/I_min,i + 1/I_min,j) (wall: I_min,i), kg m^2
};

inline double shear_modulus(double youngs, double poisson) { return youngs / (2 * (1 + poisson)); }

// Mass, friction, restitution and rolling constants of a pair of types
// (wall = false) or of a type i against a wall whose side is j.
inline PairBase mix_pair(const TypeMaterial& i, const TypeMaterial& j, bool wall) {
  PairBase p;
  p.effective_mass = wall ? i.mass : 1 / (1 / i.mass + 1 / j.mass);
  // A wall's value is the pair's (the wall's side carries the particle's where
  // the wall gives none); between types, the mean.
  p.friction = wall ? j.friction : 0.5 * (i.friction + j.friction);
  p.rolling_friction = wall ? j.rolling_friction : 0.5 * (i.rolling_friction + j.rolling_friction);
  p.restitution = wall ? j.restitution : 0.5 * (i.restitution + j.restitution);
  p.rolling_inertia = 1 / (1 / i.min_inertia + (wall ? 0.0 : 1 / j.min_inertia));
  return p;
}

// E* and E*/(4 G*) of the pair; j_rigid: j does not deform (zero compliance).
inline void mix_elastic(PairBase& p, const TypeMaterial& i, const TypeMaterial& j, bool j_rigid) {
  const double compliance_j = j_rigid ? 0.0 : (1 - j.poisson_ratio * j.poisson_ratio) / j.youngs_modulus;
  const double inv_e = (1 - i.poisson_ratio * i.poisson_ratio) / i.youngs_modulus + compliance_j;
  p.effective_modulus = 1 / inv_e;
  const double shear_j = j_rigid ? 0.0 : (2 - j.poisson_ratio) / shear_modulus(j.youngs_modulus, j.poisson_ratio);
  const double inv_g = (2 - i.poisson_ratio) / shear_modulus(i.youngs_modulus, i.poisson_ratio) + shear_j;
  // Mindlin: initial tangential stiffness 8 G* a against normal 2 E* a; for one
  // material E*/(4 G*) = (2 - nu) / (2 (1 - nu)), the seed's delta_t,max factor.
  p.modulus_ratio = p.effective_modulus * inv_g / 4;
}

// Table of per-pair constants, indexed by the two type indices, and by type
// and wall for the walls. refresh() is cheap when nothing changed: it
// compares the types in place, without allocating.
template <class Pair>
class PairTable {
 public:
  void set_materials(SceneMaterials materials) {
    materials_ = std::move(materials);
    given_ = true;
    key_.clear();
    uniform_walls_ = true;
    for (const auto& w : materials_.walls) uniform_walls_ = uniform_walls_ && w == materials_.walls.front();
  }
  const SceneMaterials& materials() const { return materials_; }
  const Material& material(std::size_t type) const { return materials_.types.at(type); }

  // make(const TypeMaterial& i, const TypeMaterial& j, bool wall, bool rigid) -> Pair;
  // for a wall j is the wall's side (wall_material) and rigid its flag.
  template <class Make>
  void refresh(const ParticleStore& store, Make&& make) {
    if (matches(store)) return;
    check(store);
    const std::size_t n = store.types.size(), walls = materials_.walls.size();
    key_.clear();
    for (std::size_t a = 0; a < n; ++a) {
      check_type(store.types[a]);
      key_.push_back(type_material(store.types[a], materials_.types[a]));
    }
    pairs_.clear();
    walls_.clear();
    for (std::size_t a = 0; a < n; ++a) {
      for (std::size_t b = 0; b < n; ++b) pairs_.push_back(make(key_[a], key_[b], false, false));
      for (const WallSide& w : materials_.walls)
        walls_.push_back(make(key_[a], wall_material(store.types[a], materials_.types[a], w), true, w.rigid));
    }
    n_ = n;
    n_walls_ = walls;
  }
  const Pair& pair(std::uint32_t a, std::uint32_t b) const { return pairs_[a * n_ + b]; }
  const Pair& wall(std::uint32_t a, std::uint32_t w) const { return walls_[a * n_walls_ + w]; }
  std::size_t types() const { return n_; }
  std::size_t walls() const { return n_walls_; }
  // Every wall of the same material: one type then has one wall constant.
  bool uniform_walls() const { return uniform_walls_; }

  // The scene's types need materials: throws std::invalid_argument otherwise.
  void check(const ParticleStore& store) const {
    if (!given_ || store.types.size() != materials_.types.size())
      throw std::invalid_argument("the scene has " + std::to_string(store.types.size()) +
                                  " particle types but materials for " + std::to_string(materials_.types.size()) +
                                  (given_ ? "" : " (set_materials was not called)"));
  }

 private:
  bool matches(const ParticleStore& store) const {
    if (store.types.size() != key_.size() || key_.empty()) return false;
    for (std::size_t a = 0; a < key_.size(); ++a)
      if (!(type_material(store.types[a], materials_.types[a]) == key_[a])) return false;
    return true;
  }
  SceneMaterials materials_;
  bool given_ = false, uniform_walls_ = true;
  std::vector<TypeMaterial> key_;
  std::vector<Pair> pairs_, walls_;
  std::size_t n_ = 0, n_walls_ = 0;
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

// Calls f(type_a, type_b, a, b, wall) for every unordered pair of types and
// f(type_a, type_a, a, w, true) for every type against every wall w: for
// time-step estimates.
template <class F>
void for_each_type_pair(const ParticleStore& store, std::size_t walls, F&& f) {
  const std::size_t n = store.types.size();
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a; b < n; ++b) f(store.types[a], store.types[b], a, b, false);
    for (std::size_t w = 0; w < walls; ++w) f(store.types[a], store.types[a], a, w, true);
  }
}

// Every kind of contact of a scene, each once, for the time-step limits:
// f(a, b, i, j, wall, rigid, name) with both sides' types and materials
// (for a wall, b is a and j the wall's side), whether the wall is rigid, and
// the pair's name ("glass-steel", "glass-wall z-").
template <class Pair, class F>
void for_each_contact_kind(const ParticleStore& store, const PairTable<Pair>& table, F&& f) {
  table.check(store);
  const auto& walls = table.materials().walls;
  for_each_type_pair(store, walls.size(), [&](const ParticleType& a, const ParticleType& b, std::size_t ia,
                                              std::size_t jb, bool wall) {
    check_type(a);
    check_type(b);
    const TypeMaterial i = type_material(a, table.material(ia));
    const TypeMaterial j = wall ? wall_material(a, table.material(ia), walls[jb]) : type_material(b, table.material(jb));
    f(a, b, i, j, wall, wall && walls[jb].rigid, a.name + "-" + (wall ? "wall " + walls[jb].name : b.name));
  });
}

}  // namespace ovoid::contact
