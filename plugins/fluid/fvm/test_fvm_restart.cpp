// Checkpoint state of fvm: a solver restored from save_state continues
// bit-for-bit like the one that kept running (reference: the uninterrupted
// run itself; tolerance: exact equality), with k-epsilon and a porosity field
// that changes every step so the porosity history matters.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "../common/fluid_test_support.hpp"
#include "fvm_solver.hpp"
#include "ovoid/errors.hpp"

namespace {
using namespace ovoid;
using namespace ovoid::fluid::test;
using ovoid::fluid::FvmSolver;

void set_bed(CellStore& c, double t) {  // a porosity wave through a bed of 0.4-0.6
  for (int k = 0; k < c.nz; ++k)
    for (int i = 0; i < c.nx; ++i) {
      const std::size_t P = c.index(i, 0, k);
      c.porosity[P] = k < 12 ? 0.5 + 0.1 * std::sin(20.0 * t + 0.7 * i + 0.3 * k) : 1.0;
      c.drag_beta[P] = c.porosity[P] < 1 ? ergun_beta(0.8, c.porosity[P], 3.7e-3, 0.764) : 0.0;
    }
}

TEST(FluidFvm, RestoredStateContinuesBitForBit) {
  const std::map<std::string, std::string> values{
      {"cells", "6,1,20"}, {"superficial_velocity", "0:0.3, 0.05:0.8"}, {"viscosity_model", "k-epsilon"}};
  const double dt = 1e-3;
  auto a = make_solver<FvmSolver>(values);
  CellStore ca = make_cells(a->grid(), {0, 0, 0}, {0.06, 0.033, 0.13});
  a->initialise(fluid_context(), ca);
  for (int n = 0; n < 10; ++n) {
    set_bed(ca, (n + 1) * dt);
    a->advance(fluid_context(n * dt), ca, dt);
  }
  std::stringstream saved;
  a->save_state(saved);

  auto b = make_solver<FvmSolver>(values);
  CellStore cb = make_cells(b->grid(), {0, 0, 0}, {0.06, 0.033, 0.13});
  b->initialise(fluid_context(10 * dt), cb);  // as the kernel's restore does, then the cells
  cb = ca;
  b->load_state(saved);
  for (int n = 10; n < 20; ++n) {
    set_bed(ca, (n + 1) * dt);
    set_bed(cb, (n + 1) * dt);
    a->advance(fluid_context(n * dt), ca, dt);
    b->advance(fluid_context(n * dt), cb, dt);
  }
  for (std::size_t P = 0; P < ca.size(); ++P) {
    EXPECT_EQ(ca.pressure[P], cb.pressure[P]) << P;
    EXPECT_EQ(ca.gas_velocity[P].z, cb.gas_velocity[P].z) << P;
    EXPECT_EQ(ca.gas_velocity[P].x, cb.gas_velocity[P].x) << P;
    EXPECT_EQ(a->turbulence()->turbulent_viscosity()[P], b->turbulence()->turbulent_viscosity()[P]) << P;
  }
  Figures fa, fb;
  a->report(fa);
  b->report(fb);
  EXPECT_EQ(fa.find("fluid_steps")->value, fb.find("fluid_steps")->value);
}

TEST(FluidFvm, TruncatedStateIsRefused) {
  auto s = make_solver<FvmSolver>({{"cells", "4,1,8"}});
  CellStore c = make_cells(s->grid(), {0, 0, 0}, {0.04, 0.033, 0.1});
  s->initialise(fluid_context(), c);
  std::stringstream saved;
  s->save_state(saved);
  std::stringstream torn(saved.str().substr(0, saved.str().size() / 2));
  EXPECT_THROW(s->load_state(torn), InputError);
}

}  // namespace
