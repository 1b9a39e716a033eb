// fvm flow physics without particles: viscous channel flow, mass
// conservation under a moving porosity front, k-epsilon, bad parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include "ovoid/errors.hpp"

#include "../common/fluid_test_support.hpp"
#include "fvm_solver.hpp"

namespace {
using namespace ovoid;
using namespace ovoid::fluid::test;
using ovoid::fluid::FvmSolver;

double figure(const FluidSolver& s, const CellStore& c, const char* name) {
  Figures f;
  s.monitors(c, f);
  return f.find(name)->value;
}

// Vertical channel of width W between walls at x = 0 and x = W, gas only.
struct Channel {
  static constexpr double W = 0.02, H = 0.12;  // m
  std::unique_ptr<FvmSolver> solver;
  CellStore cells;
  Channel(double U, const std::string& model, const std::string& cells_text = "20,1,60") {
    solver = make_solver<FvmSolver>({{"cells", cells_text}, {"superficial_velocity", std::to_string(U)},
                                     {"viscosity_model", model}, {"iterations", "2000"},
                                     {"momentum_sweeps", "4"}});
    cells = make_cells(solver->grid(), {0, 0, 0}, {W, 0.01, H});
  }
  void run(int steps, double dt) {
    solver->initialise(fluid_context(), cells);
    for (int n = 0; n < steps; ++n) solver->advance(fluid_context(n * dt), cells, dt);
  }
  // w on the z-faces of row k, from x = 0 to W.
  std::vector<double> profile(int k) const {
    const auto& g = solver->mac();
    std::vector<double> w;
    for (int i = 0; i < g.n[0]; ++i) w.push_back(solver->faces(2).u[g.face(2, {i, 0, k})]);
    return w;
  }
};

// Reference: plane Poiseuille flow, w(x) = 6 U (x/W)(1 - x/W), centreline
// 1.5 U. Re = rho U W / mu = 13: developed after ~0.05 Re W = 0.7 W; row
// k = 45 sits at 4.5 W. Tolerance 2 % of the centreline speed at every
// point: a viscous term off by a factor 2 changes nothing here (the profile
// shape does not depend on mu), but a wrong wall treatment (no-slip at h
// instead of h/2) or missing cross-diffusion flattens or sharpens it by far
// more; the pressure gradient below checks mu itself.
TEST(FluidFvm, LaminarChannelDevelopsThePoiseuilleParabola) {
  const double U = 0.01;
  Channel ch(U, "laminar");
  ch.run(80, 0.5);
  const std::vector<double> w = ch.profile(45);
  const double dx = Channel::W / w.size();
  double worst = 0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    const double s = (i + 0.5) * dx / Channel::W;
    EXPECT_NEAR(w[i], 6 * U * s * (1 - s), 0.02 * 1.5 * U) << "i = " << i;
    worst = std::max(worst, std::fabs(w[i] - 6 * U * s * (1 - s)) / (1.5 * U));
  }
  RecordProperty("worst_profile_error", std::to_string(worst));
  EXPECT_NEAR(*std::max_element(w.begin(), w.end()), 1.5 * U, 0.02 * 1.5 * U);
  // Developed flow: -dp/dz - rho g = 12 mu U / W^2 (the same reference), 2 %.
  const auto& c = ch.cells;
  const double dpdz = (c.pressure[c.index(10, 0, 44)] - c.pressure[c.index(10, 0, 46)]) / (2 * c.spacing.z);
  const double viscous = 12 * mu_air * U / (Channel::W * Channel::W);
  EXPECT_NEAR(dpdz - rho_air * g, viscous, 0.02 * viscous);
  RecordProperty("pressure_gradient_error", std::to_string((dpdz - rho_air * g) / viscous - 1));
}

// Reference: continuity with a porosity front z_f = 0.02 m + c t rising at
// c = 0.1 m/s, dense (0.4) below, loose (0.7) above, inlet U ramping 0.2 ->
// 0.6 m/s. Every step: the relative continuity residual of the final field
// is below the solver tolerance (1e-5), and the outlet flux equals
// U + c (0.7 - 0.4) (jump condition [eps (u - c)] = 0 across the front),
// to 1e-4 m/s; without d(eps)/dt in the continuity equation the outlet
// would carry U alone, 0.03 m/s off.
TEST(FluidFvm, MovingPorosityFrontKeepsContinuity) {
  const double speed = 0.1, eps_below = 0.4, eps_above = 0.7, dt = 2e-3;
  auto s = make_solver<FvmSolver>({{"cells", "8,1,40"}, {"superficial_velocity", "0:0.2, 0.2:0.6"},
                                   {"viscosity_model", "laminar"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.08, 0.02, 0.2});
  const double dz = c.spacing.z;
  auto set_front = [&](double zf) {
    for (int k = 0; k < 40; ++k)
      for (int i = 0; i < 8; ++i) {
        const double below = std::clamp((zf - k * dz) / dz, 0.0, 1.0);
        const std::size_t P = c.index(i, 0, k);
        c.porosity[P] = below * eps_below + (1 - below) * eps_above;
        c.drag_beta[P] = 3000 * (1 - c.porosity[P]);  // a drag that moves with the front
      }
  };
  set_front(0.02);
  s->initialise(fluid_context(), c);
  for (int n = 1; n <= 100; ++n) {
    set_front(0.02 + speed * n * dt);
    s->advance(fluid_context((n - 1) * dt), c, dt);
    const double U = figure(*s, c, "superficial_velocity");
    EXPECT_LT(figure(*s, c, "mass_balance_error"), 1e-5) << "step " << n;
    EXPECT_NEAR(figure(*s, c, "outlet_superficial_velocity"), U + speed * (eps_above - eps_below), 1e-4)
        << "step " << n;
  }
}

// k-epsilon on the same channel at Re = rho U W / mu = 6700 (turbulent):
// the run stays finite, mu_t exceeds the gas viscosity many times, and the
// developed profile is flatter than the laminar parabola (centreline/mean
// below 1.35 versus 1.5; the turbulent channel's is about 1.15, Pope 2000).
TEST(FluidFvm, KEpsilonChannelIsStableTurbulentAndFlatterThanLaminar) {
  const double U = 5.0;
  auto s = make_solver<FvmSolver>({{"cells", "20,1,80"}, {"superficial_velocity", "5"},
                                   {"viscosity_model", "k-epsilon"}, {"iterations", "500"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.02, 0.01, 0.4});
  s->initialise(fluid_context(), c);
  for (int n = 0; n < 300; ++n) s->advance(fluid_context(n * 2e-3), c, 2e-3);
  const double mu_t_max = figure(*s, c, "turbulent_viscosity_max");
  EXPECT_GT(mu_t_max, 10 * mu_air);
  double w_max = 0, w_mean = 0;
  for (int i = 0; i < 20; ++i) {
    const double w = s->faces(2).u[s->mac().face(2, {i, 0, 70})];
    ASSERT_TRUE(std::isfinite(w));
    w_max = std::max(w_max, w);
    w_mean += w / 20;
  }
  EXPECT_NEAR(w_mean, U, 1e-3 * U);  // continuity
  EXPECT_LT(w_max / w_mean, 1.35);
  EXPECT_GT(w_max / w_mean, 1.0);
  RecordProperty("centreline_over_mean", std::to_string(w_max / w_mean));
  RecordProperty("mu_t_max_over_mu", std::to_string(mu_t_max / mu_air));
}

// A step that cannot converge stops with ovoid::RunError naming the residual
// and the settings to change.
TEST(FluidFvm, UnconvergedStepThrowsRunErrorNamingTheFix) {
  auto s = make_solver<FvmSolver>({{"cells", "10,1,30"}, {"superficial_velocity", "1.0"},
                                   {"iterations", "1"}, {"tolerance", "1e-12"},
                                   {"relaxation_velocity", "0.3"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.12, 0.033, 0.13});
  s->initialise(fluid_context(), c);
  try {
    s->advance(fluid_context(), c, 1e-3);
    FAIL() << "expected ovoid::RunError";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("residual"), std::string::npos) << what;
    EXPECT_NE(what.find("iterations"), std::string::npos) << what;
    EXPECT_NE(what.find("coupling interval"), std::string::npos) << what;
  }
}

TEST(FluidFvm, RejectsBadParameters) {
  using Values = std::map<std::string, std::string>;
  // Through the run-file checks of the declared ranges ...
  EXPECT_THROW(make_solver<FvmSolver>({{"cells", "0,1,30"}}), std::invalid_argument);
  EXPECT_THROW(make_solver<FvmSolver>({{"relaxation_velocity", "1.5"}}), std::invalid_argument);
  // ... and by the constructor itself, which does not rely on them.
  ParamSpecs specs;
  FvmSolver::declare(specs);
  auto direct = [&](const Values& v, const PluginContext& ctx = plugin_context()) {
    return FvmSolver(ParamSet("fluid", specs, v), ctx);
  };
  EXPECT_THROW(direct({{"cells", "10,0,30"}}), std::invalid_argument);
  EXPECT_THROW(direct({{"cells", "10.5,1,30"}}), std::invalid_argument);
  EXPECT_THROW(direct({{"superficial_velocity", "0:0.1, 0:0.2"}}), std::invalid_argument);
  EXPECT_THROW(direct({{"relaxation_pressure", "0"}}), std::invalid_argument);
  EXPECT_THROW(direct({}, plugin_context(1.2, -1.8e-5)), std::invalid_argument);
  // Gas viscosity zero at the start of the run: the solver needs it.
  FvmSolver s = direct({{"cells", "4,1,4"}});
  CellStore c = make_cells(s.grid(), {0, 0, 0}, {0.1, 0.1, 0.1});
  EXPECT_THROW(s.initialise(fluid_context(0, 1.2, 0.0), c), std::invalid_argument);
  try {
    direct({{"cells", "10,1,-3"}});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("cells nz"), std::string::npos) << e.what();
  }
}

// Reference: 1-D steady flow through a smoothly varying porosity
// eps(z) = 0.5 + 0.2 cos(pi z / H), beta = 0, g = 0, Re = 0.07. Continuity
// gives w = U/eps; the momentum equation with tau_zz = 2 mu dw/dz gives
//   -dp/dz = [rho U dw/dz - d/dz(2 eps mu dw/dz)] / eps,
// integrated here by Simpson's rule (4000 intervals). Tolerance 2 %; without
// the (grad u)^T half of the stress the viscous part would halve (the drop
// falls by ~45 %). The cells are 10 m wide so the side walls do not matter.
TEST(FluidFvm, NormalViscousStressOfGasAcceleratingThroughPorosity) {
  const double U = 1e-4, H = 0.01, pi = std::acos(-1.0);
  auto eps = [&](double z) { return 0.5 + 0.2 * std::cos(pi * z / H); };
  auto deps = [&](double z) { return -0.2 * pi / H * std::sin(pi * z / H); };
  auto d2eps = [&](double z) { return -0.2 * pi * pi / (H * H) * std::cos(pi * z / H); };
  auto drop_integrand = [&](double z, double stress_factor) {
    const double e = eps(z), e1 = deps(z), e2 = d2eps(z);
    const double convective = -rho_air * U * U * e1 / (e * e);
    const double viscous = -stress_factor * mu_air * U * (e2 * e - e1 * e1) / (e * e);
    return (convective - viscous) / e;
  };
  auto reference = [&](double stress_factor) {
    const int n = 4000;
    double sum = 0;
    for (int i = 0; i <= n; ++i) {
      const double w = (i == 0 || i == n) ? 1 : (i % 2 ? 4 : 2);
      sum += w * drop_integrand(H * i / n, stress_factor);
    }
    return sum * H / (3 * n);
  };
  auto s = make_solver<FvmSolver>({{"cells", "1,1,80"}, {"superficial_velocity", "1e-4"},
                                   {"viscosity_model", "laminar"}, {"tolerance", "1e-8"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {10.0, 1.0, H});
  for (int k = 0; k < 80; ++k) c.porosity[c.index(0, 0, k)] = eps(c.centre(0, 0, k).z);
  const FluidContext ctx = fluid_context(0, rho_air, mu_air, 0.0);
  s->initialise(ctx, c);
  for (int n = 0; n < 5; ++n) s->advance(ctx, c, 1.0);
  const double expected = reference(2.0);
  EXPECT_NEAR(figure(*s, c, "pressure_drop"), expected, 0.02 * std::fabs(expected));
  EXPECT_GT(std::fabs(figure(*s, c, "pressure_drop") - reference(1.0)), 0.2 * std::fabs(expected));
  RecordProperty("normal_stress_drop_error", std::to_string(figure(*s, c, "pressure_drop") / expected - 1));
}

// Reference: fully developed laminar flow in a square duct of side a (Shah &
// London 1978): centreline u_max / U = 2.0963, -dp/dz = 28.454 mu U / a^2
// (Fanning f Re = 14.227). Validates the viscous terms and no-slip walls in
// y as well as x on the 3-D grid. Re = 13; row k = 34 of 40 is 8.5 a from
// the inlet. Tolerances 2 % (centreline) and 3 % (pressure gradient) for
// 14 x 14 cells across.
TEST(FluidFvm, LaminarSquareDuctMatchesShahLondon) {
  const double U = 0.01, a = 0.02, L = 0.2;
  auto s = make_solver<FvmSolver>({{"cells", "14,14,40"}, {"superficial_velocity", "0.01"},
                                   {"viscosity_model", "laminar"}, {"iterations", "2000"},
                                   {"momentum_sweeps", "4"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {a, a, L});
  s->initialise(fluid_context(), c);
  for (int n = 0; n < 40; ++n) s->advance(fluid_context(n * 0.5), c, 0.5);
  double w_max = 0;
  for (int j = 0; j < 14; ++j)
    for (int i = 0; i < 14; ++i) w_max = std::max(w_max, s->faces(2).u[s->mac().face(2, {i, j, 34})]);
  // The grid has no node on the axis: the four faces nearest to it sit at
  // (a/28, a/28) off centre, where the exact profile (series solution) is 0.9914 of its peak.
  EXPECT_NEAR(w_max, 0.9914 * 2.0963 * U, 0.02 * 2.0963 * U);
  const double dpdz = (c.pressure[c.index(7, 7, 33)] - c.pressure[c.index(7, 7, 35)]) / (2 * c.spacing.z);
  const double viscous = 28.454 * mu_air * U / (a * a);
  EXPECT_NEAR(dpdz - rho_air * g, viscous, 0.03 * viscous);
  RecordProperty("duct_centre_error", std::to_string(w_max / (0.9914 * 2.0963 * U) - 1));
  RecordProperty("duct_gradient_error", std::to_string((dpdz - rho_air * g) / viscous - 1));
}

}  // namespace
