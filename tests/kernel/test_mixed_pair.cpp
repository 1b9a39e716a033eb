// A sphere meets an ellipsoid: the pair goes through Perram-Wertheim with the
// sphere's own shape matrices. Reference (analytic): a sphere of radius r
// approaching the tip of an ellipsoid's long semi-axis a along that axis
// first touches it when the centres are a + r apart; tolerance: the distance
// the pair closes in two steps.
#include <gtest/gtest.h>

#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "sim/simulation.hpp"

using namespace ovoid;

TEST(MixedPair, SphereTouchesTheEllipsoidTipAtTheSumOfRadii) {
  static PluginRegistry* registry = new PluginRegistry({ovoid::testing::plugin_dir()});
  const double a = 0.002, r = 0.001, v = 0.5, dt = 1e-6, x0 = 0.01, x1 = x0 + a + r + 0.0005;
  const std::string text =
      "[run]\ndt = 1e-6\nsteps = 5000\ngravity = 0,0,0\n[domain]\nlo = 0,0,0\nhi = 0.03,0.03,0.03\nwalls = none\n"
      "[type.grain]\nsemi_axes = 0.002,0.001,0.001\ndensity = 2500\n[type.ball]\nsemi_axes = 0.001,0.001,0.001\n"
      "density = 2500\n[particle.grain]\ntype = grain\nposition = 0.01,0.015,0.015\n[particle.ball]\ntype = ball\n"
      "position = " + std::to_string(x1) + ",0.015,0.015\nvelocity = " + std::to_string(-v) +
      ",0,0\n[contact]\nmodel = hertz-mindlin\n";
  const std::string file = ovoid::testing::write_file(ovoid::testing::temp_dir("mixed") + "/m.ini", text);
  auto sim = Simulation::build(read_run_file(file, {}), *registry, RunOptions{});
  sim->initial_forces();
  double first_touch = -1;  // centre distance at the first step with a contact, m
  while (sim->state().step < 5000) {
    sim->advance();
    const ParticleStore& p = sim->state().particles;
    const double distance = p.position[p.index_of(1)].x - p.position[p.index_of(0)].x;
    if (first_touch < 0 && sim->record().contact_stats.pair_contacts > 0) first_touch = distance;
  }
  ASSERT_GT(first_touch, 0) << "the sphere never touched the ellipsoid";
  EXPECT_LE(first_touch, a + r);
  EXPECT_GE(first_touch, a + r - 2 * v * dt);
  // Then they part at e v (restitution e = 0.5, the type's default; the
  // damping is set from e, here to within 10 %) with their momentum kept.
  const ParticleStore& p = sim->state().particles;
  const Vec3 grain = p.velocity[p.index_of(0)], ball = p.velocity[p.index_of(1)];
  const double m_grain = p.type_of(p.index_of(0)).mass, m_ball = p.type_of(p.index_of(1)).mass;
  EXPECT_EQ(sim->record().contact_stats.pair_contacts, 0u);
  EXPECT_NEAR(ball.x - grain.x, 0.5 * v, 0.05 * v);
  EXPECT_NEAR(m_grain * grain.x + m_ball * ball.x, -m_ball * v, 1e-9 * m_ball * v);
}
