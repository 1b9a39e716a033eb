// Haider & Levenspiel (1989), Powder Technol. 58, 63-70: four-parameter C_D of
// isometric non-spherical particles from their sphericity phi,
//   C_D = 24/Re (1 + A Re^B) + C / (1 + D/Re),
//   A = exp(2.3288 - 6.4581 phi + 2.4486 phi^2),  B = 0.0964 + 0.5565 phi,
//   C = exp(4.905 - 13.8944 phi + 18.4222 phi^2 - 10.2599 phi^3),
//   D = exp(1.4681 + 12.2584 phi - 20.7322 phi^2 + 15.8855 phi^3).
// Fitted for Re < 2.6e5; orientation is ignored; the Stokes limit is 24/Re
// whatever the shape. Voidage: Di Felice's eps^-chi, as in the seed.
#pragma once
#include <cmath>

#include "drag_common/law_plugin.hpp"

namespace ovoid::drag::haider_levenspiel {

struct Coefficients { double A, B, C, D; };

inline Coefficients coefficients(double phi) {
  const double p2 = phi * phi, p3 = p2 * phi;
  return {std::exp(2.3288 - 6.4581 * phi + 2.4486 * p2), 0.0964 + 0.5565 * phi,
          std::exp(4.905 - 13.8944 * phi + 18.4222 * p2 - 10.2599 * p3),
          std::exp(1.4681 + 12.2584 * phi - 20.7322 * p2 + 15.8855 * p3)};
}

// C_D Re = 24 (1 + A Re^B) + C Re^2 / (Re + D): finite at Re = 0.
inline double cd_re(const Coefficients& k, double re) {
  return 24 * (1 + k.A * std::pow(re, k.B)) + k.C * re * re / (re + k.D);
}

struct Law {
  struct TypeData { double d_v = 0; Coefficients coeff{}; };
  static constexpr const char* name = "haider-levenspiel";
  static constexpr double re_max = 2.6e5;
  TypeData prepare(const ParticleType& t) const { return {t.d_v, coefficients(law_sphericity(t))}; }
  double k(const TypeData& t, const ParticleState& p) const {
    return k_from_cd_re(cd_re(t.coeff, p.re), p.gas.viscosity, t.d_v, p.porosity,
                        di_felice_chi(p.re));
  }
};

}  // namespace ovoid::drag::haider_levenspiel
