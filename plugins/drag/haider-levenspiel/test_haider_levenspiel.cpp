// haider-levenspiel: coefficients at phi = 1 against the authors' own sphere
// fit, the standard curve, and the shape-independent Stokes limit.
#include <gtest/gtest.h>

#include <cmath>

#include "drag_common/single_particle.hpp"
#include "drag_common/standard_curve.hpp"
#include "haider_levenspiel_cd.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::drag;
const GasProperties air{1.2, 1.8e-5};

TEST(HaiderLevenspiel, SphereLimitMatchesTheAuthorsSphereFit) {
  // Reference: Haider & Levenspiel (1989) Eq. for spheres,
  // C_D = 24/Re (1 + 0.1806 Re^0.6459) + 0.4251 / (1 + 6880.95/Re). Their
  // general phi-fit at phi = 1 departs from it by at most 6.7% (measured: 0.06%
  // at Re 0.1, 2.1% at 10, 5.0% at 100, 6.7% at 1e3, 4.6% at 1e4); tolerance 7%.
  const double r = 2e-3;
  LawPlugin<haider_levenspiel::Law> law({}, {0.3, 1.0});
  SingleParticle p(r, r, r);
  for (double re : {0.1, 10.0, 100.0, 1e3, 1e4, 1e5}) {
    const double sphere_fit = 24 / re * (1 + 0.1806 * std::pow(re, 0.6459)) + 0.4251 / (1 + 6880.95 / re);
    EXPECT_NEAR(p.cd(law, re, 0, 1.0, air) / sphere_fit, 1.0, 0.07) << re;
    // Standard curve (Clift et al. 1978): within 9% (measured max 8.5% at 1e4).
    EXPECT_NEAR(p.cd(law, re, 0, 1.0, air) / reference::clift_sphere_cd(re), 1.0, 0.09) << re;
  }
}

TEST(HaiderLevenspiel, CoefficientsAtUnitSphericity) {
  // Reference: the coefficient formulas evaluated by hand at phi = 1:
  // A = e^-1.6807, B = 0.6529, C = e^-0.8271, D = e^8.8798; tolerance 1e-12.
  const auto k = haider_levenspiel::coefficients(1.0);
  EXPECT_NEAR(k.A, std::exp(-1.6807), 1e-12);
  EXPECT_NEAR(k.B, 0.6529, 1e-12);
  EXPECT_NEAR(k.C, std::exp(-0.8271), 1e-12);
  EXPECT_NEAR(k.D / std::exp(8.8798), 1.0, 1e-12);
}

TEST(HaiderLevenspiel, StokesLimitIsShapeIndependent) {
  // Reference: Stokes' law K = 3 pi mu d_v; the correlation's Re -> 0 limit is
  // 24/Re for every phi (a known limitation). Plastic particle of seed Table 2
  // (phi = 0.768 exact); tolerance 1e-12.
  LawPlugin<haider_levenspiel::Law> law({}, {0.3, 1.0});
  SingleParticle p(0.841e-3, 2.75e-3, 2.75e-3);
  EXPECT_NEAR(p.k(law, 0.0, 0, 1.0, air) / (3 * pi * air.viscosity * p.type().d_v), 1.0, 1e-12);
  // Away from Stokes flow the flatter particle drags more than a sphere of the same d_v.
  SingleParticle sphere(0.5 * p.type().d_v, 0.5 * p.type().d_v, 0.5 * p.type().d_v);
  EXPECT_GT(p.cd(law, 100, 0, 1.0, air), 1.2 * sphere.cd(law, 100, 0, 1.0, air));
}

}  // namespace
