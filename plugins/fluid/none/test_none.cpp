// The `none` fluid solver must request an empty grid: the kernel reads
// GridRequest{0,0,0} as "no gas" (reference: the FluidSolver contract in
// ovoid/fluid.hpp).
#include <gtest/gtest.h>

#include "none_solver.hpp"
#include "ovoid_testing.hpp"

TEST(FluidNone, RequestsNoCellsAndDeclaresNoParameters) {
  ovoid::ParamSpecs specs;
  ovoid::fluid::NoFluid::declare(specs);
  EXPECT_TRUE(specs.empty());
  ovoid::fluid::NoFluid solver(ovoid::ParamSet("fluid", specs, {}), ovoid::PluginContext{});
  const ovoid::GridRequest g = solver.grid();
  EXPECT_EQ(g.nx, 0);
  EXPECT_EQ(g.ny, 0);
  EXPECT_EQ(g.nz, 0);
}

TEST(FluidNone, LeavesAnEmptyCellStoreUntouched) {
  ovoid::fluid::NoFluid solver(ovoid::ParamSet(), ovoid::PluginContext{});
  ovoid::CellStore cells;
  ovoid::FluidContext ctx;
  solver.initialise(ctx, cells);
  solver.advance(ctx, cells, 1e-3);
  ovoid::Figures figures;
  solver.monitors(cells, figures);
  EXPECT_EQ(cells.size(), 0u);
  EXPECT_TRUE(figures.all().empty());
}

TEST(FluidNone, LoadsByNameFromThisBuild) {
  auto solver = ovoid::testing::make_plugin<ovoid::FluidSolver>("fluid", "none");
  ASSERT_NE(solver, nullptr);
  EXPECT_EQ(solver->grid().nx + solver->grid().ny + solver->grid().nz, 0);
}
