// Hoelzer & Sommerfeld (2008), Powder Technol. 184, 361-365:
//   C_D = 8/Re phi_par^-1/2 + 16/Re phi^-1/2 + 3/sqrt(Re) phi^-3/4
//         + 0.42 10^(0.4 (-log10 phi)^0.2) / phi_perp,
// phi the sphericity, phi_perp and phi_par the crosswise and lengthwise
// sphericities of each particle's orientation against its slip velocity
// (definitions in ovoid/shape.hpp). C_D is referred to pi d_v^2 / 4 and Re to
// d_v. The seed's Table 1 prints the second term with phi_perp instead of
// phi; `second_term = seed` reproduces that, `paper` (default) is the 2008 form.
// Fitted to data up to Re ~ 1e5 with phi from ~0.1 to 1; for a sphere it is
// 24/Re + 3/sqrt(Re) + 0.42. Voidage: Di Felice's eps^-chi, as in the seed.
#pragma once
#include <cmath>

#include "drag_common/law_plugin.hpp"
#include "ovoid/shape.hpp"

namespace ovoid::drag::holzer_sommerfeld {

enum class SecondTerm { paper, seed };

// C_D Re, finite at Re = 0.
inline double cd_re(double re, double phi, double phi_perp, double phi_par, SecondTerm second) {
  const double second_phi = second == SecondTerm::paper ? phi : phi_perp;
  return 8 / std::sqrt(phi_par) + 16 / std::sqrt(second_phi) + 3 * std::sqrt(re) / std::pow(phi, 0.75) +
         0.42 * std::pow(10.0, 0.4 * std::pow(-std::log10(phi), 0.2)) * re / phi_perp;
}

struct Law {
  struct TypeData {
    double d_v = 0, a = 0, b = 0, c = 0, phi = 1, half_area = 0, sphere_section = 0;
    bool is_sphere = true;
  };
  static constexpr const char* name = "holzer-sommerfeld";
  static constexpr double re_max = 1e5;
  SecondTerm second = SecondTerm::paper;

  TypeData prepare(const ParticleType& t) const {
    return {t.d_v, t.a, t.b, t.c, law_sphericity(t), 0.5 * shape::surface_area(t.a, t.b, t.c),
            0.25 * pi * t.d_v * t.d_v, t.is_sphere};
  }
  double k(const TypeData& t, const ParticleState& p) const {
    double phi_perp = 1, phi_par = 1;
    if (!t.is_sphere) {
      const Vec3 d = slip_direction_body(p);
      phi_perp = t.sphere_section / shape::projected_area(t.a, t.b, t.c, d);
      phi_par = t.sphere_section /
                (t.half_area - shape::mean_longitudinal_projected_area(t.a, t.b, t.c, d));
    }
    return k_from_cd_re(cd_re(p.re, t.phi, phi_perp, phi_par, second), p.gas.viscosity, t.d_v,
                        p.porosity, di_felice_chi(p.re));
  }
};

}  // namespace ovoid::drag::holzer_sommerfeld
