// Ganser (1993), Powder Technol. 77, 143-152:
//   C_D / K2 = 24 / (Re K1 K2) (1 + 0.1118 (Re K1 K2)^0.6567)
//              + 0.4305 / (1 + 3305 / (Re K1 K2)),
// Newton shape factor K2 = 10^(1.8148 (-log10 phi)^0.5743), and Stokes shape
// factor K1 either
//   isometric:  K1 = (1/3 + 2/3 phi^-1/2)^-1, or
//   projected:  K1 = (d_n / (3 d_v) + 2/3 phi^-1/2)^-1, d_n the diameter of the
//               circle of the particle's projected area normal to the slip
//               (d_n / d_v = phi_perp^-1/2), from each particle's orientation.
// Ganser's wall term -2.25 d_v / D (container diameter D) is left out.
// Fitted for Re K1 K2 < 1e5. Voidage: Di Felice's eps^-chi, as in the seed.
// Note: at K1 = K2 = 1 the correlation lies 15-26% below the standard sphere
// curve for 10 < Re < 1000 (see docs/drag-laws.md), which is why Ganser is the
// outlier in the seed's Figure 2.
#pragma once
#include <cmath>

#include "drag_common/law_plugin.hpp"
#include "ovoid/shape.hpp"

namespace ovoid::drag::ganser {

inline double newton_factor(double phi) {
  return std::pow(10.0, 1.8148 * std::pow(-std::log10(phi), 0.5743));
}
inline double stokes_factor(double phi, double dn_over_dv) {
  return 1.0 / (dn_over_dv / 3.0 + 2.0 / (3.0 * std::sqrt(phi)));
}
inline double stokes_factor_isometric(double phi) { return stokes_factor(phi, 1.0); }

// C_D Re = K2 [24 / (K1 K2) (1 + 0.1118 r^0.6567) + 0.4305 Re r / (r + 3305)], r = Re K1 K2.
inline double cd_re(double re, double k1, double k2) {
  const double r = re * k1 * k2;
  return k2 * (24.0 / (k1 * k2) * (1 + 0.1118 * std::pow(r, 0.6567)) + 0.4305 * re * r / (r + 3305));
}

enum class StokesForm { projected, isometric };

struct Law {
  struct TypeData {
    double d_v = 0, a = 0, b = 0, c = 0, phi = 1, k1_iso = 1, k2 = 1;
    bool is_sphere = true;
  };
  static constexpr const char* name = "ganser";
  static constexpr double re_max = 1e5;
  StokesForm form = StokesForm::projected;

  TypeData prepare(const ParticleType& t) const {
    const double phi = law_sphericity(t);
    return {t.d_v, t.a, t.b, t.c, phi, stokes_factor_isometric(phi), newton_factor(phi), t.is_sphere};
  }
  double k(const TypeData& t, const ParticleState& p) const {
    double k1 = t.k1_iso;
    if (form == StokesForm::projected && !t.is_sphere) {
      const double area = shape::projected_area(t.a, t.b, t.c, slip_direction_body(p));
      k1 = stokes_factor(t.phi, std::sqrt(area / (0.25 * pi * t.d_v * t.d_v)));
    }
    return k_from_cd_re(cd_re(p.re, k1, t.k2), p.gas.viscosity, t.d_v, p.porosity,
                        di_felice_chi(p.re));
  }
};

}  // namespace ovoid::drag::ganser
