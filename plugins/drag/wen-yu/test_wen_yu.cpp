// wen-yu: sphere C_D against Schiller-Naumann and the standard curve, and the
// porosity dependence against the two-fluid beta form written out.
#include <gtest/gtest.h>

#include <cmath>

#include "drag_common/single_particle.hpp"
#include "drag_common/standard_curve.hpp"
#include "wen_yu_cd.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::drag;
const GasProperties air{1.2, 1.8e-5};
constexpr double r = 0.5e-3;

TEST(WenYu, SphereDragAtUnitPorosity) {
  // Reference: Schiller-Naumann 24/Re (1 + 0.15 Re^0.687) below Re = 1000 and
  // 0.44 above (the law); tolerance 1e-12. Standard curve (Clift et al. 1978):
  // measured within 8.6% for 0.1 <= Re <= 1e4; tolerance 9%.
  LawPlugin<wen_yu::Law> law({}, {0.3, 1.0});
  SingleParticle p(r, r, r);
  for (double re : {0.1, 1.0, 10.0, 100.0, 999.0, 1e4}) {
    const double cd = p.cd(law, re, 0, 1.0, air);
    const double sn = re < 1000 ? 24 / re * (1 + 0.15 * std::pow(re, 0.687)) : 0.44;
    EXPECT_NEAR(cd / sn, 1.0, 1e-12) << re;
    EXPECT_NEAR(cd / reference::clift_sphere_cd(re), 1.0, 0.09) << re;
  }
}

TEST(WenYu, PorosityDependenceIsTheTwoFluidBeta) {
  // Reference: beta = 3/4 C_D eps (1-eps) rho |w| / d eps^-2.65 (Wen & Yu 1966
  // as used by Gidaspow 1994) and K = V_p beta / (1 - eps), written out here
  // with C_D at Re = rho d eps |w| / mu; tolerance 1e-12.
  LawPlugin<wen_yu::Law> law({}, {0.3, 1.0});
  SingleParticle p(r, r, r);
  const double d = 2 * r, vp = pi * d * d * d / 6;
  for (double eps : {0.85, 0.95}) {
    const double w = 0.8;
    const double re = air.density * d * eps * w / air.viscosity;
    const double cd = 24 / re * (1 + 0.15 * std::pow(re, 0.687));
    const double beta = 0.75 * cd * eps * (1 - eps) * air.density * w / d * std::pow(eps, -2.65);
    EXPECT_NEAR(p.k(law, w, 0, eps, air) / (vp * beta / (1 - eps)), 1.0, 1e-12) << eps;
  }
}

}  // namespace
