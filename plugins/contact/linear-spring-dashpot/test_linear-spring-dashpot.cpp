// Unit tests of linear-spring-dashpot against the damped linear oscillator
// (closed form), Coulomb's law and the shared torque rules.
#include <gtest/gtest.h>

#include <cmath>

#include "contact_test_scene.hpp"
#include "linear_spring_dashpot_model.hpp"
#include "ovoid_testing.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::contact::testing;
using ovoid::contact::linear::LinearSpringDashpot;

constexpr double k_n = 2000;  // N/m

// The model with these type materials (default: one of the seed's) and one
// wall that gives no material.
LinearSpringDashpot make_model(ovoid::testing::Values values = {{"normal_stiffness", "2000"}},
                               const std::vector<Material>& types = {seed_material()}) {
  ParamSpecs specs;
  LinearSpringDashpot::declare(specs);
  LinearSpringDashpot m(ParamSet("contact", specs, values), PluginContext{});
  give_materials(m, types);
  return m;
}

const ovoid::testing::Values stiffness = {{"normal_stiffness", "2000"}};

ParticleStore two_spheres(double r, double gap_or_overlap) {
  ParticleStore s;
  s.types = {sphere_type("p", r, 950)};
  s.add(0, {0, 0, 0});
  s.add(0, {2 * r - gap_or_overlap, 0, 0});
  return s;
}

TEST(LinearSpringDashpot, NormalSpringForce) {
  // Reference: F = k_n delta_n, sphere-sphere and sphere-wall; 1e-12 relative.
  const double r = 2e-3, delta = 1e-5;
  ParticleStore s = two_spheres(r, delta);
  OneContact c;
  ASSERT_TRUE(c.from_spheres(s));
  auto model = make_model();
  model.compute({&s, 1e-6}, c.batch());
  EXPECT_NEAR(c.force.x, -k_n * delta, 1e-12 * k_n * delta);
  ParticleStore w;
  w.types = {sphere_type("p", r, 950)};
  w.add(0, {0, 0, r - delta});
  OneContact cw;
  ASSERT_TRUE(cw.from_floor(w));
  model.compute({&w, 1e-6}, cw.batch(true));
  EXPECT_NEAR(cw.force.z, k_n * delta, 1e-12 * k_n * delta);
}

TEST(LinearSpringDashpot, UndampedImpactIsHalfAPeriod) {
  // Reference: undamped oscillator, t_c = pi sqrt(m*/k_n), delta_max = v sqrt(m*/k_n),
  // F_max = k_n delta_max; tolerance 1 %; kinetic energy returned to 1e-6.
  const double r = 1.85e-3, v = 0.5;
  ParticleStore s = two_spheres(r, -1e-3);
  const double m_star = s.types[0].mass / 2, w = std::sqrt(k_n / m_star);
  auto model = make_model(stiffness, {seed_material(1.0)});
  const Impact out = head_on_impact(model, s, m_star, v, false, pi / w, 20000);
  EXPECT_NEAR(out.contact_time * w / pi, 1, 0.01);
  EXPECT_NEAR(out.max_overlap * w / v, 1, 0.01);
  EXPECT_NEAR(out.max_force / (k_n * v / w), 1, 0.01);
  EXPECT_NEAR(out.rebound_speed * out.rebound_speed / (v * v), 1, 1e-6);
}

TEST(LinearSpringDashpot, RestitutionAndDampedContactTime) {
  // Reference: damped oscillator with zeta = -ln e / sqrt(pi^2 + ln^2 e):
  // rebound ratio e (tolerance 0.5 %) after pi / (w sqrt(1 - zeta^2)) (1 %),
  // for a pair and for a wall (m* = m).
  for (double e : {0.1, 0.5, 0.9}) {
    for (bool wall : {false, true}) {
      const double r = 1.85e-3, v = 0.5;
      ParticleStore s;
      s.types = {sphere_type("p", r, 950)};
      s.add(0, wall ? Vec3{0, 0, r} : Vec3{});  // head_on_impact places the mover
      if (!wall) s.add(0, {3 * r, 0, 0});
      const double m_star = wall ? s.types[0].mass : s.types[0].mass / 2;
      const double w = std::sqrt(k_n / m_star), l = std::log(e);
      const double zeta = -l / std::sqrt(pi * pi + l * l);
      const double t_c = pi / (w * std::sqrt(1 - zeta * zeta));
      auto model = make_model(stiffness, {seed_material(e)});
      const Impact out = head_on_impact(model, s, m_star, v, wall, t_c, 10000);
      EXPECT_NEAR(out.rebound_speed / v, e, 0.005 * e) << "e = " << e << ", wall = " << wall;
      EXPECT_NEAR(out.contact_time / t_c, 1, 0.01) << "e = " << e << ", wall = " << wall;
    }
  }
}

TEST(LinearSpringDashpot, TangentialSpringThenCoulomb) {
  // Reference: F_t = -k_t delta_t (k_t = 2/7 k_n by default) while below
  // mu_s k_n delta_n; then exactly mu_s k_n delta_n with the spring held at
  // mu_s k_n delta_n / k_t. e = 1: no dashpot.
  const double r = 2e-3, delta = 1e-5, k_t = 2.0 / 7.0 * k_n, coulomb = 0.3 * k_n * delta;
  ParticleStore s = two_spheres(r, delta);
  s.velocity[1] = {0, 0.01, 0};  // i moves -y relative to j
  OneContact c;
  c.from_spheres(s);
  auto model = make_model(stiffness, {seed_material(1.0)});
  const double d = 0.4 * coulomb / k_t;
  model.compute({&s, d / 0.01}, c.batch());
  EXPECT_NEAR(c.force.y, k_t * d, 1e-9 * k_t * d);
  for (int step = 0; step < 3; ++step) model.compute({&s, d / 0.01}, c.batch());
  EXPECT_NEAR(c.force.y, coulomb, 1e-12 * coulomb);
  EXPECT_NEAR(c.history[1], -coulomb / k_t, 1e-12 * coulomb / k_t);
}

TEST(LinearSpringDashpot, RollingFrictionUsesNormalForce) {
  // Reference: |M_r| = mu_r |F_n| = mu_r k_n delta_n against w_i - w_j.
  const double r = 1.85e-3, delta = 1e-5, mu_r = 0.01 * 2 * r;
  ParticleStore s = two_spheres(r, delta);
  s.angular_velocity[0] = {0, 0, 2};
  OneContact c;
  c.from_spheres(s);
  auto model = make_model(stiffness, {seed_material(0.5, mu_r)});
  model.compute({&s, 1e-7}, c.batch());
  const Vec3 roll = c.torque_i - cross(c.point - s.position[0], c.force);
  EXPECT_NEAR(roll.z, -mu_r * k_n * delta, 1e-9 * mu_r * k_n * delta);
  EXPECT_NEAR(roll.x, 0, 1e-15);
}

TEST(LinearSpringDashpot, TimeStepLimit) {
  // Reference: pi / sqrt(k_n / m_ij) for the lightest pair: two spheres of
  // radius 1 mm (m_ij = m/2) against a 2 mm sphere and walls. dt = auto takes
  // t_c / 120: with e = 0.5 a head-on impact integrated as the kernel does
  // needs 120 steps to rebound within 1 % of e (an independent Python
  // integration of the same scheme, 32 start offsets: -0.72 % to +0.43 % at
  // 120 steps; 100 steps miss).
  ParticleStore s;
  s.types = {sphere_type("small", 1e-3, 950), sphere_type("big", 2e-3, 950)};
  auto model = make_model(stiffness, {seed_material(), seed_material()});
  const auto limit = model.time_step_limit(s, 1.0);
  const double m_small = 950 * 4.0 / 3.0 * pi * 1e-9;
  const double t_c = pi * std::sqrt(m_small / 2 / k_n);
  EXPECT_NEAR(limit.recommended, t_c / 120, 1e-12 * t_c);
  EXPECT_NEAR(limit.hard_limit, t_c / 3, 1e-12 * t_c);
  EXPECT_NEAR(limit.contact_time, t_c, 1e-12 * t_c);
  EXPECT_EQ(limit.contact_pair, "small-small");
  EXPECT_NE(limit.reason.find("small-small"), std::string::npos) << limit.reason;
}

TEST(LinearSpringDashpot, BadParametersAreNamed) {
  try {
    make_model({{"normal_stiffness", "-5"}});
    FAIL() << "a negative k_n was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("normal_stiffness"), std::string::npos) << e.what();
  }
}

TEST(LinearSpringDashpot, LoadsByName) {
  auto model = ovoid::testing::make_plugin<ContactModel>("contact", "linear-spring-dashpot",
                                                         {{"normal_stiffness", "2000"}});
  ASSERT_TRUE(model);
  EXPECT_EQ(model->history_width(), 3);
  EXPECT_ANY_THROW(ovoid::testing::make_plugin<ContactModel>("contact", "linear-spring-dashpot"));
}

}  // namespace
