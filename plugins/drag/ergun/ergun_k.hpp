// Ergun (1952) bed law as a per-particle drag coefficient (seed Table 1):
//   K = V_p beta / (1 - eps),
//   beta = a mu_f (1-eps)^2 / (eps (phi d_v)^2) + b rho_f (1-eps) |u-v| / (phi d_v),
// a = 150, b = 1.75 (Ergun) or 102.93, 2.5 (Wu 2001, the seed's plastic
// particles). phi d_v is the surface-volume diameter. A packed-bed law: valid
// for bed porosities ~0.26-0.8; the closure itself is in drag_common/closures.hpp
// (shared with gidaspow).
#pragma once
#include "drag_common/law_plugin.hpp"

namespace ovoid::drag::ergun {

struct Law {
  struct TypeData { double volume = 0, d_v = 0, phi = 1; };
  static constexpr const char* name = "ergun";
  static constexpr double re_max = 1e3;  // Re = rho d U / mu of Ergun's packed-bed data
  ErgunConstants constants;
  TypeData prepare(const ParticleType& t) const { return {t.volume, t.d_v, law_sphericity(t)}; }
  double k(const TypeData& t, const ParticleState& p) const {
    return ergun_k(constants, p.gas.density, p.gas.viscosity, t.volume, t.d_v, t.phi, p.porosity,
                   p.slip_speed);
  }
};

}  // namespace ovoid::drag::ergun
