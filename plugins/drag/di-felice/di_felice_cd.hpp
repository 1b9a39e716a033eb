// Di Felice (1994): Dallavalle's sphere drag C_D = (0.63 + 4.8 / sqrt(Re))^2
// with the voidage function eps^-chi(Re). Fitted for about 1e-2 < Re < 1e4.
// Shape enters only through d_v (the seed uses it for ellipsoids this way).
#pragma once
#include <cmath>

#include "drag_common/law_plugin.hpp"

namespace ovoid::drag::di_felice {

// C_D Re = (0.63 sqrt(Re) + 4.8)^2: finite at Re = 0 (23.04, i.e. 0.96 x Stokes).
inline double cd_re(double re) {
  const double s = 0.63 * std::sqrt(re) + 4.8;
  return s * s;
}

struct Law {
  struct TypeData { double d_v = 0; };
  static constexpr const char* name = "di-felice";
  static constexpr double re_max = 1e4;
  TypeData prepare(const ParticleType& t) const { return {t.d_v}; }
  double k(const TypeData& t, const ParticleState& p) const {
    return k_from_cd_re(cd_re(p.re), p.gas.viscosity, t.d_v, p.porosity, di_felice_chi(p.re));
  }
};

}  // namespace ovoid::drag::di_felice
