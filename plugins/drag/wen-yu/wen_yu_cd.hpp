// Wen & Yu (1966): C_D = 24/Re (1 + 0.15 Re^0.687) for Re < 1000, 0.44 above,
// with the voidage factor eps^-2.65 of the two-fluid form
//   beta = 3/4 C_D eps (1 - eps) rho_f |u - v| / d_v eps^-2.65,  K = V_p beta / (1 - eps),
// i.e. Di Felice's per-particle form with chi = 3.65. Meant for dilute
// suspensions (eps > 0.8 in Gidaspow's use); shape enters only through d_v.
#pragma once
#include "drag_common/law_plugin.hpp"

namespace ovoid::drag::wen_yu {

struct Law {
  struct TypeData { double d_v = 0; };
  static constexpr const char* name = "wen-yu";
  static constexpr double re_max = 1e5;  // Newton regime constant up to the drag crisis
  TypeData prepare(const ParticleType& t) const { return {t.d_v}; }
  double k(const TypeData& t, const ParticleState& p) const {
    return k_from_cd_re(wen_yu_cd_re(p.re), p.gas.viscosity, t.d_v, p.porosity, wen_yu_chi);
  }
};

}  // namespace ovoid::drag::wen_yu
