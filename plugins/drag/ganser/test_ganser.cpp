// ganser: shape factors against Pettyjohn & Christiansen, the Stokes limit,
// the published sphere form, and the orientation-dependent (projected) K1.
#include <gtest/gtest.h>

#include <cmath>

#include "drag_common/single_particle.hpp"
#include "drag_common/standard_curve.hpp"
#include "ganser_cd.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::drag;
const GasProperties air{1.2, 1.8e-5};

TEST(Ganser, IsometricStokesFactorMatchesPettyjohnChristiansen) {
  // Reference: Pettyjohn & Christiansen (1948) Stokes-regime data fit
  // K1 = 0.843 log10(phi / 0.065) for isometric particles; Ganser's form agrees
  // within 2% for a cube (phi = 0.806: 0.9294 vs 0.9218) and a tetrahedron
  // (phi = 0.671: 0.8721 vs 0.8550); tolerance 2.5%.
  for (double phi : {0.806, 0.671, 0.9}) {
    const double pc = 0.843 * std::log10(phi / 0.065);
    EXPECT_NEAR(ganser::stokes_factor_isometric(phi) / pc, 1.0, 0.025) << phi;
  }
  EXPECT_DOUBLE_EQ(ganser::newton_factor(1.0), 1.0);
  EXPECT_DOUBLE_EQ(ganser::stokes_factor_isometric(1.0), 1.0);
}

TEST(Ganser, SphereLimitIsThePublishedSphereForm) {
  // Reference: Ganser (1993) at K1 = K2 = 1, C_D = 24/Re (1 + 0.1118 Re^0.6567)
  // + 0.4305 / (1 + 3305/Re), written out here; tolerance 1e-12. Against the
  // standard curve (Clift et al. 1978) it runs low: measured -1.7% (Re 1),
  // -15% (10), -26% (100), -21% (1000); checked as below -10% at Re = 100 so the
  // documented deviation stays true.
  const double r = 2e-3;
  LawPlugin<ganser::Law> law({}, {0.3, 1.0});
  SingleParticle p(r, r, r);
  for (double re : {0.5, 5.0, 50.0, 500.0, 5e4}) {
    const double ref = 24 / re * (1 + 0.1118 * std::pow(re, 0.6567)) + 0.4305 / (1 + 3305 / re);
    EXPECT_NEAR(p.cd(law, re, 0, 1.0, air) / ref, 1.0, 1e-12) << re;
  }
  EXPECT_LT(p.cd(law, 100, 0, 1.0, air) / reference::clift_sphere_cd(100), 0.9);
}

TEST(Ganser, StokesLimitIsStokesDragOverK1) {
  // Reference: Ganser's definition of K1, F = 3 pi mu d_v w / K1 as Re -> 0.
  // Plastic particle of seed Table 2 flying edge-on (slip along its long axis
  // b): projected area pi a c, d_n / d_v = sqrt(4 a c / d_v^2).
  LawPlugin<ganser::Law> law({}, {0.3, 1.0});
  const double a = 0.841e-3, b = 2.75e-3, c = 2.75e-3;
  SingleParticle p(a, b, c);
  const double dv = p.type().d_v, phi = p.type().sphericity;
  const double k1 = 1 / (std::sqrt(4 * a * c / (dv * dv)) / 3 + 2 / (3 * std::sqrt(phi)));
  // A slip of Re = 1e-12 fixes the direction (zero slip falls back to x');
  // the Oseen-like term is then 0.1118 (1e-12)^0.6567 ~ 1e-9: tolerance 1e-8.
  const double w = p.slip_for(1e-12, 1.0, air);
  EXPECT_NEAR(p.k(law, w, pi / 2, 1.0, air) / (3 * pi * air.viscosity * dv / k1), 1.0, 1e-8);
}

TEST(Ganser, ProjectedFormDependsOnOrientationIsometricDoesNot) {
  // Reference: broadside (slip along the short axis a) shows the largest area
  // pi b c, so d_n and the drag are larger than edge-on; the isometric form
  // gives one value. Tolerance: broadside / edge-on > 1.05 at Re = 10.
  ganser::Law iso;
  iso.form = ganser::StokesForm::isometric;
  LawPlugin<ganser::Law> projected({}, {0.3, 1.0}), isometric(iso, {0.3, 1.0});
  SingleParticle p(0.841e-3, 2.75e-3, 2.75e-3);
  const double broad = p.cd(projected, 10, 0, 1.0, air), edge = p.cd(projected, 10, pi / 2, 1.0, air);
  EXPECT_GT(broad / edge, 1.05);
  EXPECT_DOUBLE_EQ(p.cd(isometric, 10, 0, 1.0, air), p.cd(isometric, 10, pi / 2, 1.0, air));
}

}  // namespace
