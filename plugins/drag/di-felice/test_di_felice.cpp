// di-felice: the voidage exponent, the sphere C_D against Dallavalle's formula
// and the standard curve, the Stokes limit, porosity handling.
#include <gtest/gtest.h>

#include <cmath>

#include "di_felice_cd.hpp"
#include "drag_common/single_particle.hpp"
#include "drag_common/standard_curve.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::drag;
const GasProperties air{1.2, 1.8e-5};  // seed Table 2
constexpr double r = 0.5 * 8.634e-3;   // seed Table 3 sphere, m

TEST(DiFelice, VoidageExponent) {
  // Reference: Di Felice (1994): chi = 3.7 - 0.65 at log10 Re = 1.5, -> 3.7 far
  // from it (3.7 - 0.65 e^-4.5 = 3.6928 at Re = 3.162e4); tolerance 1e-12.
  EXPECT_NEAR(di_felice_chi(std::pow(10.0, 1.5)), 3.05, 1e-12);
  EXPECT_NEAR(di_felice_chi(std::pow(10.0, 4.5)), 3.7 - 0.65 * std::exp(-4.5), 1e-12);
  EXPECT_DOUBLE_EQ(di_felice_chi(0.0), 3.7);
}

TEST(DiFelice, SphereDragIsDallavalleAndNearTheStandardCurve) {
  // Reference 1: C_D = (0.63 + 4.8/sqrt(Re))^2 at eps = 1 (the law itself,
  // recovered from the force: checks Re, the 1/8 pi d_v^2 area and K = F/w);
  // tolerance 1e-12. Reference 2: Clift, Grace & Weber (1978) standard curve;
  // Dallavalle lies above it by 2.3% (Re 0.1), 8.6% (1), 8.3% (10), 13.3% (100),
  // so tolerance 14% for 0.1 <= Re <= 100.
  LawPlugin<di_felice::Law> law({}, {0.3, 1.0});
  SingleParticle p(r, r, r);
  for (double re : {0.1, 1.0, 10.0, 100.0}) {
    const double cd = p.cd(law, re, 0, 1.0, air);
    const double dallavalle = std::pow(0.63 + 4.8 / std::sqrt(re), 2);
    EXPECT_NEAR(cd / dallavalle, 1.0, 1e-12) << re;
    EXPECT_NEAR(cd / reference::clift_sphere_cd(re), 1.0, 0.14) << re;
  }
}

TEST(DiFelice, StokesLimitAtZeroSlip) {
  // Reference: Stokes' law F = 3 pi mu d w times Dallavalle's low-Re factor
  // 4.8^2 / 24 = 0.96: K(0) = 0.96 * 3 pi mu d_v exactly (eps = 1); tolerance
  // 1e-12. K must be finite at zero slip (implicit coupling needs it).
  LawPlugin<di_felice::Law> law({}, {0.3, 1.0});
  SingleParticle p(r, r, r);
  const double k0 = p.k(law, 0.0, 0, 1.0, air);
  EXPECT_NEAR(k0 / (0.96 * 3 * pi * air.viscosity * 2 * r), 1.0, 1e-12);
}

TEST(DiFelice, PorosityEntersAsEpsToTheTwoMinusChi) {
  // Reference: the seed's force F = 1/8 C_D rho pi d^2 eps^2 w^2 eps^-chi written
  // out here at eps = 0.5 and Re = 10^1.5 (chi = 3.05); tolerance 1e-12.
  LawPlugin<di_felice::Law> law({}, {0.3, 1.0});
  SingleParticle p(r, r, r);
  const double eps = 0.5, re = std::pow(10.0, 1.5);
  const double w = p.slip_for(re, eps, air);
  const double cd = std::pow(0.63 + 4.8 / std::sqrt(re), 2), d = 2 * r;
  const double force = 0.125 * cd * air.density * pi * d * d * eps * eps * w * w * std::pow(eps, -3.05);
  EXPECT_NEAR(p.k(law, w, 0, eps, air) * w / force, 1.0, 1e-12);
}

TEST(DiFelice, ClampsAndCountsPorosity) {
  // Reference: below min_porosity the law uses min_porosity; each clamp counts.
  LawPlugin<di_felice::Law> law({}, {0.3, 1.0});
  SingleParticle p(r, r, r);
  const double w = 0.7;
  DragTally tally;
  const double k_at_min = p.k(law, w, 0, 0.3, air, {}, &tally);
  EXPECT_EQ(tally.porosity_clamps, 0u);
  EXPECT_DOUBLE_EQ(p.k(law, w, 0, 0.05, air, {}, &tally), k_at_min);
  EXPECT_EQ(tally.porosity_clamps, 1u);
  EXPECT_DOUBLE_EQ(tally.min_porosity_seen, 0.05);
  // A probe without a tally counts nowhere (the law keeps no counts of its own).
  p.k(law, w, 0, 0.05, air);
  EXPECT_EQ(tally.porosity_clamps, 1u);
}

TEST(DiFelice, RefusesNonFiniteInput) {
  LawPlugin<di_felice::Law> law({}, {0.3, 1.0});
  SingleParticle p(r, r, r);
  EXPECT_THROW(p.k(law, 1.0, 0, std::nan(""), air), RunError);
  EXPECT_THROW(p.k(law, INFINITY, 0, 0.5, air), RunError);
  EXPECT_THROW(p.k(law, 1.0, 0, 0.5, GasProperties{1.2, 0.0}), RunError);
}

}  // namespace
