// An ellipsoid against a cylindrical wall (geometry/cylinder_contact.hpp).
// References: closed forms for bodies aligned with the cylinder (the deepest
// point is the end of a semi-axis), the sphere's Hertz radius with a
// concave or convex cylinder, 1/sqrt((1/r)(1/r -+ 1/R)), and brute force:
// the largest (inside) or smallest (outside) distance from the axis over
// the surface, minimised over directions by brute::minimise_on_sphere,
// which calls none of the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "brute_force.hpp"
#include "geometry/cylinder_contact.hpp"
#include "random_pairs.hpp"

using namespace ovoid;
using namespace ovoid::geometry;

namespace {
CylinderWall column(double radius, bool inside) { return {{0, 0, 0}, {0, 0, 1}, radius, inside}; }
double rho(const CylinderWall& w, Vec3 x) {
  const Vec3 r = x - w.axis_point;
  return norm(r - dot(r, w.axis) * w.axis);
}
}  // namespace

TEST(CylinderContact, AlignedBodyTouchesWithTheEndOfItsSemiAxis) {
  // Semi-axis a = 2 mm along x, centre 9 mm from a vertical axis: inside a
  // 10.5 mm bore the overlap is 9 + 2 - 10.5 = 0.5 mm, at (11, 0, 0) mm.
  const Ellipsoid A{{9e-3, 0, 0.1}, {1, 0, 0, 0}, 2e-3, 1e-3, 1.5e-3};
  const ContactGeometry in = ellipsoid_cylinder(A, column(10.5e-3, true));
  EXPECT_TRUE(in.touching);
  EXPECT_NEAR(in.overlap, 0.5e-3, 1e-15);
  EXPECT_NEAR(in.deepest_a.x, 11e-3, 1e-15);
  EXPECT_NEAR(in.normal.x, 1, 1e-15);  // from the particle into the wall
  // Around a 7.5 mm tube: 7.5 - (9 - 2) = 0.5 mm, at (7, 0, 0) mm.
  const ContactGeometry out = ellipsoid_cylinder(A, column(7.5e-3, false));
  EXPECT_NEAR(out.overlap, 0.5e-3, 1e-15);
  EXPECT_NEAR(out.deepest_a.x, 7e-3, 1e-15);
  EXPECT_NEAR(out.normal.x, -1, 1e-15);
}

TEST(CylinderContact, BodyOnTheAxisReachesWithItsLongestCrossSemiAxis) {
  // Centred on the axis (every direction across it is a maximum of the
  // sphere's distance, the secular equation's hard case): the farthest
  // point is the end of the longest semi-axis across the axis, b = 3 mm.
  const Ellipsoid A{{0, 0, 0}, {1, 0, 0, 0}, 1e-3, 3e-3, 5e-3};
  const ContactGeometry g = ellipsoid_cylinder(A, column(2.5e-3, true));
  EXPECT_NEAR(g.overlap, 0.5e-3, 1e-15);
  EXPECT_NEAR(std::abs(g.deepest_a.y), 3e-3, 1e-15);
}

TEST(CylinderContact, SphereHertzRadiusWithTheWallsCurvature) {
  const double r = 1e-3, R = 10e-3;
  const Ellipsoid ball{{R - 0.9 * r, 0, 0}, {1, 0, 0, 0}, r, r, r};
  const ContactGeometry in = sphere_cylinder(ball.centre, r, column(R, true));
  EXPECT_NEAR(in.overlap, 0.1 * r, 1e-15);
  EXPECT_NEAR(in.r_star, 1 / std::sqrt((1 / r) * (1 / r - 1 / R)), 1e-12 * r);
  // The ellipsoid path for a ball agrees with the sphere's.
  const ContactGeometry e = ellipsoid_cylinder(ball, column(R, true));
  EXPECT_NEAR(e.overlap, in.overlap, 1e-15);
  EXPECT_NEAR(e.r_star, in.r_star, 1e-9 * r);
  const Ellipsoid outside{{R + 0.9 * r, 0, 0}, {1, 0, 0, 0}, r, r, r};
  const ContactGeometry out = ellipsoid_cylinder(outside, column(R, false));
  EXPECT_NEAR(out.overlap, 0.1 * r, 1e-15);
  EXPECT_NEAR(out.r_star, 1 / std::sqrt((1 / r) * (1 / r + 1 / R)), 1e-9 * r);
}

TEST(CylinderContact, RandomBodiesAgainstBruteForce) {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int n = 0; n < 60; ++n) {
    const bool inside = n % 2 == 0;
    Ellipsoid A = geometry::testing::random_body(rng, 1e-3);
    const double reach = std::max({A.a, A.b, A.c});
    const double R = (inside ? 3 : 1) * reach * (1 + 4 * u(rng));
    const CylinderWall w{{1e-3 * u(rng), -2e-3 * u(rng), 0.3}, normalized(Vec3{0.2 * u(rng), 0.1, 1}), R, inside};
    // A centre near the wall, on the particles' side, half the body's
    // reach along the radius from the wall: it touches.
    Vec3 radial = cross(w.axis, geometry::testing::random_direction(rng));
    radial = radial / norm(radial);
    const double h = brute::support_h(A, radial);
    const double from_axis = inside ? R - 0.5 * h : R + 0.5 * h;
    A.centre = w.axis_point + 0.01 * w.axis + from_axis * radial;
    const ContactGeometry g = ellipsoid_cylinder(A, w);
    const auto best = brute::minimise_on_sphere(
        [&](Vec3 d) { return (inside ? -1 : 1) * rho(w, brute::surface_point(A, d)); });
    const double extreme = inside ? -best.value : best.value;
    const double expected = inside ? extreme - R : R - extreme;
    ASSERT_TRUE(g.touching) << n;
    EXPECT_NEAR(g.overlap, expected, 1e-9 * reach) << n << (inside ? " inside" : " outside");
    // The deepest point is on the surface, at that distance from the axis.
    EXPECT_NEAR(brute::implicit(A, g.deepest_a), 1, 1e-9) << n;
    EXPECT_NEAR(rho(w, g.deepest_a), extreme, 1e-9 * reach) << n;
    // The normal is radial there, and the surface's normal along it.
    const Vec3 outward = brute::outward_normal(A, g.deepest_a);
    EXPECT_NEAR(dot(outward, g.normal), 1, 1e-9) << n;
    EXPECT_NEAR(dot(g.normal, w.axis), 0, 1e-12) << n;
  }
}

TEST(CylinderContact, WideCylinderIsAPlane) {
  // R = 1 km against a 1 mm body: the plane through the nearest wall
  // point, within (body / R) of the flat Hertz radius.
  std::mt19937_64 rng(7);
  Ellipsoid A = geometry::testing::random_body(rng, 1e-3);
  const double R = 1e3;
  A.centre = {R - 0.5 * brute::support_h(A, {1, 0, 0}), 0, 0};
  const ContactGeometry c = ellipsoid_cylinder(A, column(R, true));
  const ContactGeometry p = ellipsoid_plane(A, {R, 0, 0}, {-1, 0, 0});
  ASSERT_TRUE(c.touching);
  EXPECT_NEAR(c.overlap, p.overlap, 1e-6 * A.a);  // the wall's sagitta over the body: y^2 / 2R
  EXPECT_NEAR(c.r_star, p.r_star, 1e-5 * p.r_star);
}

TEST(CylinderContact, GapAndTangentPlane) {
  const CylinderWall w = column(2.0, true);
  EXPECT_DOUBLE_EQ(cylinder_gap(w, {1.5, 0, 7}), 0.5);
  EXPECT_DOUBLE_EQ(cylinder_gap(column(2.0, false), {3, 0, 7}), 1.0);
  Vec3 point, normal;
  cylinder_tangent_plane(w, {0, 1.5, 7}, point, normal);
  EXPECT_NEAR(norm(point - Vec3{0, 2, 7}), 0, 1e-15);
  EXPECT_NEAR(norm(normal - Vec3{0, -1, 0}), 0, 1e-15);
}
