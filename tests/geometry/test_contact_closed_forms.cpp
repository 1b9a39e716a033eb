// Closed-form contact geometry: spheres, spheroids, planes, support points
// and surface curvatures, against analytic values and brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "brute_force.hpp"
#include "ovoid/contact_geometry.hpp"
#include "random_pairs.hpp"

namespace ovoid::geometry {
namespace {

constexpr double kMm = 1e-3;  // m

Ellipsoid sphere(Vec3 centre, double radius, Quat q = {}) { return {centre, q, radius, radius, radius}; }

// Two spheres, radii 1 and 2 mm, centres 2.9 mm apart along (1, 2, 2)/3.
// Analytic: overlap 0.1 mm, R* = ra rb / (ra + rb) = 2/3 mm, contact point
// at ca + (ra - overlap/2) n. Tolerance 1e-15 m (round-off).
TEST(ClosedForms, SphereSphere) {
  const Vec3 n{1.0 / 3, 2.0 / 3, 2.0 / 3}, ca{0.1, 0.2, 0.3};
  const ContactGeometry g = sphere_sphere(ca, 1 * kMm, ca + 2.9 * kMm * n, 2 * kMm);
  EXPECT_TRUE(g.touching);
  EXPECT_NEAR(g.overlap, 0.1 * kMm, 1e-15);
  EXPECT_NEAR(g.r_star, 2.0 / 3 * kMm, 1e-15);
  EXPECT_LE(norm(g.normal - n), 1e-15);
  EXPECT_LE(norm(g.point - (ca + 0.95 * kMm * n)), 1e-15);
  EXPECT_FALSE(sphere_sphere(ca, 1 * kMm, ca + 3.01 * kMm * n, 2 * kMm).touching);
  // Coincident centres: a defined unit normal, overlap ra + rb.
  const ContactGeometry c = sphere_sphere(ca, 1 * kMm, ca, 2 * kMm);
  EXPECT_NEAR(norm(c.normal), 1.0, 1e-15);
  EXPECT_NEAR(c.overlap, 3 * kMm, 1e-15);
}

// Spheres through the general Perram-Wertheim routine (random radii,
// orientations, overlaps 1e-4..0.1 R, also coincident centres) agree with
// sphere_sphere: overlap and R* to 1e-10 relative, normal and points to
// 1e-10 R. Equal spheres: R* = R/2 (Hertz).
TEST(ClosedForms, GeneralRoutineMatchesSphereSphere) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int k = 0; k < 500; ++k) {
    const double ra = (0.5 + u(rng)) * kMm, rb = (0.5 + u(rng)) * kMm;
    const double overlap = std::pow(10.0, -4 + 3 * u(rng)) * std::min(ra, rb);
    const Vec3 ca{u(rng), u(rng), u(rng)};
    const Vec3 cb = k == 0 ? ca : ca + (ra + rb - overlap) * testing::random_direction(rng);
    const Ellipsoid A = sphere(ca, ra, k == 0 ? Quat{} : brute::random_rotation(rng));
    const Ellipsoid B = sphere(cb, rb, k == 0 ? Quat{} : brute::random_rotation(rng));
    const ContactGeometry s = sphere_sphere(ca, ra, cb, rb), g = ellipsoid_ellipsoid(A, B);
    SCOPED_TRACE(k);
    EXPECT_TRUE(g.touching && g.converged);
    EXPECT_NEAR(g.overlap / s.overlap, 1.0, 1e-10);
    EXPECT_NEAR(g.r_star / s.r_star, 1.0, 1e-10);
    EXPECT_LE(norm(g.normal - s.normal), 1e-10);
    EXPECT_LE(norm(g.point - s.point), 1e-10 * ra);
    EXPECT_LE(norm(g.deepest_a - s.deepest_a), 1e-10 * ra);
    EXPECT_LE(norm(g.deepest_b - s.deepest_b), 1e-10 * ra);
    if (k > 0) {  // F = 0 for every lambda when the centres coincide
      EXPECT_NEAR(g.lambda, s.lambda, 1e-9);
    }
  }
  const ContactGeometry e = ellipsoid_ellipsoid(sphere({}, kMm), sphere({1.9 * kMm, 0, 0}, kMm));
  EXPECT_NEAR(e.r_star, 0.5 * kMm, 1e-12 * kMm);
}

// Identical spheroids (a along the body x' axis, b = c), rotated as a whole
// by a random rotation (the result must not depend on it). Analytic Hertz
// R* = 1 / sqrt(det(K1 + K2)) from the spheroid's curvature radii:
//   pole: b^2/a (both directions)                -> R* = b^2 / (2a)
//   equator: a^2/b along the axis, b around it    -> side by side, axes
//   parallel: R* = a / 2; axes crossed at 90 deg: R* = a^2 b / (a^2 + b^2).
// Overlap 2a - d (poles) or 2b - d (sides). Tolerance 1e-10 relative.
struct SpheroidCase {
  double a, b;
  Vec3 offset;      // centre of B relative to A, in the rotated frame, per unit length
  bool crossed;     // B's axis along z' instead of x'
  double r_star;    // analytic
  double overlap;   // analytic
};

TEST(ClosedForms, SpheroidsPoleAndSide) {
  std::mt19937_64 rng(17);
  const double a = 3 * kMm, b = 1 * kMm, d = 0.01 * kMm;  // prolate
  const double p = 1 * kMm, o = 0.1 * kMm;               // oblate disc: a = b = p, c = o
  const SpheroidCase cases[] = {
      {a, b, {2 * a - d, 0, 0}, false, b * b / (2 * a), d},
      {a, b, {0, 2 * b - d, 0}, false, a / 2, d},
      {a, b, {0, 2 * b - d, 0}, true, a * a * b / (a * a + b * b), d},
      {o, p, {2 * o - d, 0, 0}, false, p * p / (2 * o), d},  // discs face to face
  };
  for (const SpheroidCase& c : cases) {
    for (int k = 0; k < 20; ++k) {
      const Quat q = k == 0 ? Quat{} : brute::random_rotation(rng);
      const Quat cross90 = axis_angle({0, 1, 0}, 0.5 * 3.14159265358979323846);
      const Ellipsoid A{{}, q, c.a, c.b, c.b};
      const Ellipsoid B{rotate(q, c.offset), c.crossed ? q * cross90 : q, c.a, c.b, c.b};
      const ContactGeometry g = ellipsoid_ellipsoid(A, B);
      EXPECT_TRUE(g.touching && g.converged);
      EXPECT_NEAR(g.r_star / c.r_star, 1.0, 1e-10);
      EXPECT_NEAR(g.overlap / c.overlap, 1.0, 1e-10);
      EXPECT_LE(norm(g.point - 0.5 * B.centre), 1e-10 * kMm);  // symmetric: midway
    }
  }
}

// Sphere (R = 1 mm) 0.05 mm into a plane: R* = R (Hertz, flat body),
// overlap 0.05 mm, contact point midway between the sphere's lowest point and
// the plane. Tolerance 1e-15 m.
TEST(ClosedForms, SpherePlane) {
  const Vec3 m = normalized(Vec3{1, -2, 3}), p0{0.2, 0.1, -0.3};
  const Vec3 centre = p0 + 0.95 * kMm * m;
  const ContactGeometry g = ellipsoid_plane(sphere(centre, kMm), p0, m);
  EXPECT_TRUE(g.touching);
  EXPECT_NEAR(g.overlap, 0.05 * kMm, 1e-15);
  EXPECT_NEAR(g.r_star, kMm, 1e-15);
  EXPECT_LE(norm(g.normal + m), 1e-15);
  EXPECT_LE(norm(g.point - (p0 - 0.025 * kMm * m)), 1e-15);
}

// Random ellipsoids (aspect 0.1-10) against a plane. References: overlap =
// depth of the lowest surface point found by dense search (1e-9 of the size);
// R* = 1 / sqrt(k1 k2) from finite-difference normal curvatures at that point
// (2e-3 relative) and from principal_curvatures (1e-10 relative).
TEST(ClosedForms, EllipsoidPlaneMatchesBruteForce) {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Vec3 m = normalized(Vec3{0.3, 0.2, 1.0}), p0{0, 0, 0};
  for (int k = 0; k < 100; ++k) {
    Ellipsoid A = testing::random_body(rng, kMm);
    const double h = brute::support_h(A, m);
    A.centre = p0 + (h - 0.1 * u(rng) * testing::smallest_semi_axis(A)) * m;
    const ContactGeometry g = ellipsoid_plane(A, p0, m);
    const Vec3 low = brute::support_by_search(A, -m);
    EXPECT_NEAR(g.overlap, -dot(low - p0, m), 1e-9 * kMm);
    EXPECT_EQ(g.touching, g.overlap > 0);
    EXPECT_LE(norm(g.deepest_a - low), 1e-6 * kMm);
    EXPECT_NEAR(dot(g.deepest_b - p0, m), 0.0, 1e-15);
    EXPECT_LE(norm(g.point - 0.5 * (g.deepest_a + g.deepest_b)), 1e-15);
    double k1, k2;
    Vec3 d1, d2;
    principal_curvatures(A, g.deepest_a, k1, k2, d1, d2);
    EXPECT_NEAR(g.r_star * std::sqrt(k1 * k2), 1.0, 1e-10);
    const Vec3 t1 = normalized(cross(m, Vec3{1, 0, 0})), t2 = cross(m, t1);
    const double n11 = brute::normal_curvature_numeric(A, low, t1);
    const double n22 = brute::normal_curvature_numeric(A, low, t2);
    const double n12 = brute::normal_curvature_numeric(A, low, normalized(t1 + t2)) - 0.5 * (n11 + n22);
    EXPECT_NEAR(g.r_star / (1.0 / std::sqrt(n11 * n22 - n12 * n12)), 1.0, 2e-3);
  }
}

// support_point vs dense search over the surface (1e-6 of the size: the
// search argmax is flat to second order), for random bodies and directions.
TEST(ClosedForms, SupportPointMatchesSearch) {
  std::mt19937_64 rng(29);
  for (int k = 0; k < 100; ++k) {
    Ellipsoid A = testing::random_body(rng, kMm);
    A.centre = {1, 2, 3};
    const Vec3 d = testing::random_direction(rng);
    EXPECT_LE(norm(support_point(A, d) - brute::support_by_search(A, d)), 1e-6 * kMm);
    EXPECT_NEAR(dot(support_point(A, d) - A.centre, d), brute::support_h(A, d), 1e-15);
  }
}

// principal_curvatures at random points of random triaxial ellipsoids.
// References: Gaussian curvature K = 1 / ((abc)^2 (x^2/a^4 + y^2/b^4 +
// z^2/c^4)^2) and mean curvature |H| = |x^2 + y^2 + z^2 - a^2 - b^2 - c^2| /
// (2 (abc)^2 (x^2/a^4 + y^2/b^4 + z^2/c^4)^(3/2)) (body frame; e.g. Weisstein,
// MathWorld "Ellipsoid"), 1e-10 relative; normal curvatures along dir1, dir2
// by finite differences on the surface, 2e-3 relative; the directions
// orthonormal and tangent (1e-12). Prolate pole: k1 = k2 = a/b^2.
TEST(ClosedForms, PrincipalCurvatures) {
  std::mt19937_64 rng(31);
  for (int k = 0; k < 200; ++k) {
    Ellipsoid A = testing::random_body(rng, kMm);
    A.centre = {0.5, -0.5, 0.25};
    const Vec3 u = testing::random_direction(rng);
    const Vec3 x = brute::surface_point(A, u);
    double k1, k2;
    Vec3 d1, d2;
    principal_curvatures(A, x, k1, k2, d1, d2);
    const Vec3 pb = rotate_inverse(A.orientation, x - A.centre);
    const double a2 = A.a * A.a, b2 = A.b * A.b, c2 = A.c * A.c;
    const double s = pb.x * pb.x / (a2 * a2) + pb.y * pb.y / (b2 * b2) + pb.z * pb.z / (c2 * c2);
    const double abc2 = a2 * b2 * c2;
    const double gauss = 1.0 / (abc2 * s * s);
    const double mean = std::fabs(norm2(pb) - a2 - b2 - c2) / (2 * abc2 * std::pow(s, 1.5));
    EXPECT_GE(k1, k2);
    EXPECT_NEAR(k1 * k2 / gauss, 1.0, 1e-10);
    EXPECT_NEAR(0.5 * (k1 + k2) / mean, 1.0, 1e-10);
    EXPECT_NEAR(brute::normal_curvature_numeric(A, x, d1) / k1, 1.0, 2e-3);
    EXPECT_NEAR(brute::normal_curvature_numeric(A, x, d2) / k2, 1.0, 2e-3);
    const Vec3 n = brute::outward_normal(A, x);
    EXPECT_NEAR(dot(d1, d2), 0.0, 1e-12);
    EXPECT_NEAR(dot(d1, n), 0.0, 1e-12);
    EXPECT_NEAR(dot(d2, n), 0.0, 1e-12);
    EXPECT_NEAR(norm(d1), 1.0, 1e-12);
  }
  const Ellipsoid P{{}, {}, 2 * kMm, kMm, kMm};
  double k1, k2;
  Vec3 d1, d2;
  principal_curvatures(P, {2 * kMm, 0, 0}, k1, k2, d1, d2);
  EXPECT_NEAR(k1, 2 * kMm / (kMm * kMm), 1e-9 / kMm);
  EXPECT_NEAR(k2, 2 * kMm / (kMm * kMm), 1e-9 / kMm);
}

}  // namespace
}  // namespace ovoid::geometry
