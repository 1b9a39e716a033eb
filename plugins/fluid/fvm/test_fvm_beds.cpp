// fvm on hand-made fixed beds (no particles: porosity and drag set here, S = 0).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "../common/fluid_test_support.hpp"
#include "fvm_solver.hpp"
#include "ovoid_testing.hpp"

namespace {
using namespace ovoid;
using namespace ovoid::fluid::test;
using ovoid::fluid::FvmSolver;

constexpr double d_v = 3.7e-3, phi = 0.764;  // seed Table 2 plastic particles
const Vec3 box_lo{0, 0, 0}, box_hi{0.12, 0.033, 0.13};  // seed Table 2 slot, m

double figure(const FluidSolver& s, const CellStore& c, const char* name) {
  Figures f;
  s.monitors(c, f);
  return f.find(name)->value;
}

void run(FluidSolver& s, CellStore& c, int steps, double dt) {
  s.initialise(fluid_context(), c);
  for (int n = 0; n < steps; ++n) s.advance(fluid_context(n * dt), c, dt);
}

// Reference: Ergun (1952) -dp/dz times H, the solver seeing only beta =
// eps^2 (-dp/dz)/U (see fluid_test_support.hpp). Tolerance 0.5 %: a missing
// porosity on grad p (factor 1/eps = 2.5) or on u (factor eps) fails it.
void expect_ergun_bed(const std::string& cells, double U, const std::string& model,
                      const std::string& pressure_solver = "") {  // "": the plugin's default
  const double eps = 0.4;
  std::map<std::string, std::string> values{{"cells", cells}, {"superficial_velocity", std::to_string(U)},
                                            {"viscosity_model", model}};
  if (!pressure_solver.empty()) values["pressure_solver"] = pressure_solver;
  auto s = make_solver<FvmSolver>(values);
  CellStore c = make_cells(s->grid(), box_lo, box_hi);
  for (std::size_t P = 0; P < c.size(); ++P) {
    c.porosity[P] = eps;
    c.drag_beta[P] = ergun_beta(U, eps, d_v, phi);
  }
  run(*s, c, 20, 1e-3);
  const double expected = ergun_gradient(U, eps, d_v, phi) * box_hi.z;
  EXPECT_NEAR(figure(*s, c, "pressure_drop"), expected, 5e-3 * expected)
      << cells << ", U = " << U << ", " << model;
  ::testing::Test::RecordProperty("error_" + cells + "_U" + std::to_string(U),
                                  std::to_string(figure(*s, c, "pressure_drop") / expected - 1));
  EXPECT_LT(figure(*s, c, "mass_balance_error"), 1e-5);
  const std::size_t mid = c.index(c.nx / 2, c.ny / 2, c.nz / 2);
  EXPECT_NEAR(c.gas_velocity[mid].z, U / eps, 5e-3 * U / eps);
}

TEST(FluidFvm, FixedBedPressureDropMatchesErgunInTheSlot) {
  for (double U : {0.2, 0.6, 1.2}) expect_ergun_bed("10,1,30", U, "laminar");
}
TEST(FluidFvm, FixedBedPressureDropMatchesErgunIn3D) {
  for (double U : {0.2, 1.2}) expect_ergun_bed("6,4,20", U, "laminar");
}
// Eigen's solvers (auto: direct up to 20000 cells, CG above) give the same bed.
TEST(FluidFvm, FixedBedPressureDropMatchesErgunWithConjugateGradients) {
  expect_ergun_bed("6,4,20", 0.6, "laminar", "cg");
}
TEST(FluidFvm, FixedBedPressureDropMatchesErgunWithTheDirectSolver) {
  expect_ergun_bed("6,4,20", 0.6, "laminar", "direct");
}
TEST(FluidFvm, FixedBedPressureDropMatchesErgunWithKEpsilon) {
  expect_ergun_bed("10,1,30", 0.6, "k-epsilon");
}

// The registered plugin is the same model: loaded by name with the seed's
// defaults (k-epsilon, 10 x 1 x 30), it reproduces Ergun (0.5 %).
TEST(FluidFvm, LoadsByNameAndMatchesErgun) {
  const double U = 0.9, eps = 0.4;
  auto s = ovoid::testing::make_plugin<FluidSolver>("fluid", "fvm", {{"superficial_velocity", "0.9"}},
                                                    plugin_context());
  ASSERT_NE(s, nullptr);
  EXPECT_EQ(s->grid().nx, 10);
  EXPECT_EQ(s->grid().ny, 1);
  EXPECT_EQ(s->grid().nz, 30);
  CellStore c = make_cells(s->grid(), box_lo, box_hi);
  for (std::size_t P = 0; P < c.size(); ++P) {
    c.porosity[P] = eps;
    c.drag_beta[P] = ergun_beta(U, eps, d_v, phi);
  }
  run(*s, c, 10, 1e-3);
  const double expected = ergun_gradient(U, eps, d_v, phi) * box_hi.z;
  EXPECT_NEAR(figure(*s, c, "pressure_drop"), expected, 5e-3 * expected);
}

// Reference: Ergun. initialise() may come before the kernel's first couple
// phase (porosity 1 everywhere): the first step must take the bed as given,
// not expel 60 % of its volume through the outlet within one step.
TEST(FluidFvm, PorosityFilledAfterInitialiseIsNotAPorosityChange) {
  const double U = 0.5, eps = 0.4;
  auto s = make_solver<FvmSolver>({{"cells", "10,1,30"}, {"superficial_velocity", "0.5"}});
  CellStore c = make_cells(s->grid(), box_lo, box_hi);
  s->initialise(fluid_context(), c);
  for (std::size_t P = 0; P < c.size(); ++P) {
    c.porosity[P] = eps;
    c.drag_beta[P] = ergun_beta(U, eps, d_v, phi);
  }
  s->advance(fluid_context(), c, 1.85e-3);
  EXPECT_NEAR(figure(*s, c, "outlet_superficial_velocity"), U, 1e-3 * U);
  const double expected = ergun_gradient(U, eps, d_v, phi) * box_hi.z;
  EXPECT_NEAR(figure(*s, c, "pressure_drop"), expected, 5e-3 * expected);
}

// Reference: Ergun per layer, as for plug-flow: porosity 0.36 below z = H/2
// and 0.48 above; slopes between cell centres of one layer equal Ergun's
// -dp/dz plus the gas weight rho g (0.5 %). Within one cell of the interface
// the gas also accelerates (rho eps u du/dz, absent from plug flow), so those
// slopes are left out; the total drop still matches the two layers (0.5 %).
TEST(FluidFvm, LayeredBedHasPiecewiseLinearPressure) {
  const double U = 0.8, eps_low = 0.36, eps_high = 0.48;
  auto s = make_solver<FvmSolver>({{"cells", "10,1,30"}, {"superficial_velocity", "0.8"},
                                   {"viscosity_model", "laminar"}});
  CellStore c = make_cells(s->grid(), box_lo, box_hi);
  for (int k = 0; k < 30; ++k)
    for (int i = 0; i < 10; ++i) {
      const double eps = k < 15 ? eps_low : eps_high;
      c.porosity[c.index(i, 0, k)] = eps;
      c.drag_beta[c.index(i, 0, k)] = ergun_beta(U, eps, d_v, phi);
    }
  run(*s, c, 20, 1e-3);
  const double dz = c.spacing.z;
  for (int k = 0; k + 1 < 30; ++k) {
    if (k >= 13 && k <= 16) continue;  // within one cell of the interface
    const double eps = k < 15 ? eps_low : eps_high;
    const double expected = ergun_gradient(U, eps, d_v, phi) + rho_air * g;
    const double slope = (c.pressure[c.index(5, 0, k)] - c.pressure[c.index(5, 0, k + 1)]) / dz;
    EXPECT_NEAR(slope, expected, 5e-3 * expected) << "k = " << k;
    EXPECT_NEAR(-c.pressure_gradient[c.index(5, 0, k)].z, expected, 5e-3 * expected) << "k = " << k;
  }
  const double total = (ergun_gradient(U, eps_low, d_v, phi) + ergun_gradient(U, eps_high, d_v, phi)) *
                       box_hi.z / 2;
  EXPECT_NEAR(figure(*s, c, "pressure_drop"), total, 5e-3 * total);
}

// Reference: Newton's third law between gas and particles, i.e. the global
// momentum balance of a steady fixed bed without gravity: the force the gas
// puts on the particles, summed as the kernel does (sum over cells of
// (beta u - S - (1 - eps) dp/dz) dV from the solver's cell fields), equals the
// pressure drop times the inlet area, less the gas's net momentum outflow
// and wall shear (both below 0.1 % here). Porosity varies cell by cell in
// 0.35-0.65 as in a packed bed with cells of the particle size. Tolerance
// 0.5 %; the face drag beta_f = eps_f mean(beta/eps) makes it hold.
TEST(FluidFvm, DragOnGasEqualsDragOnParticles) {
  const double U = 0.6;
  auto s = make_solver<FvmSolver>({{"cells", "10,1,30"}, {"superficial_velocity", "0.6"},
                                   {"viscosity_model", "laminar"}});
  CellStore c = make_cells(s->grid(), box_lo, box_hi);
  unsigned seed = 12345;
  for (std::size_t P = 0; P < c.size(); ++P) {
    seed = seed * 1103515245u + 12345u;  // a fixed pseudo-random bed
    c.porosity[P] = 0.35 + 0.3 * ((seed >> 8) % 1000) / 999.0;
    c.drag_beta[P] = ergun_beta(U, c.porosity[P], d_v, phi);
  }
  const FluidContext ctx = fluid_context(0, rho_air, mu_air, 0.0);
  s->initialise(ctx, c);
  for (int n = 0; n < 30; ++n) s->advance(ctx, c, 1e-3);
  double particle_force = 0;
  for (std::size_t P = 0; P < c.size(); ++P)
    particle_force += (c.drag_beta[P] * c.gas_velocity[P].z - (1 - c.porosity[P]) * c.pressure_gradient[P].z) *
                      c.cell_volume;
  const double inlet_force = figure(*s, c, "pressure_drop") * box_hi.x * box_hi.y;
  EXPECT_NEAR(particle_force, inlet_force, 5e-3 * inlet_force);
  ::testing::Test::RecordProperty("action_reaction_error", std::to_string(particle_force / inlet_force - 1));
}

}  // namespace
