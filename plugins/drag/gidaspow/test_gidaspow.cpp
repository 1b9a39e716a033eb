// gidaspow: Ergun below the switch, Wen-Yu above, each written out here.
#include <gtest/gtest.h>

#include <cmath>

#include "drag_common/single_particle.hpp"
#include "gidaspow_k.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::drag;
const GasProperties air{1.2, 1.8e-5};
constexpr double r = 0.25e-3, d = 2 * r;
const double vp = pi * d * d * d / 6;

TEST(Gidaspow, ErgunBelowSwitchWenYuAbove) {
  // Reference: Gidaspow (1994) beta for spheres: eps < 0.8: 150 (1-eps)^2 mu /
  // (eps d^2) + 1.75 (1-eps) rho |w| / d; eps >= 0.8: 3/4 C_D eps (1-eps) rho |w|
  // / d eps^-2.65 with Schiller-Naumann C_D; K = V_p beta / (1 - eps).
  // Tolerance 1e-12.
  LawPlugin<gidaspow::Law> law({}, {0.2, 1.0});
  SingleParticle p(r, r, r);
  const double w = 0.6;
  for (double eps : {0.45, 0.79}) {
    const double beta = 150 * (1 - eps) * (1 - eps) * air.viscosity / (eps * d * d) +
                        1.75 * (1 - eps) * air.density * w / d;
    EXPECT_NEAR(p.k(law, w, 0, eps, air) / (vp * beta / (1 - eps)), 1.0, 1e-12) << eps;
  }
  for (double eps : {0.8, 0.9}) {
    const double re = air.density * d * eps * w / air.viscosity;
    const double cd = 24 / re * (1 + 0.15 * std::pow(re, 0.687));
    const double beta = 0.75 * cd * eps * (1 - eps) * air.density * w / d * std::pow(eps, -2.65);
    EXPECT_NEAR(p.k(law, w, 0, eps, air) / (vp * beta / (1 - eps)), 1.0, 1e-12) << eps;
  }
}

TEST(Gidaspow, StepAtTheSwitchIsFiniteAndDocumented) {
  // The model's known discontinuity, K(0.8-) / K(0.8+) for these spheres,
  // measured 1.13 (Re 0.1), 1.03 (5), 1.73 (100), 3.73 (1000); checked within
  // 2% of those figures so docs/drag-laws.md stays true.
  LawPlugin<gidaspow::Law> law({}, {0.2, 1.0});
  SingleParticle p(r, r, r);
  const double res[] = {0.1, 5, 100, 1000}, ratios[] = {1.1253, 1.0251, 1.7325, 3.7325};
  for (int i = 0; i < 4; ++i) {
    const double w = p.slip_for(res[i], 0.8, air);
    const double ratio = p.k(law, w, 0, 0.8 - 1e-12, air) / p.k(law, w, 0, 0.8, air);
    EXPECT_NEAR(ratio / ratios[i], 1.0, 0.02) << res[i];
  }
}

}  // namespace
