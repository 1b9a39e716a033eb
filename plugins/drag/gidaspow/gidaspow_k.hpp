// Gidaspow (1994): Ergun (a = 150, b = 1.75, surface-volume diameter phi d_v)
// below the switch porosity (0.8), Wen & Yu above. The switch is a step: K
// jumps there (Ergun/Wen-Yu = 1.03 to 3.7 for Re 5 to 1000); that is Gidaspow's model.
#pragma once
#include "drag_common/law_plugin.hpp"

namespace ovoid::drag::gidaspow {

struct Law {
  struct TypeData { double volume = 0, d_v = 0, phi = 1; };
  static constexpr const char* name = "gidaspow";
  static constexpr double re_max = 1e5;
  double switch_porosity = 0.8;
  TypeData prepare(const ParticleType& t) const { return {t.volume, t.d_v, law_sphericity(t)}; }
  double k(const TypeData& t, const ParticleState& p) const {
    if (p.porosity < switch_porosity)
      return ergun_k(ErgunConstants{}, p.gas.density, p.gas.viscosity, t.volume, t.d_v, t.phi,
                     p.porosity, p.slip_speed);
    return k_from_cd_re(wen_yu_cd_re(p.re), p.gas.viscosity, t.d_v, p.porosity, wen_yu_chi);
  }
};

}  // namespace ovoid::drag::gidaspow
