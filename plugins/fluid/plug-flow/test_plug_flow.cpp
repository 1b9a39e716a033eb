// plug-flow on hand-made columns (no particles: porosity and drag set here).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "../common/fluid_test_support.hpp"
#include "ovoid_testing.hpp"
#include "plug_flow_solver.hpp"

namespace {
using namespace ovoid;
using namespace ovoid::fluid::test;
using ovoid::fluid::PlugFlow;

constexpr double d_v = 3.7e-3, phi = 0.764;  // seed Table 2 plastic particles
constexpr double H = 0.13;                   // bed height, m

double drop(const FluidSolver& s, const CellStore& c, const char* name = "pressure_drop") {
  Figures f;
  s.monitors(c, f);
  return f.find(name)->value;
}

// Reference: Ergun (1952) -dp/dz times H. The solver sees only beta (converted
// with beta = eps^2 (-dp/dz)/U), so a wrong porosity factor on grad p or a
// wrong u = U/eps shows as a deviation of (1 - eps) or more. Tolerance 0.5 %.
TEST(FluidPlugFlow, FixedBedPressureDropMatchesErgun) {
  const double eps = 0.4;
  for (double U : {0.1, 0.5, 1.0, 1.6}) {
    auto s = make_solver<PlugFlow>({{"superficial_velocity", std::to_string(U)}});
    CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.12, 0.033, H});
    for (std::size_t k = 0; k < c.size(); ++k) {
      c.porosity[k] = eps;
      c.drag_beta[k] = ergun_beta(U, eps, d_v, phi);
    }
    s->initialise(fluid_context(), c);
    s->advance(fluid_context(), c, 1e-3);
    const double expected = ergun_gradient(U, eps, d_v, phi) * H;
    EXPECT_NEAR(drop(*s, c), expected, 5e-3 * expected) << "U = " << U;
    EXPECT_NEAR(c.gas_velocity[3].z, U / eps, 1e-12);
  }
}

// Reference: hydrostatics. Empty gas at rest: p = rho g (H - z) at the cell
// centres (1e-9 relative) and no frictional pressure drop.
TEST(FluidPlugFlow, GasWeightIsInPressureButNotInPressureDrop) {
  auto s = make_solver<PlugFlow>({{"cells_z", "10"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.1, 0.1, 1.0});
  s->initialise(fluid_context(), c);
  s->advance(fluid_context(), c, 1e-3);
  for (int k = 0; k < 10; ++k)
    EXPECT_NEAR(c.pressure[c.index(0, 0, k)], rho_air * g * (1.0 - c.centre(0, 0, k).z), 1e-9);
  EXPECT_NEAR(drop(*s, c), 0.0, 1e-9);
}

// Reference: Ergun per layer. Two porosities (0.36 below, 0.48 above): the
// pressure is piecewise linear and each slope (between cell centres of the
// same layer) is Ergun's -dp/dz plus the gas weight rho g, to 1e-9 relative.
TEST(FluidPlugFlow, LayeredBedHasPiecewiseLinearPressure) {
  const double U = 0.8, eps_low = 0.36, eps_high = 0.48, dz = H / 30;
  auto s = make_solver<PlugFlow>({{"superficial_velocity", "0.8"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.12, 0.033, H});
  for (int k = 0; k < 30; ++k) {
    const double eps = k < 15 ? eps_low : eps_high;
    c.porosity[c.index(0, 0, k)] = eps;
    c.drag_beta[c.index(0, 0, k)] = ergun_beta(U, eps, d_v, phi);
  }
  s->initialise(fluid_context(), c);
  s->advance(fluid_context(), c, 1e-3);
  for (int k = 0; k + 1 < 30; ++k) {
    if (k == 14) continue;  // the two centres straddle the interface
    const double eps = k < 15 ? eps_low : eps_high;
    const double slope = (c.pressure[c.index(0, 0, k)] - c.pressure[c.index(0, 0, k + 1)]) / dz;
    const double expected = ergun_gradient(U, eps, d_v, phi) + rho_air * g;
    EXPECT_NEAR(slope, expected, 1e-9 * expected) << "k = " << k;
  }
  const double total = (ergun_gradient(U, eps_low, d_v, phi) + ergun_gradient(U, eps_high, d_v, phi)) * H / 2;
  EXPECT_NEAR(drop(*s, c), total, 1e-9 * total);
}

// Reference: the moving-bed momentum balance eps dp/dz = -beta (u - v) with the
// solid source S = beta v: particles rising at the gas speed feel no drag, so
// only the gas weight remains (pressure drop 0 to 1e-9 Pa).
TEST(FluidPlugFlow, SolidMomentumSourceCancelsDragOfCoMovingParticles) {
  const double U = 0.5, eps = 0.5, beta = 2000;
  auto s = make_solver<PlugFlow>({{"superficial_velocity", "0.5"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.1, 0.1, H});
  for (std::size_t k = 0; k < c.size(); ++k) {
    c.porosity[k] = eps;
    c.drag_beta[k] = beta;
    c.drag_solid_momentum[k] = {0, 0, beta * U / eps};
  }
  s->initialise(fluid_context(), c);
  s->advance(fluid_context(), c, 1e-3);
  EXPECT_NEAR(drop(*s, c), 0.0, 1e-9);
}

// Reference: continuity across a porosity front z_f = z0 + c t moving up
// with dense bed (0.4) below and loose bed (0.7) above: the outlet flux is
// U + c (eps_above - eps_below) (jump condition [eps (u - c)] = 0), and the
// discrete balance holds to round-off every step.
TEST(FluidPlugFlow, MovingPorosityFrontConservesGasVolume) {
  const double U = 0.3, speed = 0.05, eps_below = 0.4, eps_above = 0.7, dt = 1e-3;
  auto s = make_solver<PlugFlow>({{"superficial_velocity", "0.3"}, {"cells_z", "40"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.1, 0.1, 0.4});
  const double dz = c.spacing.z;
  auto set_front = [&](double zf) {
    for (int k = 0; k < 40; ++k) {
      const double z0 = k * dz, below = std::clamp((zf - z0) / dz, 0.0, 1.0);
      c.porosity[c.index(0, 0, k)] = below * eps_below + (1 - below) * eps_above;
    }
  };
  set_front(0.1);
  s->initialise(fluid_context(), c);
  for (int n = 1; n <= 200; ++n) {
    set_front(0.1 + speed * n * dt);
    s->advance(fluid_context((n - 1) * dt), c, dt);
    EXPECT_LT(drop(*s, c, "mass_balance_error"), 1e-12);
    EXPECT_NEAR(drop(*s, c, "outlet_superficial_velocity"), U + speed * (eps_above - eps_below),
                1e-9);
  }
}

// Reference: unsteady gas momentum rho d(eps u)/dt = -eps dp/dz for empty gas
// without gravity under a ramp U = t (m/s per s): the pressure drop is rho H.
TEST(FluidPlugFlow, InletRampAddsGasAcceleration) {
  auto s = make_solver<PlugFlow>({{"superficial_velocity", "0:0, 1:1"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.1, 0.1, 2.0});
  s->initialise(fluid_context(0.25, rho_air, mu_air, 0), c);  // the run starts mid-ramp
  s->advance(fluid_context(0.25, rho_air, mu_air, 0), c, 0.01);
  EXPECT_NEAR(drop(*s, c), rho_air * 2.0, 1e-9);
  EXPECT_NEAR(drop(*s, c, "superficial_velocity"), 0.26, 1e-12);
}

// The registered plugin is the same model: loaded by name, it reproduces the
// Ergun drop of a uniform bed (0.5 %).
TEST(FluidPlugFlow, LoadsByNameAndMatchesErgun) {
  const double U = 0.7, eps = 0.38;
  auto s = ovoid::testing::make_plugin<FluidSolver>(
      "fluid", "plug-flow", {{"superficial_velocity", "0.7"}, {"cells_z", "12"}}, plugin_context());
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->grid().nz, 12);
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.12, 0.033, H});
  for (std::size_t k = 0; k < c.size(); ++k) {
    c.porosity[k] = eps;
    c.drag_beta[k] = ergun_beta(U, eps, d_v, phi);
  }
  s->initialise(fluid_context(), c);
  s->advance(fluid_context(), c, 1e-3);
  const double expected = ergun_gradient(U, eps, d_v, phi) * H;
  EXPECT_NEAR(drop(*s, c), expected, 5e-3 * expected);
}

// Reference: Ergun, as above. The kernel may call initialise() before its
// first couple phase (porosity still 1 everywhere); the first step must take
// the bed as given, not as a porosity change that expels 60 % of the bed
// volume within one step (the outlet flux would be 32 m/s instead of U).
TEST(FluidPlugFlow, PorosityFilledAfterInitialiseIsNotAPorosityChange) {
  const double U = 0.5, eps = 0.4, dt = 1.85e-3;
  auto s = make_solver<PlugFlow>({{"superficial_velocity", "0.5"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.12, 0.033, H});
  s->initialise(fluid_context(), c);
  for (std::size_t k = 0; k < c.size(); ++k) {
    c.porosity[k] = eps;
    c.drag_beta[k] = ergun_beta(U, eps, d_v, phi);
  }
  s->advance(fluid_context(), c, dt);
  EXPECT_NEAR(drop(*s, c, "outlet_superficial_velocity"), U, 1e-12);
  const double expected = ergun_gradient(U, eps, d_v, phi) * H;
  EXPECT_NEAR(drop(*s, c), expected, 5e-3 * expected);
}

// Checkpoint state: a restored solver continues exactly like the running one
// (reference: the uninterrupted run; exact equality) through a moving front.
TEST(FluidPlugFlow, RestoredStateContinuesBitForBit) {
  const double dt = 1e-3;
  auto front = [](CellStore& c, double zf) {
    for (int k = 0; k < c.nz; ++k)
      c.porosity[c.index(0, 0, k)] = std::clamp((zf - k * c.spacing.z) / c.spacing.z, 0.0, 1.0) * 0.4 +
                                     (1 - std::clamp((zf - k * c.spacing.z) / c.spacing.z, 0.0, 1.0)) * 0.7;
  };
  auto a = make_solver<PlugFlow>({{"superficial_velocity", "0:0.2, 1:0.6"}});
  CellStore ca = make_cells(a->grid(), {0, 0, 0}, {0.1, 0.1, H});
  front(ca, 0.03);
  a->initialise(fluid_context(), ca);
  for (int n = 0; n < 5; ++n) {
    front(ca, 0.03 + 0.05 * (n + 1) * dt);
    a->advance(fluid_context(n * dt), ca, dt);
  }
  std::stringstream saved;
  a->save_state(saved);
  auto b = make_solver<PlugFlow>({{"superficial_velocity", "0:0.2, 1:0.6"}});
  CellStore cb = make_cells(b->grid(), {0, 0, 0}, {0.1, 0.1, H});
  b->initialise(fluid_context(5 * dt), cb);
  cb = ca;
  b->load_state(saved);
  for (int n = 5; n < 10; ++n) {
    front(ca, 0.03 + 0.05 * (n + 1) * dt);
    front(cb, 0.03 + 0.05 * (n + 1) * dt);
    a->advance(fluid_context(n * dt), ca, dt);
    b->advance(fluid_context(n * dt), cb, dt);
  }
  for (std::size_t k = 0; k < ca.size(); ++k) {
    EXPECT_EQ(ca.pressure[k], cb.pressure[k]);
    EXPECT_EQ(ca.gas_velocity[k].z, cb.gas_velocity[k].z);
  }
}

TEST(FluidPlugFlow, RejectsBadParameters) {
  EXPECT_THROW(make_solver<PlugFlow>({{"cells_z", "0"}}), std::invalid_argument);
  EXPECT_THROW(make_solver<PlugFlow>({{"superficial_velocity", "1:0.5, 1:0.7"}}),
               std::invalid_argument);
  EXPECT_THROW(make_solver<PlugFlow>({{"superficial_velocity", "fast"}}), std::invalid_argument);
  EXPECT_THROW(make_solver<PlugFlow>({}, plugin_context(1.2, -1e-5)), std::invalid_argument);
  try {
    make_solver<PlugFlow>({{"superficial_velocity", "0:0.2, 2:0.5, 1:0.6"}});
    FAIL() << "a decreasing schedule must be refused";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("superficial_velocity"), std::string::npos) << e.what();
  }
}

}  // namespace
