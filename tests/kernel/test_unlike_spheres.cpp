// Two spheres of different types (radius and density) meet head on: a scene
// of spheres only with more than one type, so the sphere pair path and the
// law look up each particle's type. References (analytic): the centres are
// r_1 + r_2 apart when they first touch (tolerance: two steps' closing), and
// an undamped Hertz impact lasts t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5)
// (Johnson 1985, eq. 11.24) with 1/m* = 1/m_1 + 1/m_2, R* = r_1 r_2 / (r_1 + r_2)
// and E* = E / (2 (1 - nu^2)); tolerance 2 % (the contact spans ~260 steps).
// A law that took one type's radius or mass for both would miss both.
#include <gtest/gtest.h>

#include <cmath>

#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "sim/simulation.hpp"

using namespace ovoid;

TEST(UnlikeSpheres, TouchAtTheSumOfRadiiAndPartAfterTheHertzContactTime) {
  static PluginRegistry* registry = new PluginRegistry({ovoid::testing::plugin_dir()});
  const double r1 = 0.001, r2 = 0.002, rho1 = 2500, rho2 = 1000, v = 0.5, dt = 1e-6;
  const double youngs = 1e7, nu = 0.3, x0 = 0.01, x1 = x0 + r1 + r2 + 0.0002;
  const std::string text =
      "[run]\ndt = 1e-6\nsteps = 2000\ngravity = 0,0,0\n[domain]\nlo = 0,0,0\nhi = 0.03,0.03,0.03\nwalls = none\n"
      "[type.small]\nsemi_axes = 0.001,0.001,0.001\ndensity = 2500\nrestitution = 1\n"
      "[type.large]\nsemi_axes = 0.002,0.002,0.002\ndensity = 1000\nrestitution = 1\n"
      "[particle.a]\ntype = small\nposition = 0.01,0.015,0.015\n"
      "[particle.b]\ntype = large\nposition = " + std::to_string(x1) + ",0.015,0.015\nvelocity = " +
      std::to_string(-v) + ",0,0\n[contact]\nmodel = hertz-mindlin\n";
  const std::string file = ovoid::testing::write_file(ovoid::testing::temp_dir("unlike") + "/u.ini", text);
  auto sim = Simulation::build(read_run_file(file, {}), *registry, RunOptions{});
  sim->initial_forces();
  double first_touch = -1;  // centre distance at the first step with a contact, m
  int contact_steps = 0;
  while (sim->state().step < 2000) {
    sim->advance();
    const ParticleStore& p = sim->state().particles;
    const double distance = p.position[p.index_of(1)].x - p.position[p.index_of(0)].x;
    if (sim->record().contact_stats.pair_contacts > 0) {
      if (first_touch < 0) first_touch = distance;
      ++contact_steps;
    }
  }
  ASSERT_GT(first_touch, 0) << "the spheres never touched";
  EXPECT_LE(first_touch, r1 + r2);
  EXPECT_GE(first_touch, r1 + r2 - 2 * v * dt);

  const double pi = std::acos(-1.0);
  const double m1 = rho1 * 4.0 / 3.0 * pi * r1 * r1 * r1, m2 = rho2 * 4.0 / 3.0 * pi * r2 * r2 * r2;
  const double m_star = m1 * m2 / (m1 + m2), r_star = r1 * r2 / (r1 + r2);
  const double e_star = youngs / (2 * (1 - nu * nu));
  const double t_c = 2.868 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
  EXPECT_NEAR(contact_steps * dt, t_c, 0.02 * t_c);

  // Undamped: they part at the speed they met, with their momentum kept.
  const ParticleStore& p = sim->state().particles;
  const Vec3 a = p.velocity[p.index_of(0)], b = p.velocity[p.index_of(1)];
  EXPECT_NEAR(b.x - a.x, v, 0.01 * v);
  EXPECT_NEAR(m1 * a.x + m2 * b.x, -m2 * v, 1e-9 * m2 * v);
}
