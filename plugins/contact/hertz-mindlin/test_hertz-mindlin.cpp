// Unit tests of hertz-mindlin against closed forms: Hertz's static force law,
// Johnson's (1985) impact solution, the Table 1 tangential law, Coulomb, the
// geometry of torques and an independent time-step computation.
#include <gtest/gtest.h>

#include <cmath>

#include "contact_test_scene.hpp"
#include "hertz_mindlin_model.hpp"
#include "ovoid_testing.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::contact::testing;
using ovoid::contact::hertz::HertzMindlin;

// The model with these type materials and one wall that gives no material
// (the particle's, as by default).
HertzMindlin make_model(const std::vector<Material>& types, ovoid::testing::Values values = {}) {
  ParamSpecs specs;
  HertzMindlin::declare(specs);
  HertzMindlin m(ParamSet("contact", specs, values), PluginContext{});
  give_materials(m, types);
  return m;
}

// Two seed-material spheres of radius r at rest, i at the origin, j on +x.
ParticleStore two_spheres(double ri, double rj, double overlap) {
  ParticleStore s;
  s.types = {sphere_type("i", ri, 950), sphere_type("j", rj, 950)};
  s.add(0, {0, 0, 0});
  s.add(1, {ri + rj - overlap, 0, 0});
  return s;
}

// One material: E* = E / (2 (1 - nu^2)) (seed, Table 1).
double seed_e_star() { return 1e7 / (2 * (1 - 0.09)); }

TEST(HertzMindlin, NormalElasticForceSphereSphere) {
  // Reference: Hertz, F = 4/3 E* sqrt(R*) delta^{3/2}; R* = r_i r_j/(r_i + r_j).
  // Tolerance 1e-12 relative (same closed form, different code path).
  const double ri = 2e-3, rj = 3e-3, delta = 1e-5;
  ParticleStore s = two_spheres(ri, rj, delta);
  OneContact c;
  ASSERT_TRUE(c.from_spheres(s));
  auto model = make_model({seed_material(), seed_material()});
  model.compute({&s, 1e-6}, c.batch());
  const double expected = 4.0 / 3.0 * seed_e_star() * std::sqrt(ri * rj / (ri + rj)) * std::pow(delta, 1.5);
  EXPECT_NEAR(c.force.x, -expected, 1e-12 * expected);  // repulsive: along -n on i
  EXPECT_EQ(c.force.y, 0);
  EXPECT_EQ(c.force.z, 0);
}

TEST(HertzMindlin, NormalElasticForceTwoMaterials) {
  // Reference: 1/E* = (1 - nu1^2)/E1 + (1 - nu2^2)/E2 (Johnson 1985, eq. 4.22).
  Material soft = seed_material(), stiff = seed_material();
  stiff.youngs_modulus = 2e8;
  stiff.poisson_ratio = 0.25;
  const double r = 2e-3, delta = 2e-6;
  ParticleStore s = two_spheres(r, r, delta);
  OneContact c;
  ASSERT_TRUE(c.from_spheres(s));
  auto model = make_model({soft, stiff});
  model.compute({&s, 1e-6}, c.batch());
  const double e_star = 1 / ((1 - 0.09) / 1e7 + (1 - 0.0625) / 2e8);
  const double expected = 4.0 / 3.0 * e_star * std::sqrt(r / 2) * std::pow(delta, 1.5);
  EXPECT_NEAR(c.force.x, -expected, 1e-12 * expected);
}

TEST(HertzMindlin, NormalElasticForceWall) {
  // Reference: sphere on a plane of the same material: R* = r, E* = E/(2(1 - nu^2)).
  const double r = 1.85e-3, delta = 3e-6;
  ParticleStore s;
  s.types = {sphere_type("p", r, 950)};
  s.add(0, {0, 0, r - delta});
  OneContact c;
  ASSERT_TRUE(c.from_floor(s));
  auto model = make_model({seed_material()});
  model.compute({&s, 1e-6}, c.batch(true));
  const double expected = 4.0 / 3.0 * seed_e_star() * std::sqrt(r) * std::pow(delta, 1.5);
  EXPECT_NEAR(c.force.z, expected, 1e-12 * expected);  // n = -z: pushed up
  EXPECT_EQ(c.torque_j.x, 0);
}

TEST(HertzMindlin, WallMaterials) {
  // Reference: Hertz on a plane with 1/E* = (1 - nu^2)/E + (1 - nu_w^2)/E_w
  // (Johnson 1985, eq. 4.22); a rigid wall drops its term (E* = E/(1 - nu^2),
  // twice the default wall's); a wall's friction is the pair's. Wall j of
  // the batch picks its own material (walls 0, 1, 2 differ here).
  const double r = 1.85e-3, delta = 3e-6, nu = 0.3;
  ParticleStore s;
  s.types = {sphere_type("p", r, 950)};
  s.add(0, {0, 0, r - delta}, {}, {0.01, 0, 0});  // sliding along x: Coulomb
  auto model = make_model({seed_material()});
  give_materials(model, {seed_material()},
                 {{{"rigid", "true"}}, {{"youngs_modulus", "2e8"}, {"poisson_ratio", "0.25"}}, {{"friction", "0.1"}}});
  auto force_on = [&](std::uint32_t wall) {
    OneContact c;
    EXPECT_TRUE(c.from_floor(s));
    c.j = wall;
    model.compute({&s, 1e-3}, c.batch(true));  // slides 1e-5 m > delta_t,max in one step
    return c.force;
  };
  const double hertz = 4.0 / 3.0 * std::sqrt(r) * std::pow(delta, 1.5);
  const double e_rigid = 1e7 / (1 - nu * nu), e_own = 1 / ((1 - nu * nu) / 1e7 + (1 - 0.0625) / 2e8);
  const Vec3 rigid = force_on(0), own = force_on(1), slippery = force_on(2);
  EXPECT_NEAR(rigid.z, e_rigid * hertz, 1e-12 * e_rigid * hertz);
  EXPECT_NEAR(rigid.z / slippery.z, 2, 1e-12);  // the default wall's E* is half
  EXPECT_NEAR(own.z, e_own * hertz, 1e-12 * e_own * hertz);
  // Sliding from the first step: |F_t| = mu |F_cn| (no normal motion: no normal damping).
  EXPECT_NEAR(-slippery.x, 0.1 * slippery.z, 1e-9 * slippery.z);
  EXPECT_NEAR(-rigid.x, 0.3 * rigid.z, 1e-9 * rigid.z);
  // rigid = true takes no E: refused, naming the wall.
  try {
    give_materials(model, {seed_material()}, {{{"rigid", "true"}, {"youngs_modulus", "2e8"}}});
    FAIL() << "a rigid wall with an E was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wall z-"), std::string::npos) << e.what();
  }
}

// Johnson (1985) sec. 11.4: delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^{2/5},
// t_c = 2 delta_max/v * int_0^1 (1 - x^{5/2})^{-1/2} dx. The integral is done
// here by the midpoint rule after x = 1 - u^2 (smooth integrand), independently
// of the plugin's Gamma-function form.
double johnson_time_factor() {
  const int n = 200000;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double u = (k + 0.5) / n, x = 1 - u * u;
    sum += 2 * u / std::sqrt(1 - std::pow(x, 2.5));
  }
  return 2 * sum / n;
}

TEST(HertzMindlin, UndampedImpactMatchesJohnson) {
  // Tolerance 1 % (the brief); measured figures are far closer.
  const double r = 1.85e-3, v = 1.0;
  ParticleStore s = two_spheres(r, r, -1e-3);
  const double m_star = s.types[0].mass / 2, r_star = r / 2, e_star = seed_e_star();
  const double delta_max = std::pow(15 * m_star * v * v / (16 * e_star * std::sqrt(r_star)), 0.4);
  const double t_c = johnson_time_factor() * delta_max / v;
  EXPECT_NEAR(johnson_time_factor(), 2.9432, 1e-4);  // Johnson's printed 2.94
  auto model = make_model({seed_material(1.0), seed_material(1.0)});
  const Impact out = head_on_impact(model, s, m_star, v, false, t_c, 20000);
  EXPECT_NEAR(out.contact_time / t_c, 1, 0.01);
  EXPECT_NEAR(out.max_overlap / delta_max, 1, 0.01);
  const double f_max = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(delta_max, 1.5);
  EXPECT_NEAR(out.max_force / f_max, 1, 0.01);
  // Energy: e = 1 gives c_n = 0; with mu_s irrelevant (head-on), KE returns to 1e-6.
  EXPECT_NEAR(out.rebound_speed * out.rebound_speed / (v * v), 1, 1e-6);
}

TEST(HertzMindlin, UndampedFrictionlessWallImpactConservesEnergy) {
  // Reference: energy conservation of the elastic law; 1e-6 relative in KE.
  Material m = seed_material(1.0);
  m.friction = 0;
  const double r = 1.85e-3, v = 0.7;
  ParticleStore s;
  s.types = {sphere_type("p", r, 950)};
  s.add(0, {0, 0, r});
  const double mass = s.types[0].mass;
  const double t_c = johnson_time_factor() *
                     std::pow(15 * mass * v * v / (16 * seed_e_star() * std::sqrt(r)), 0.4) / v;
  auto model = make_model({m});
  const Impact out = head_on_impact(model, s, mass, v, true, t_c, 20000);
  EXPECT_NEAR(out.contact_time / t_c, 1, 0.01);
  EXPECT_NEAR(out.rebound_speed * out.rebound_speed / (v * v), 1, 1e-6);
}

TEST(HertzMindlin, RestitutionFromDampingMap) {
  // Reference: the definition of e (rebound / impact speed), measured by an
  // independent Verlet integration of the plugin's force; tolerance 0.5 %.
  // Speed-independence of e for this law is checked at two speeds.
  for (double e : {0.1, 0.5, 0.9}) {
    for (double v : {0.3, 3.0}) {
      const double r = 1.85e-3;
      ParticleStore s = two_spheres(r, r, -1e-3);
      const double m_star = s.types[0].mass / 2;
      const double t_c = johnson_time_factor() *
                         std::pow(15 * m_star * v * v / (16 * seed_e_star() * std::sqrt(r / 2)), 0.4) / v;
      auto model = make_model({seed_material(e), seed_material(e)});
      const Impact out = head_on_impact(model, s, m_star, v, false, t_c, 10000);
      EXPECT_NEAR(out.rebound_speed / v, e, 0.005 * e) << "e = " << e << ", v = " << v;
    }
  }
}

TEST(HertzMindlin, DampingMapMatchesAntypovElliott) {
  // Reference: Antypov & Elliott (2011, EPL 94, 50004) solved this unclamped
  // damped Hertz oscillator exactly; in Table 1's form their result is
  // c_n = sqrt(5/6) (-ln e) / sqrt(ln^2 e + pi^2) (the Tsuji/LIGGGHTS formula).
  // Tolerance 1e-8 in c_n: the RK4 + bisection map is accurate to ~1e-10.
  using namespace ovoid::contact::hertz;
  for (double e : {0.01, 0.1, 0.5, 0.9, 0.99}) {
    const double l = std::log(e);
    const double exact = std::sqrt(5.0 / 6.0) * (-l) / std::sqrt(l * l + pi * pi);
    EXPECT_NEAR(damping_for_restitution(e), exact, 1e-8) << "e = " << e;
  }
  EXPECT_EQ(damping_for_restitution(1), 0);
  EXPECT_THROW(damping_for_restitution(0), std::invalid_argument);
  EXPECT_THROW(damping_for_restitution(1.2), std::invalid_argument);
}

}  // namespace

// The head-on impact integrated as the kernel's step does it
// (stepped_impact.hpp). References: the definition of e (the restitution map
// is exact for the law, so the stepped rebound must tend to e as the step
// shrinks, at first order: the damping is taken at the half-step velocity),
// and the steps each e needs for 1 %, from an independent Python
// integration of the same scheme with c_n from Antypov & Elliott's closed
// form (32 start offsets): 150 for e = 0.2, 100 for 0.3, 60 for 0.4, 50 for
// 0.5 and 1.
TEST(HertzMindlin, SteppedImpactRestitutionErrorAndStepsPerContact) {
  using namespace ovoid::contact;
  for (double e : {0.2, 0.5, 1.0}) {
    const auto accel = hertz::impact_acceleration(e < 1 ? hertz::damping_for_restitution(e) : 0.0);
    const ReboundError coarse = stepped_restitution_error(accel, hertz::kUnitContactTime, e, 50);
    const ReboundError fine = stepped_restitution_error(accel, hertz::kUnitContactTime, e, 2000);
    SCOPED_TRACE("e = " + std::to_string(e));
    EXPECT_LT(fine.worst(), 1e-3);
    if (e < 1) {
      EXPECT_GT(coarse.worst(), 10 * fine.worst());  // first order: 40x finer, error >= 10x smaller
    }
  }
  const ReboundError e02 = stepped_restitution_error(
      hertz::impact_acceleration(hertz::damping_for_restitution(0.2)), hertz::kUnitContactTime, 0.2, 50);
  EXPECT_NEAR(e02.low, -0.0308, 0.002);  // Python: -3.08 % to -1.53 % at 50 steps
  EXPECT_NEAR(e02.high, -0.0153, 0.002);
  const std::pair<double, double> expected[] = {{0.2, 150}, {0.3, 100}, {0.4, 60}, {0.5, 50}, {1.0, 50}};
  for (auto [e, steps] : expected) {
    const auto accel = hertz::impact_acceleration(e < 1 ? hertz::damping_for_restitution(e) : 0.0);
    EXPECT_EQ(steps_for_restitution(accel, hertz::kUnitContactTime, e, 0.01, 50), steps) << "e = " << e;
  }
}
