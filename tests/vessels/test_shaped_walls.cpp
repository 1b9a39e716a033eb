// Cylinder and plane walls in whole scenes ([cylinder.NAME], [plane.NAME],
// sim/shaped_walls.cpp). References: Hertz's static overlap of a sphere
// resting in a drum, delta = (3 m g / (4 E* sqrt(R*)))^(2/3), E* =
// E / (1 - nu^2) against a rigid wall and R* = 1 / sqrt((1/r)(1/r - 1/R))
// (the drum's concave curvature); the tilt of a lentil at rest on a ramp,
// from the balance of the torques on it; a bed of ellipsoids poured into a
// column stays inside it; bad cylinder and plane sections are refused
// with exit status 2.
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "stability_support.hpp"

using namespace ovoid;

namespace {
double from_axis(Vec3 x, Vec3 point, Vec3 axis) {
  const Vec3 r = x - point;
  return norm(r - dot(r, axis) * axis);
}

// A glass bead dropped into a horizontal drum (axis along x) on a rigid
// wall material; the box's x faces close the drum's ends.
const char* kDrum = R"([run]
dt = auto
end_time = 0.4
gravity = 0, 0, -9.81
[domain]
lo = 0, 0, 0
hi = 0.01, 0.04, 0.04
walls = x-, x+
[cylinder.drum]
axis_point = 0, 0.02, 0.02
axis = 1, 0, 0
radius = 0.019
[wall.drum]
rigid = true
[type.glass]
semi_axes = 0.001, 0.001, 0.001
density = 2500
youngs_modulus = 1e7
poisson_ratio = 0.3
restitution = 0.3
[particle.bead]
type = glass
position = 0.005, 0.02, 0.012
[contact]
model = hertz-mindlin
)";

// 100 ellipsoids poured into a vertical column of radius 12 mm standing in a
// 30 mm square box (the box's corners are outside the column).
const char* kColumn = R"([run]
dt = auto
end_time = 0.25
seed = 4
[domain]
lo = 0, 0, 0
hi = 0.03, 0.03, 0.06
walls = z-, z+
[cylinder.column]
axis_point = 0.015, 0.015, 0
axis = 0, 0, 1
radius = 0.012
[type.lentil]
semi_axes = 0.0008, 0.0016, 0.0016
density = 1200
youngs_modulus = 1e7
poisson_ratio = 0.3
restitution = 0.5
friction = 0.3
[insert.pour]
type = lentil
count = 100
region_lo = 0.009, 0.009, 0.004
region_hi = 0.021, 0.021, 0.055
velocity = 0.3, -0.2, -0.5
velocity_spread = 0.3
[contact]
model = hertz-mindlin
)";
// A lentil let go just above a ramp 10 degrees from level, its short axis
// 10 degrees from the ramp's normal ([plane.ramp];
// the box's floor is open below it), friction enough to hold it.
const char* kRamp = R"([run]
dt = auto
end_time = 0.6
wall_loads = ramp
[domain]
lo = 0, 0, 0
hi = 0.04, 0.02, 0.03
walls = none
[plane.ramp]
point = 0.02, 0.01, 0.01
normal = -0.17364817766693033, 0, 0.984807753012208
[type.lentil]
semi_axes = 0.0008, 0.0024, 0.0024
density = 1200
youngs_modulus = 1e7
poisson_ratio = 0.3
restitution = 0.3
friction = 0.8
rolling_friction_dv = 0.01
[particle.one]
type = lentil
position = 0.02, 0.01, 0.0112
orientation = 0.6755902076156602, 0, -0.7372773368101241, 0
[contact]
model = hertz-mindlin
)";
}  // namespace

TEST(PlaneWalls, LentilSettlesFlatOnATiltedPlane) {
  // Reference, at rest: friction holds it on the ramp with m g sin(theta),
  // acting a below the centre; the normal force balances that torque by
  // acting off the centre's foot, which tilts the lentil by phi with
  // (b^2/a - a) phi = a tan(theta), give or take the rolling resistance's
  // mu_r (its torque mu_r N). And its centre is a (less an overlap) above.
  auto sim = stability::build_scene(kRamp);
  sim->advance(static_cast<std::uint64_t>(0.6 / sim->state().dt));
  const Vec3 n{-0.17364817766693033, 0, 0.984807753012208};
  const Vec3 short_axis = rotate(sim->state().particles.orientation[0], Vec3{1, 0, 0});
  const double a = 0.0008, b = 0.0024, d_v = 2 * std::cbrt(a * b * b), mu_r = 0.01 * d_v;
  const double lever = b * b / a - a, tan_theta = std::tan(10 * M_PI / 180);
  const double tilt = std::acos(std::min(1.0, std::abs(dot(short_axis, n))));
  EXPECT_GT(tilt, (a * tan_theta - mu_r) / lever - 1e-3);
  EXPECT_LT(tilt, (a * tan_theta + mu_r) / lever + 1e-3);
  const double height = dot(sim->state().particles.position[0] - Vec3{0.02, 0.01, 0.01}, n);
  EXPECT_NEAR(height, 0.0008, 0.01 * 0.0008);
  EXPECT_LT(norm(sim->state().particles.velocity[0]), 1e-4);
  // The ramp bears the whole weight: the load the particle puts on it is
  // m g straight down, and its torque about the ramp's point is the
  // weight's moment about it (within the last bounce's remains, 1e-4).
  sim->compute_monitors();
  const Figures& f = sim->record().monitors;
  const double m = sim->state().particles.types[0].mass, g = 9.81;
  const Vec3 weight{0, 0, -m * g};
  const Vec3 moment = cross(sim->state().particles.position[0] - Vec3{0.02, 0.01, 0.01}, weight);
  const char* axes[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    ASSERT_NE(f.find(std::string("load.ramp.force_") + axes[k]), nullptr);
    EXPECT_NEAR(f.find(std::string("load.ramp.force_") + axes[k])->value, weight[k], 1e-4 * m * g) << axes[k];
    EXPECT_NEAR(f.find(std::string("load.ramp.torque_") + axes[k])->value, moment[k], 1e-4 * m * g * 0.0024) << axes[k];
  }
  // A checkpoint carries the last step's load: restored, the monitors agree.
  std::stringstream saved;
  sim->save(saved);
  auto again = stability::build_scene(kRamp);
  again->restore(saved);
  again->compute_monitors();
  EXPECT_EQ(again->record().monitors.find("load.ramp.force_z")->value, f.find("load.ramp.force_z")->value);
}

TEST(CylinderWalls, SphereRestsInADrumWithHertzsOverlap) {
  auto sim = stability::build_scene(kDrum);
  sim->advance(static_cast<std::uint64_t>(0.4 / sim->state().dt));
  const Vec3 x = sim->state().particles.position[0];
  const double r = 1e-3, R = 0.019, E_star = 1e7 / (1 - 0.3 * 0.3);
  const double m = 2500 * 4.0 / 3.0 * M_PI * r * r * r;
  const double r_star = 1 / std::sqrt((1 / r) * (1 / r - 1 / R));
  const double delta = std::pow(3 * m * 9.81 / (4 * E_star * std::sqrt(r_star)), 2.0 / 3.0);
  // At the bottom of the drum, straight below the axis, at rest.
  EXPECT_NEAR(x.y, 0.02, 1e-9);
  EXPECT_LT(norm(sim->state().particles.velocity[0]), 1e-5);
  const double overlap = r - (R - from_axis(x, {0, 0.02, 0.02}, {1, 0, 0}));
  // 0.2 %: a flat wall's R* = r would make it 0.9 % larger.
  EXPECT_NEAR(overlap, delta, 0.002 * delta) << "Hertz overlap " << delta << " m";
  std::printf("overlap %.6g m, Hertz %.6g m\n", overlap, delta);
  EXPECT_EQ(sim->record().contact_stats.wall_contacts, 1u);
}

TEST(CylinderWalls, PouredEllipsoidsStayInTheColumn) {
  auto sim = stability::build_scene(kColumn);
  sim->advance(static_cast<std::uint64_t>(0.25 / sim->state().dt));
  ASSERT_EQ(sim->state().particles.size(), 100u);
  EXPECT_GT(sim->record().contact_stats.wall_contacts, 20u);
  double worst = 0;  // how far a surface reaches beyond the column, m
  for (std::size_t i = 0; i < sim->state().particles.size(); ++i) {
    const double rho = from_axis(sim->state().particles.position[i], {0.015, 0.015, 0}, {0, 0, 1});
    worst = std::max(worst, rho + 0.0008 - 0.012);  // the smallest semi-axis reaches at least this far
  }
  EXPECT_LT(worst, 0.05 * 0.0008);  // at most a small contact overlap
}

TEST(CylinderWalls, BadSectionsAreRefused) {
  const std::string base = kColumn;
  struct Case { std::string text, message; };
  const Case cases[] = {
      {base + "[cylinder.pipe]\naxis_point = 0,0,0\naxis = 0,0,0\nradius = 0.01\n", "[cylinder.pipe] axis"},
      {base + "[cylinder.pipe]\naxis_point = 0,0,0\naxis = 0,0,1\nradius = -1\n", "[cylinder.pipe] radius"},
      {base + "[plane.z-]\npoint = 0,0,0\nnormal = 0,0,1\n", "wall 'z-' is given twice"},
      {base + "[cylinder.pipe]\naxis_point = 0,0,0\naxis = 0,0,1\nradius = 0.01\nside = around\n", "side"},
      {base + "[wall.pipe]\nrigid = true\n", "'pipe' is not a wall of this box"},
      {std::string(kColumn).replace(0, 5, "[run]\nwall_loads = column, floor"), "'floor' is not a wall of this scene"},
  };
  for (const Case& c : cases) {
    const stability::RunResult r = stability::run_text(c.text);
    EXPECT_EQ(r.status, 2) << c.message << "\n" << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
  }
}
