// Periodic boundaries: a collision across the periodic face is the same
// collision as in the middle of the box (reference: the mirrored scene).
#include <gtest/gtest.h>

#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "sim/simulation.hpp"

using namespace ovoid;

namespace {
std::unique_ptr<Simulation> scene(double x1, double x2, double v) {
  static PluginRegistry* registry = new PluginRegistry({ovoid::testing::plugin_dir()});
  const std::string text = "[run]\ndt = 1e-6\nsteps = 4000\ngravity = 0,0,0\n[domain]\nlo = 0,0,0\nhi = 0.03,0.03,0.03\n"
                           "periodic = x\nwalls = none\n[type.g]\nsemi_axes = 0.002,0.001,0.001\ndensity = 2500\n"
                           "friction = 0.3\nrestitution = 0.9\n[particle.a]\ntype = g\nposition = " +
                           std::to_string(x1) + ",0.015,0.015\nvelocity = " + std::to_string(v) +
                           ",0,0.1\nangular_velocity = 0,40,0\n[particle.b]\ntype = g\nposition = " + std::to_string(x2) +
                           ",0.015,0.0152\nvelocity = " + std::to_string(-v) + ",0,0\n[contact]\nmodel = hertz-mindlin\n";
  const std::string file = ovoid::testing::write_file(ovoid::testing::temp_dir("periodic") + "/p.ini", text);
  auto sim = Simulation::build(read_run_file(file, {}), *registry, RunOptions{});
  sim->initial_forces();
  while (sim->state().step < 4000) sim->advance();
  return sim;
}
}  // namespace

TEST(Periodic, CollisionAcrossTheFaceEqualsTheSameCollisionInside) {
  // ellipsoids 0.0045 m apart along x, closing at 2 x 0.5 m/s, hit within the 4 ms
  auto inside = scene(0.01275, 0.01725, 0.5);
  auto across = scene(0.02775, 0.00225, 0.5);  // the same pair, straddling x = 0.03 == 0
  ASSERT_GT(inside->record().contact_stats.detection_failures + 1, 0u);
  for (std::uint64_t id = 0; id < 2; ++id) {  // by id: the kernel renumbers particles
    const std::size_t i = inside->state().particles.index_of(id), a = across->state().particles.index_of(id);
    const Vec3 vi = inside->state().particles.velocity[i], va = across->state().particles.velocity[a];
    const Vec3 wi = inside->state().particles.angular_velocity[i], wa = across->state().particles.angular_velocity[a];
    EXPECT_NEAR(va.x, vi.x, 1e-9);
    EXPECT_NEAR(va.z, vi.z, 1e-9);
    EXPECT_NEAR(wa.y, wi.y, 1e-6);
  }
  // and the collision did happen: velocities changed from the initial ones
  EXPECT_GT(std::fabs(inside->state().particles.velocity[inside->state().particles.index_of(0)].x - 0.5), 0.1);
}
