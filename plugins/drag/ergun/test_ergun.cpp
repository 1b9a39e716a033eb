// ergun: a fixed bed's pressure gradient from the per-particle K against
// Ergun's equation computed independently, Wu's constants, porosity clamps.
#include <gtest/gtest.h>

#include <cmath>

#include "drag_common/single_particle.hpp"
#include "ergun_k.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::drag;
const GasProperties air{1.2, 1.8e-5};

// Ergun (1952): dP/L = a mu (1-eps)^2 U / (eps^3 (phi d)^2) + b rho (1-eps) U^2 / (eps^3 phi d).
double ergun_dpdl(double a, double b, double eps, double u_superficial, double phi_d) {
  const double e3 = eps * eps * eps;
  return a * air.viscosity * (1 - eps) * (1 - eps) * u_superficial / (e3 * phi_d * phi_d) +
         b * air.density * (1 - eps) * u_superficial * u_superficial / (e3 * phi_d);
}

// A fixed bed of porosity eps: n = (1-eps)/V_p particles per m^3, each with
// K at interstitial slip w = U/eps. With the pressure-gradient force -V_p grad p
// on the particles, the gas balance gives n K w = eps dP/L.
double bed_dpdl(DragLaw& law, const SingleParticle& p, double eps, double u_superficial) {
  const double w = u_superficial / eps;
  const double n = (1 - eps) / p.type().volume;
  return n * p.k(law, w, 0, eps, air) * w / eps;
}

TEST(Ergun, FixedBedPressureGradient) {
  // Reference: Ergun's equation above for the seed's plastic particles (Table 2:
  // 1.682 x 5.5 x 5.5 mm, phi from the exact area = 0.768) at the seed's bed
  // porosities and superficial velocities 0.1-2 m/s; tolerance 1e-12.
  LawPlugin<ergun::Law> law({}, {0.2, 0.8});
  SingleParticle p(0.841e-3, 2.75e-3, 2.75e-3, 950);
  const double phi_d = p.type().sphericity * p.type().d_v;
  for (double eps : {0.36, 0.4, 0.5})
    for (double u : {0.1, 0.8, 2.0})
      EXPECT_NEAR(bed_dpdl(law, p, eps, u) / ergun_dpdl(150, 1.75, eps, u, phi_d), 1.0, 1e-12);
}

TEST(Ergun, WuConstants) {
  // Reference: Ergun's equation with Wu (2001) a = 102.93, b = 2.5 (the seed's
  // Figure 2 "modified Ergun"); tolerance 1e-12.
  ergun::Law wu;
  wu.constants = {102.93, 2.5};
  LawPlugin<ergun::Law> law(wu, {0.2, 0.8});
  SingleParticle p(0.841e-3, 2.75e-3, 2.75e-3, 950);
  const double phi_d = p.type().sphericity * p.type().d_v;
  EXPECT_NEAR(bed_dpdl(law, p, 0.4, 1.2) / ergun_dpdl(102.93, 2.5, 0.4, 1.2, phi_d), 1.0, 1e-12);
}

TEST(Ergun, ClampsDiluteAndDensePorosity) {
  // Reference: outside [min_porosity, max_porosity] the bed value at the bound
  // is used and counted. Zero slip leaves the finite viscous part.
  LawPlugin<ergun::Law> law({}, {0.2, 0.8});
  SingleParticle p(1e-3, 1e-3, 1e-3);
  DragTally tally;
  EXPECT_DOUBLE_EQ(p.k(law, 0.5, 0, 0.95, air, {}, &tally), p.k(law, 0.5, 0, 0.8, air, {}, &tally));
  EXPECT_DOUBLE_EQ(p.k(law, 0.5, 0, 0.1, air, {}, &tally), p.k(law, 0.5, 0, 0.2, air, {}, &tally));
  EXPECT_EQ(tally.porosity_clamps, 2u);
  EXPECT_EQ(tally.evaluations, 4u);
  const double k0 = p.k(law, 0.0, 0, 0.4, air);
  EXPECT_NEAR(k0, p.type().volume * 150 * air.viscosity * 0.6 / (0.4 * 2e-3 * 2e-3), 1e-12 * k0);
}

}  // namespace
