// The pressure-correction equation solved by PETSc's KSP against Eigen's
// sparse Cholesky, its iteration counts, and its run-file keys.
#include <gtest/gtest.h>

#ifdef OVOID_HAVE_PETSC
#include <algorithm>
#include <cmath>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "../common/fluid_common.hpp"
#include "../common/fluid_test_support.hpp"
#include "fvm_solver.hpp"
#include "ovoid_testing.hpp"
#include "ksp_test_support.hpp"
#include "pressure_correction.hpp"

namespace {
using namespace ovoid;
using namespace ovoid::fluid;
using namespace ovoid::fluid::test;
using namespace ovoid::fluid::ksp_test;
using Values = std::map<std::string, std::string>;


// Reference: Eigen's sparse Cholesky of the same equation (exact to round-off),
// and the operator applied face by face. On a 12 x 10 x 16 grid with an
// outlet, KSP (CG with BoomerAMG, and with GAMG) to relative residual 1e-8
// meets it: |A p' - b| / |b| <= 1e-8 by the face-by-face operator, and p'
// within 1e-6 of the Cholesky solution (relative, max norm; measured 5e-10
// and 1.3e-9). A missing outlet term leaves the matrix
// singular-like and the solution off by O(1); a factor 2 on any coefficient
// moves p' by O(1) too.
TEST(FluidFvmKsp, MatchesTheDirectSolveOnA3DGridWithAnOutlet) {
  const Coefficients c = bed_coefficients(12, 10, 16, 7);
  const std::vector<double> b = random_imbalance(c.grid.cells(), 11);
  const Solved direct = solve(c, PressureSolver::direct, {}, b, 1e-8);
  std::vector<double> minus_b(b.size());
  std::transform(b.begin(), b.end(), minus_b.begin(), [](double x) { return -x; });
  std::vector<double> r = apply_faces(c, direct.p);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] -= minus_b[i];
  ASSERT_LT(norm(r) / norm(b), 1e-12) << "the direct solve is the reference";
  double scale = 0;
  for (double x : direct.p) scale = std::max(scale, std::fabs(x));
  for (const char* pc : {"hypre", "gamg"}) {
    const Solved ksp = solve(c, PressureSolver::ksp, {"cg", pc, 1}, b, 1e-8);
    r = apply_faces(c, ksp.p);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] -= minus_b[i];
    EXPECT_LT(norm(r) / norm(b), 1e-8) << pc;
    double worst = 0;
    for (std::size_t i = 0; i < b.size(); ++i) worst = std::max(worst, std::fabs(ksp.p[i] - direct.p[i]));
    EXPECT_LT(worst / scale, 1e-6) << pc;
    EXPECT_GT(ksp.iterations, 0) << pc;
    RecordProperty(std::string("difference_") + pc, figure(worst / scale));
  }
}

// The multigrid preconditioners keep CG's iterations small and nearly
// independent of the grid: at the plugin's default tolerance (0.01 x 1e-4)
// on 16 x 16 x 64 cells of a bed-like field, at most 30 (measured: 5 with
// BoomerAMG, 10 with GAMG; plain Jacobi 206).
TEST(FluidFvmKsp, IterationsStaySmallOn16x16x64) {
  const Coefficients c = bed_coefficients(16, 16, 64, 3);
  const std::vector<double> b = random_imbalance(c.grid.cells(), 5);
  for (const char* pc : {"hypre", "gamg"}) {
    const Solved ksp = solve(c, PressureSolver::ksp, {"cg", pc, 1}, b, 1e-6);
    std::printf("16x16x64, CG + %s: %d iterations\n", pc, ksp.iterations);
    EXPECT_LE(ksp.iterations, 30) << pc;
  }
  const Solved jacobi = solve(c, PressureSolver::ksp, {"cg", "jacobi", 1}, b, 1e-6);
  std::printf("16x16x64, CG + jacobi: %d iterations\n", jacobi.iterations);
  EXPECT_GT(jacobi.iterations, 60) << "the bound above is no bound if plain Jacobi meets it";
}

// pressure_pc_reuse: one set-up serves matrices of a bed that changes a
// little (porosity +-2 % per step), each solve still meeting its tolerance
// by the face-by-face operator; a matrix far from the one set up (drag 100
// times higher in the lower half) gets a new set-up, at once if KSP fails
// with the kept one, else at the next matrix once the iterations doubled.
TEST(FluidFvmKsp, KeptPreconditionerServesNearbyMatricesAndIsRenewedForFarOnes) {
  Coefficients c = bed_coefficients(16, 16, 32, 3);
  const std::vector<double> b = random_imbalance(c.grid.cells(), 5);
  KspPressure ksp(c.grid, {"cg", "hypre", 10});
  auto solve_and_check = [&](const char* what) {
    ksp.set_matrix(c.faces);
    std::vector<double> p;
    const int iterations = ksp.solve(b, 1e-6, p);
    std::vector<double> r = apply_faces(c, p);
    for (std::size_t i = 0; i < r.size(); ++i) r[i] += b[i];
    EXPECT_LT(norm(r) / norm(b), 1e-6) << what;
    return iterations;
  };
  const int fresh = solve_and_check("fresh");
  for (int step = 1; step <= 4; ++step) {
    for (auto& F : c.faces)
      for (std::size_t f = 0; f < F.eps.size(); ++f) F.d[f] *= 1.0 + 0.02 * std::sin(3.0 * f + step);
    EXPECT_LE(solve_and_check("nearby"), fresh + 2);
  }
  EXPECT_EQ(ksp.setups(), 1);
  for (int d = 0; d < 3; ++d)
    for (std::size_t f = 0; f < c.faces[d].d.size(); ++f)
      if (c.faces[d].low_cell[f] >= 0 && static_cast<std::size_t>(c.faces[d].low_cell[f]) < c.grid.cells() / 2)
        c.faces[d].d[f] /= 100;
  const int far = solve_and_check("far");
  solve_and_check("after far");
  std::printf("reuse: fresh %d iterations, far matrix with the kept set-up %d, set-ups %d\n", fresh, far,
              ksp.setups());
  EXPECT_EQ(ksp.setups(), 2);
}

// A whole 3-D fixed bed (8 x 6 x 24 cells, Ergun drag, 10 fluid steps) gives
// the same pressure with KSP as with the direct solver: both end each step at
// the outer tolerance 1e-4 of the continuity residual, so the fields agree
// to about that (bound 1e-4 of the pressure drop; measured 3e-15: the steady
// bed converges in the same outer iterations, its last corrections ~0).
TEST(FluidFvmKsp, FixedBedPressureMatchesTheDirectSolver) {
  auto bed = [](Values values) {
    values.insert({{"cells", "8,6,24"}, {"superficial_velocity", "0.6"}, {"viscosity_model", "laminar"}});
    auto s = make_solver<FvmSolver>(values);
    CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.04, 0.03, 0.12});
    for (std::size_t P = 0; P < c.size(); ++P) {
      c.porosity[P] = 0.4 + 0.05 * std::sin(0.9 * static_cast<double>(P));
      c.drag_beta[P] = ergun_beta(0.6, c.porosity[P], 3.7e-3, 0.764);
    }
    s->initialise(fluid_context(), c);
    for (int n = 0; n < 10; ++n) s->advance(fluid_context(n * 1e-3), c, 1e-3);
    return c.pressure;
  };
  const std::vector<double> direct = bed({{"pressure_solver", "direct"}});
  const double drop = *std::max_element(direct.begin(), direct.end());
  ASSERT_GT(drop, 100.0);  // Pa: a real bed (Ergun: ~1.4 kPa)
  for (const Values& ksp : {Values{{"pressure_pc", "hypre"}}, Values{{"pressure_pc", "gamg"}},
                            Values{{"pressure_pc_reuse", "10"}}}) {
    const std::vector<double> p = bed(ksp);
    double worst = 0;
    for (std::size_t P = 0; P < direct.size(); ++P) worst = std::max(worst, std::fabs(p[P] - direct[P]));
    EXPECT_LT(worst, 1e-4 * drop) << ksp.begin()->second;
    RecordProperty("pressure_difference_over_drop_" + ksp.begin()->second, figure(worst / drop));
  }
}

// Run-file keys: a preconditioner or Krylov method PETSc is not offered is
// refused before the run (exit 2, naming the key and what is accepted); the
// options prefix reaches the solver through PETSC_OPTIONS, in a run started
// without mpirun (an MPI singleton).
TEST(FluidFvmKsp, BadPreconditionerNameIsRefusedWithExitStatus2) {
  const std::string scene = ovoid::testing::source_dir() + "/tests/hostile/cases/fvm.ini";
  for (const char* set : {"fluid.pressure_pc=boomeramg", "fluid.pressure_ksp=lsqr"}) {
    const auto r = ovoid::testing::run_ovoid({"check", scene, "--set", set});
    EXPECT_EQ(r.status, 2) << set << ": " << r.err;
    const std::string key = std::string(set).substr(6, std::string(set).find('=') - 6);
    EXPECT_NE(r.err.find("[fluid] " + key), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("expected one of"), std::string::npos) << r.err;
  }
  const auto bad = ovoid::testing::run_ovoid({"check", scene, "--set", "fluid.pressure_pc=boomeramg"});
  EXPECT_NE(bad.err.find("hypre, gamg"), std::string::npos) << bad.err;
}

TEST(FluidFvmKsp, PetscOptionsReachThePressureSolverWithoutMpirun) {
  const std::string scene = ovoid::testing::source_dir() + "/tests/hostile/cases/fvm.ini";
  const std::string out = ovoid::testing::temp_dir("ovoid-ksp");
  const auto r = ovoid::testing::run_ovoid({"run", scene, "--out", out},
                                           {{"PETSC_OPTIONS", "-pressure_ksp_monitor"}});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("KSP Residual norm"), std::string::npos) << r.out.substr(0, 2000);
}

}  // namespace
#else
#include <stdexcept>

#include "../common/fluid_test_support.hpp"
#include "fvm_solver.hpp"

// Without PETSc (OVOID_MPI off) the KSP choices are not offered: a run file
// asking for them is refused, not run with another solver.
TEST(FluidFvmKsp, WithoutPetscTheKspKeysAreRefused) {
  using ovoid::fluid::FvmSolver;
  using ovoid::fluid::test::make_solver;
  EXPECT_THROW(make_solver<FvmSolver>({{"pressure_solver", "ksp"}}), std::invalid_argument);
  EXPECT_THROW(make_solver<FvmSolver>({{"pressure_pc", "hypre"}}), std::invalid_argument);
  EXPECT_NO_THROW(make_solver<FvmSolver>({{"pressure_solver", "auto"}}));
}
#endif
