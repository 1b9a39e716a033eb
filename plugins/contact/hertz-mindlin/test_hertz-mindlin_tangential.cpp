// Unit tests of hertz-mindlin's tangential law, torques and time-step limit.
#include <gtest/gtest.h>

#include <cmath>

#include "contact_test_scene.hpp"
#include "hertz_mindlin_model.hpp"
#include "ovoid_testing.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::contact::testing;
using ovoid::contact::hertz::HertzMindlin;

// The model with these type materials (default: one of the seed's) and one
// wall that gives no material.
HertzMindlin make_model(ovoid::testing::Values values = {}, const std::vector<Material>& types = {seed_material()}) {
  ParamSpecs specs;
  HertzMindlin::declare(specs);
  HertzMindlin m(ParamSet("contact", specs, values), PluginContext{});
  give_materials(m, types);
  return m;
}

// Seed-material spheres of radius r overlapping by delta along x, j moving
// with velocity vj (so g = -vj at the contact for i at rest).
struct Pair {
  ParticleStore s;
  OneContact c;
  Material m;
  Pair(double r, double delta, Vec3 vj = {}, Material material = seed_material()) : m(material) {
    s.types = {sphere_type("p", r, 950)};
    s.add(0, {0, 0, 0});
    s.add(0, {2 * r - delta, 0, 0}, {}, vj);
    c.from_spheres(s);
  }
  double f_cn() const {  // Hertz elastic normal force, N (seed E*)
    return 4.0 / 3.0 * (1e7 / (2 * 0.91)) * std::sqrt(c.r_star) * std::pow(c.overlap, 1.5);
  }
  // Seed: delta_t,max = mu_s (2 - nu) / (2 (1 - nu)) delta_n
  double max_slip() const { return 0.3 * 1.7 / 1.4 * c.overlap; }
};

TEST(HertzMindlinTangential, StickingFollowsTable1Law) {
  // Reference: Table 1, F_t = mu_s F_cn (1 - (1 - d/d_max)^{3/2}) for d < d_max,
  // opposing i's displacement relative to j. j moves +y, so i moves -y relative
  // to j and is pulled +y. Damping off (c_t = 0) to see the elastic part alone.
  Pair p(2e-3, 1e-5, {0, 0.1, 0});
  auto model = make_model({{"damping", "coefficient"}, {"normal_damping", "0"},
                           {"tangential_damping", "0"}});
  const double d = 0.3 * p.max_slip(), dt = d / 0.1;
  model.compute({&p.s, dt}, p.c.batch());
  const double expected = 0.3 * p.f_cn() * (1 - std::pow(1 - 0.3, 1.5));
  EXPECT_NEAR(p.c.force.y, expected, 1e-9 * expected);
  EXPECT_LT(p.c.force.y, 0.3 * p.f_cn());  // below Coulomb: sticking
  EXPECT_NEAR(p.c.history[1], -d, 1e-15);  // displacement of i relative to j
  // Normal part unchanged by friction (no normal motion): Hertz force.
  EXPECT_NEAR(p.c.force.x, -p.f_cn(), 1e-9 * p.f_cn());
}

TEST(HertzMindlinTangential, TangentialDampingTable1) {
  // Reference: Table 1 damping c_t (6 mu_s m_ij F_cn sqrt(1 - d/d_max)/d_max)^{1/2} V_t,
  // added to the elastic part; the displacement is set first, then one call
  // with dt = 0 measures the force at that displacement and a new slip speed.
  Pair p(2e-3, 1e-5, {0, 1e-4, 0});
  auto model = make_model({{"damping", "coefficient"}, {"normal_damping", "0"},
                           {"tangential_damping", "0.5"}});
  const double d = 0.5 * p.max_slip();
  model.compute({&p.s, d / 1e-4}, p.c.batch());
  p.s.velocity[1] = {0, 0, 2e-4};  // new slip along z, displacement kept along y
  model.compute({&p.s, 0.0}, p.c.batch());
  const double m_ij = p.s.types[0].mass / 2, root = std::sqrt(0.5);
  const double elastic = 0.3 * p.f_cn() * (1 - 0.5 * root);
  const double eta = 0.5 * std::sqrt(6 * 0.3 * m_ij * p.f_cn() * root / p.max_slip());
  EXPECT_NEAR(p.c.force.y, elastic, 1e-9 * elastic);
  EXPECT_NEAR(p.c.force.z, eta * 2e-4, 1e-9 * eta * 2e-4);
}

TEST(HertzMindlinTangential, SlidingAtExactlyCoulomb) {
  // Reference: Coulomb, |F_t| = mu_s |F_cn| once d >= d_max, against the slip;
  // the stored displacement is held at d_max. Tolerance 1e-12 relative.
  Pair p(2e-3, 1e-5, {0, 0, -0.2});
  auto model = make_model();
  for (int step = 0; step < 5; ++step) model.compute({&p.s, 2 * p.max_slip() / 0.2}, p.c.batch());
  EXPECT_NEAR(p.c.force.z, -0.3 * p.f_cn(), 1e-12 * p.f_cn());
  EXPECT_NEAR(p.c.force.y, 0, 1e-15);
  EXPECT_NEAR(p.c.history[2], p.max_slip(), 1e-12 * p.max_slip());
}

TEST(HertzMindlinTangential, HistoryTurnsWithTheNormal) {
  // Reference: geometry. A stored displacement along y with n = x; the normal
  // then turns by 40 degrees in the x-y plane: the displacement must end in the
  // new tangent plane (d . n = 0) with its length kept.
  Pair p(2e-3, 1e-5);
  auto model = make_model();
  const double d = 0.2 * p.max_slip();
  p.c.history[1] = d;
  const double angle = 40 * pi / 180;
  p.c.normal = {std::cos(angle), std::sin(angle), 0};
  model.compute({&p.s, 1e-6}, p.c.batch());
  const Vec3 h{p.c.history[0], p.c.history[1], p.c.history[2]};
  EXPECT_NEAR(dot(h, p.c.normal), 0, 1e-15);
  EXPECT_NEAR(norm(h), d, 1e-12 * d);
  EXPECT_NEAR(dot(p.c.force - dot(p.c.force, p.c.normal) * p.c.normal, normalized(h)),
              -0.3 * p.f_cn() * (1 - std::pow(0.8, 1.5)), 1e-9 * p.f_cn());
}

TEST(HertzMindlinTangential, NormalForceOffCentreGivesTorque) {
  // Reference: torque_on_i = (C - x_i) x F, torque_on_j = (C - x_j) x (-F) for
  // a contact point off the line of centres (an ellipsoid's); at rest the force
  // is the Hertz normal force only.
  Pair p(2e-3, 1e-5);
  p.c.point = {1.9e-3, 0.4e-3, -0.7e-3};
  auto model = make_model();
  model.compute({&p.s, 1e-6}, p.c.batch());
  const Vec3 ti = cross(p.c.point - p.s.position[0], p.c.force);
  const Vec3 tj = cross(p.c.point - p.s.position[1], -p.c.force);
  EXPECT_GT(norm(ti), 1e-4 * p.f_cn());
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(p.c.torque_i[k], ti[k], 1e-12 * norm(ti));
    EXPECT_NEAR(p.c.torque_j[k], tj[k], 1e-12 * norm(ti));
  }
}

TEST(HertzMindlinTangential, RollingFrictionOpposesRelativeSpin) {
  // Reference: Table 1, |M_r| = mu_r |F_n| along -(w_i - w_j)/|w_i - w_j| on i
  // and the opposite on j; mu_r = 0.01 d_v (seed). R_c x F is removed first.
  const double r = 1.85e-3;
  Pair p(r, 1e-5, {}, seed_material(0.5, 0.01 * 2 * r));
  p.s.angular_velocity[0] = {0, 0.3, 0.4};
  p.s.angular_velocity[1] = {0, -0.3, 0.1};
  auto model = make_model({}, {p.m});
  model.compute({&p.s, 1e-7}, p.c.batch());
  const Vec3 roll_i = p.c.torque_i - cross(p.c.point - p.s.position[0], p.c.force);
  const Vec3 roll_j = p.c.torque_j - cross(p.c.point - p.s.position[1], -p.c.force);
  const Vec3 spin = normalized(Vec3{0, 0.6, 0.3});
  const double fn = std::abs(p.c.force.x), expected = 0.01 * 2 * r * fn;
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(roll_i[k], -expected * spin[k], 1e-9 * expected);
    EXPECT_NEAR(roll_j[k], expected * spin[k], 1e-9 * expected);
  }
}

TEST(HertzMindlinTangential, RollingFrictionNeverReversesSpin) {
  // Reference: one explicit step w += dt M / I with the returned torque must
  // not reverse the relative spin (it may stop it): a huge dt is limited.
  const double r = 1.85e-3;
  Pair p(r, 1e-5, {}, seed_material(0.5, 0.01 * 2 * r));
  p.s.angular_velocity[0] = {1e-3, 0, 0};  // spin about the normal: no slip
  auto model = make_model({}, {p.m});
  const double dt = 1.0, inertia = p.s.types[0].inertia.x;
  model.compute({&p.s, dt}, p.c.batch());
  const Vec3 roll_i = p.c.torque_i - cross(p.c.point - p.s.position[0], p.c.force);
  const Vec3 roll_j = p.c.torque_j - cross(p.c.point - p.s.position[1], -p.c.force);
  const Vec3 after = (p.s.angular_velocity[0] + dt / inertia * roll_i) -
                     (p.s.angular_velocity[1] + dt / inertia * roll_j);
  EXPECT_GE(dot(after, p.s.angular_velocity[0]), -1e-15);
  EXPECT_LT(norm(after), 1e-12);  // the limit stops it exactly
}

TEST(HertzMindlinTangential, ObliqueSpinningImpactOnlyDissipates) {
  // Reference: energy balance. An elastic (e = 1) sphere with mu_s = 0.3 hits
  // the floor at 45 degrees with backspin; friction may only remove kinetic
  // energy (translation + rotation), never add it: KE_after <= KE_before
  // (round-off margin 1e-9), and some is removed (sliding happened).
  const double r = 1.85e-3;
  ParticleStore s;
  s.types = {sphere_type("p", r, 950)};
  s.add(0, {0, 0, r}, {}, {0.5, 0, -0.5}, {0, -400, 0});
  const double m = s.types[0].mass, inertia = s.types[0].inertia.x;
  auto energy = [&] {
    return 0.5 * m * norm2(s.velocity[0]) + 0.5 * inertia * norm2(s.angular_velocity[0]);
  };
  const double before = energy(), dt = 1e-8;
  auto model = make_model({}, {seed_material(1.0)});
  OneContact c;
  c.j = 0;
  for (int n = 0; n < 200000; ++n) {  // velocity Verlet, spin by explicit halves
    auto kick = [&] {
      if (!c.from_floor(s)) { c.force = c.torque_i = {}; return; }
      model.compute({&s, dt}, c.batch(true));
    };
    kick();
    s.velocity[0] += 0.5 * dt / m * c.force;
    s.angular_velocity[0] += 0.5 * dt / inertia * c.torque_i;
    s.position[0] += dt * s.velocity[0];
    kick();
    s.velocity[0] += 0.5 * dt / m * c.force;
    s.angular_velocity[0] += 0.5 * dt / inertia * c.torque_i;
    if (c.overlap <= 0 && s.velocity[0].z > 0) break;
  }
  EXPECT_GT(s.velocity[0].z, 0);  // it rebounded
  EXPECT_LE(energy(), before * (1 + 1e-9));
  EXPECT_LT(energy(), 0.999 * before);
}

TEST(HertzMindlinTangential, TimeStepLimitForSeedEllipsoids) {
  // Independent computation of the seed case (Table 2): 1.682 x 5.5 x 5.5 mm,
  // rho = 950, E = 1e7 Pa, nu = 0.3, impact speed 1 m/s. R* from the largest radius of
  // curvature b^2/a of each body (R* = that / 2 for a pair), Johnson's
  // t_c = 2.87 (m*^2/(R* E*^2 v))^{1/5} (his constant rounded: tolerance 0.2 %);
  // Rayleigh t_R = pi a sqrt(rho/G)/(0.1631 nu + 0.8766) with a = 0.841 mm.
  const double a = 0.841e-3, b = 2.75e-3;
  ParticleStore s;
  s.types = {hand_made_type("plastic", a, b, b, 950)};
  auto model = make_model();
  const auto limit = model.time_step_limit(s, 1.0);
  // Two particles approach at twice the impact speed: t_c at 2 m/s. With
  // e = 0.5, 50 steps per contact meet the restitution within 1 %.
  const double mass = 950 * 4.0 / 3.0 * pi * a * b * b, e_star = 1e7 / (2 * 0.91), approach = 2;
  const double t_c = 2.87 * std::pow((mass / 2) * (mass / 2) / (b * b / a / 2 * e_star * e_star * approach), 0.2);
  const double t_r = pi * a * std::sqrt(950 / (1e7 / 2.6)) / (0.1631 * 0.3 + 0.8766);
  EXPECT_NEAR(limit.hard_limit, t_c / 3, 0.002 * t_c / 3);
  EXPECT_NEAR(limit.recommended, std::min(t_c / 50, 0.3 * t_r), 0.002 * limit.recommended);
  EXPECT_NEAR(limit.contact_time, t_c, 0.002 * t_c);
  EXPECT_EQ(limit.contact_pair, "plastic-plastic");
  ASSERT_FALSE(limit.restitution_error.empty());
  EXPECT_GT(limit.hard_limit, 3.696e-5);  // the seed's own time step passes
  EXPECT_GT(t_c, 1e-4);                  // a few 1e-4 s
  EXPECT_LT(t_c, 1e-3);
  EXPECT_THROW(model.time_step_limit(s, 0.0), std::invalid_argument);
}

TEST(HertzMindlinTangential, BadMaterialNamesSectionKeyAndBound) {
  // The model checks what it is given against its own declaration (one
  // bound per value): E > 0, nu in (-1, 0.5], e in [0.001, 1].
  Material bad = seed_material();
  bad.youngs_modulus = -1;
  try {
    make_model({}, {bad});
    FAIL() << "a negative Young's modulus was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("[type.t0] youngs_modulus = -1"), std::string::npos) << e.what();
  }
  Material soft = seed_material();
  soft.poisson_ratio = 0.5;  // incompressible: the bound's end, accepted
  EXPECT_NO_THROW(make_model({}, {soft}));
  soft.poisson_ratio = -1;
  EXPECT_THROW(make_model({}, {soft}), std::invalid_argument);
  EXPECT_THROW(make_model({}, {seed_material(0.0)}), std::invalid_argument);
  EXPECT_NO_THROW(make_model({}, {seed_material(0.001)}));
  // A store with more types than materials is refused, not read past.
  Pair p(2e-3, 1e-5);
  p.s.types.push_back(p.s.types[0]);
  auto model = make_model();
  EXPECT_THROW(model.compute({&p.s, 1e-6}, p.c.batch()), InputError);
}

TEST(HertzMindlinTangential, LoadsByName) {
  // The built plugin, loaded as a run file would: history of 3 doubles.
  auto model = ovoid::testing::make_plugin<ContactModel>("contact", "hertz-mindlin");
  ASSERT_TRUE(model);
  EXPECT_EQ(model->history_width(), 3);
  Pair p(2e-3, 1e-5);
  give_materials_as<HertzMindlin>(*model, {p.m});
  model->compute({&p.s, 1e-6}, p.c.batch());
  EXPECT_NEAR(p.c.force.x, -p.f_cn(), 1e-12 * p.f_cn());
  EXPECT_ANY_THROW(ovoid::testing::make_plugin<ContactModel>("contact", "hertz-mindlin",
                                                             {{"damping", "viscous"}}));
}

}  // namespace
