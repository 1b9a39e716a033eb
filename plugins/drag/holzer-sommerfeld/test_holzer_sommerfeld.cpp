// holzer-sommerfeld: sphere limit, the standard curve, and the orientation
// dependence of an oblate disc against the 2008 formula evaluated here with
// closed-form areas (independent of ovoid::shape's Carlson integrals).
#include <gtest/gtest.h>

#include <cmath>

#include "drag_common/single_particle.hpp"
#include "drag_common/standard_curve.hpp"
#include "holzer_sommerfeld_cd.hpp"
#include "ovoid_testing.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::drag;
const GasProperties air{1.2, 1.8e-5};

// Hoelzer & Sommerfeld (2008) Eq. as printed in the paper.
double hs_paper_cd(double re, double phi, double perp, double par) {
  return 8 / (re * std::sqrt(par)) + 16 / (re * std::sqrt(phi)) + 3 / (std::sqrt(re) * std::pow(phi, 0.75)) +
         0.42 * std::pow(10.0, 0.4 * std::pow(-std::log10(phi), 0.2)) / perp;
}

// Oblate spheroid, polar semi-axis a along x', equatorial q = b = c.
struct Disc {
  double a = 0.25e-3, q = 1e-3;
  double dv() const { return 2 * std::cbrt(a * q * q); }
  double area() const {
    const double e = std::sqrt(1 - a * a / (q * q));
    return 2 * pi * q * q * (1 + (1 - e * e) / e * std::atanh(e));
  }
  double section() const { return 0.25 * pi * dv() * dv(); }
  double phi() const { return pi * dv() * dv() / area(); }
  // Broadside (slip along x'): shadow pi q^2; every side view pi a q.
  double cd_broadside(double re) const {
    return hs_paper_cd(re, phi(), section() / (pi * q * q), section() / (0.5 * area() - pi * a * q));
  }
  // Edge-on (slip along y'): shadow pi a q; side views in the x'-z' plane
  // average 2 q q E(k), k^2 = 1 - a^2/q^2 (complete elliptic integral).
  double cd_edge_on(double re) const {
    const double side = 2 * q * q * std::comp_ellint_2(std::sqrt(1 - a * a / (q * q)));
    return hs_paper_cd(re, phi(), section() / (pi * a * q), section() / (0.5 * area() - side));
  }
};

TEST(HolzerSommerfeld, SphereLimitAndStandardCurve) {
  // Reference 1: the formula at phi = phi_perp = phi_par = 1, 24/Re + 3/sqrt(Re)
  // + 0.42; tolerance 1e-12. Reference 2: Clift, Grace & Weber (1978) standard
  // curve; measured deviation +2.3% (Re 0.1), +1.0% (1), -11.5% (10), -11.7%
  // (100), +14.4% (1e3), +11.6% (1e4), the size of the 14.1% mean deviation
  // the authors state for their whole data set; tolerance 15%.
  const double r = 0.5 * 8.634e-3;  // seed Table 3, case 3
  LawPlugin<holzer_sommerfeld::Law> law({}, {0.3, 1.0});
  SingleParticle p(r, r, r);
  for (double re : {0.1, 1.0, 10.0, 100.0, 1e3, 1e4}) {
    const double cd = p.cd(law, re, 0.3, 1.0, air);
    EXPECT_NEAR(cd / (24 / re + 3 / std::sqrt(re) + 0.42), 1.0, 1e-12) << re;
    EXPECT_NEAR(cd / reference::clift_sphere_cd(re), 1.0, 0.15) << re;
  }
}

TEST(HolzerSommerfeld, OblateDiscBroadsideVersusEdgeOn) {
  // Reference: Disc above (aspect ratio 4) with the paper's formula; tolerance
  // 1e-10 on each C_D. Broadside and edge-on must differ: measured ratio 1.14
  // (Re 0.5), 1.41 (10), 3.31 (1000, where the 1/phi_perp Newton term dominates).
  LawPlugin<holzer_sommerfeld::Law> law({}, {0.3, 1.0});
  const Disc disc;
  SingleParticle p(disc.a, disc.q, disc.q);
  for (double re : {0.5, 10.0, 1000.0}) {
    const double broad = p.cd(law, re, 0, 1.0, air), edge = p.cd(law, re, pi / 2, 1.0, air);
    EXPECT_NEAR(broad / disc.cd_broadside(re), 1.0, 1e-10) << re;
    EXPECT_NEAR(edge / disc.cd_edge_on(re), 1.0, 1e-10) << re;
    EXPECT_NEAR((broad / edge) / (disc.cd_broadside(re) / disc.cd_edge_on(re)), 1.0, 1e-10);
  }
  EXPECT_GT(p.cd(law, 1000, 0, 1.0, air) / p.cd(law, 1000, pi / 2, 1.0, air), 3.0);
}

TEST(HolzerSommerfeld, SeedSecondTermUsesCrosswiseSphericity) {
  // Reference: the seed's Table 1 prints 16/(Re sqrt(phi_perp)) where the paper
  // has 16/(Re sqrt(phi)); the two C_D differ by exactly 16/Re (phi_perp^-1/2 -
  // phi^-1/2). Broadside disc, Re = 1; tolerance 1e-10 relative.
  holzer_sommerfeld::Law seed_law;
  seed_law.second = holzer_sommerfeld::SecondTerm::seed;
  LawPlugin<holzer_sommerfeld::Law> paper({}, {0.3, 1.0}), seed(seed_law, {0.3, 1.0});
  const Disc disc;
  SingleParticle p(disc.a, disc.q, disc.q);
  const double perp = disc.section() / (pi * disc.q * disc.q);
  const double expected = 16 * (1 / std::sqrt(perp) - 1 / std::sqrt(disc.phi()));
  const double diff = p.cd(seed, 1.0, 0, 1.0, air) - p.cd(paper, 1.0, 0, 1.0, air);
  EXPECT_NEAR(diff / expected, 1.0, 1e-10);
}

TEST(HolzerSommerfeld, FiniteAtZeroSlip) {
  // K at zero slip is the Re -> 0 limit (pi/8)(8/sqrt(phi_par) + 16/sqrt(phi)) mu d_v,
  // with the body x' axis as the direction (broadside for the disc); tolerance 1e-10.
  LawPlugin<holzer_sommerfeld::Law> law({}, {0.3, 1.0});
  const Disc disc;
  SingleParticle p(disc.a, disc.q, disc.q);
  const double par = disc.section() / (0.5 * disc.area() - pi * disc.a * disc.q);
  const double cd_re0 = 8 / std::sqrt(par) + 16 / std::sqrt(disc.phi());
  EXPECT_NEAR(p.k(law, 0.0, 0, 1.0, air) / (0.125 * pi * cd_re0 * air.viscosity * disc.dv()), 1.0, 1e-10);
}

TEST(HolzerSommerfeld, LoadsByNameWithItsParameters) {
  // The built plugin, loaded by name like a run file does, gives the same C_D
  // as the law compiled into this test (seed second term, edge-on disc, Re = 1);
  // tolerance 1e-14.
  auto plugin = ovoid::testing::make_plugin<DragLaw>("drag", "holzer-sommerfeld", {{"second_term", "seed"}});
  ASSERT_NE(plugin, nullptr);
  holzer_sommerfeld::Law seed_law;
  seed_law.second = holzer_sommerfeld::SecondTerm::seed;
  LawPlugin<holzer_sommerfeld::Law> local(seed_law, {0.3, 1.0});
  const Disc disc;
  SingleParticle p(disc.a, disc.q, disc.q);
  EXPECT_NEAR(p.cd(*plugin, 1.0, pi / 2, 1.0, air) / p.cd(local, 1.0, pi / 2, 1.0, air), 1.0, 1e-14);
}

}  // namespace
