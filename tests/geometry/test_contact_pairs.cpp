// Ellipsoid-ellipsoid contact geometry against independent brute force, on
// random pairs with aspect ratios 0.1-10 (fixed seeds), plus robustness.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "brute_force.hpp"
#include "ovoid/contact_geometry.hpp"
#include "random_pairs.hpp"

namespace ovoid::geometry {
namespace {

using testing::place;
using testing::random_body;
using testing::random_direction;
using testing::smallest_semi_axis;

constexpr double kSize = 1e-3;  // volume-equivalent radius, m (a millimetre particle)

double angle_between(Vec3 a, Vec3 b) { return std::atan2(norm(cross(a, b)), dot(a, b)); }

// Overlap, normal, contact point, deepest points and R* of 300 random
// touching pairs, overlap 0-10 % of the smallest semi-axis c.
// References (none calls the code under test):
//  - penetration depth PD = min over unit n of h_A(n) + h_B(-n) - r.n (grid +
//    compass search); the code's overlap is delta(n_PW) >= PD, and the two
//    agree to second order in delta: tolerance 0.25 (delta/c) delta (observed
//    max 0.13 (delta/c) delta). Normal vs the PD normal: 0.8 delta/c rad
//    (observed max 0.42 delta/c).
//  - contact point vs the midpoint of the geometric-potential deepest points
//    (min over A's surface of B's implicit function, and vice versa): along n
//    within 0.25 (delta/c) delta (observed 0.08); tangentially the deepest
//    point is only defined to O(delta sqrt(R*/c)) (observed 1.43 of that),
//    tolerance 2.5 of it.
//  - the code's deepest points lie on their surfaces (implicit = 1 to 1e-12)
//    with outward normals +-n (1e-9 rad): the support-point definition.
//  - R* vs finite-difference normal curvatures of both surfaces at the
//    deepest points: 2e-3 relative (finite-difference error ~1e-4).
TEST(EllipsoidPairs, RandomPairsMatchBruteForce) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int checked = 0;
  for (int k = 0; k < 300; ++k) {
    Ellipsoid A = random_body(rng, kSize), B = random_body(rng, kSize);
    A.centre = {0.01, -0.02, 0.03};
    const double c = std::min(smallest_semi_axis(A), smallest_semi_axis(B));
    place(A, B, random_direction(rng), (1e-4 + 0.1 * unit(rng)) * c);
    const ContactGeometry g = ellipsoid_ellipsoid(A, B);
    SCOPED_TRACE("pair " + std::to_string(k));
    ASSERT_TRUE(g.touching);
    ASSERT_TRUE(g.converged);
    const double d = g.overlap, ratio = d / c;
    const brute::Depth pd = brute::penetration_depth(A, B);
    EXPECT_GE(d, pd.depth - 1e-12 * c);
    EXPECT_LE(d - pd.depth, 0.25 * ratio * d);
    EXPECT_LE(angle_between(g.normal, pd.normal), 0.8 * ratio + 1e-7);

    const Vec3 ref = 0.5 * (brute::deepest_point(A, B).point + brute::deepest_point(B, A).point);
    const Vec3 miss = g.point - ref;
    const double along = dot(miss, g.normal);
    EXPECT_LE(std::fabs(along), 0.25 * ratio * d + 1e-12 * c);
    EXPECT_LE(norm(miss - along * g.normal), 2.5 * d * std::sqrt(g.r_star / c) + 1e-12 * c);

    EXPECT_NEAR(brute::implicit(A, g.deepest_a), 1.0, 1e-12);
    EXPECT_NEAR(brute::implicit(B, g.deepest_b), 1.0, 1e-12);
    EXPECT_LE(angle_between(brute::outward_normal(A, g.deepest_a), g.normal), 1e-9);
    EXPECT_LE(angle_between(brute::outward_normal(B, g.deepest_b), -g.normal), 1e-9);
    EXPECT_NEAR(dot(g.deepest_a - g.deepest_b, g.normal), d, 1e-12 * c);
    const double r_ref = brute::hertz_radius_numeric(A, g.deepest_a, B, g.deepest_b);
    EXPECT_NEAR(g.r_star / r_ref, 1.0, 2e-3);
    ++checked;
  }
  EXPECT_EQ(checked, 300);
}

// Touching / not touching against brute force, for signed overlaps from -10 %
// to +10 % of c outside the ambiguous band |overlap| < 1e-3 c. Reference:
// touching iff a point of A lies inside B, witnessed by the minimum of B's
// implicit function over A's surface (< 1) or B's centre inside A;
// separated iff some axis separates (PD < 0). Both must agree with the code;
// any point sampled inside both bodies (5000 uniform points in A) must come
// with touching = true.
TEST(EllipsoidPairs, ClassificationMatchesBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  int touching = 0, separated = 0, sampled_hits = 0;
  for (int k = 0; k < 300; ++k) {
    Ellipsoid A = random_body(rng, kSize), B = random_body(rng, kSize);
    const double c = std::min(smallest_semi_axis(A), smallest_semi_axis(B));
    double target = 0.1 * unit(rng) * c;
    if (std::fabs(target) < 1e-3 * c) target = std::copysign(1e-3 * c, target);
    place(A, B, random_direction(rng), target);
    const ContactGeometry g = ellipsoid_ellipsoid(A, B, 0.5);
    SCOPED_TRACE("pair " + std::to_string(k));
    const bool witness = brute::deepest_point(A, B).potential < 1.0 || brute::implicit(A, B.centre) < 1.0;
    const bool axis = brute::penetration_depth(A, B).depth < 0;
    EXPECT_NE(witness, axis);
    EXPECT_EQ(g.touching, witness);
    EXPECT_EQ(g.touching, target > 0);
    if (brute::sampled_overlap(A, B, 5000, rng)) {
      ++sampled_hits;
      EXPECT_TRUE(g.touching);
    }
    (g.touching ? touching : separated)++;
  }
  EXPECT_GT(touching, 100);
  EXPECT_GT(separated, 100);
  EXPECT_GT(sampled_hits, 0);
}

// Nearly touching: F scales as |r|^2 at fixed direction (Perram-Wertheim), so
// the overlap at distance t is (u.n)(t0 - t) exactly; at +-1e-6 c the
// classification follows the sign and the overlap matches to 1e-9 c.
TEST(EllipsoidPairs, NearlyTouchingPairs) {
  std::mt19937_64 rng(11);
  for (int k = 0; k < 200; ++k) {
    Ellipsoid A = random_body(rng, kSize), B = random_body(rng, kSize);
    const double c = std::min(smallest_semi_axis(A), smallest_semi_axis(B));
    const double target = (k % 2 ? 1e-6 : -1e-6) * c;
    place(A, B, random_direction(rng), target);
    const ContactGeometry g = ellipsoid_ellipsoid(A, B);
    EXPECT_EQ(g.touching, target > 0) << k;
    EXPECT_NEAR(g.overlap, target, 1e-9 * c) << k;
    EXPECT_NEAR(g.contact_function, 1.0, 1e-4) << k;
  }
}

// Exchanging A and B maps F_AB(lambda) to F_BA(1 - lambda): lambda -> 1 - lambda,
// n -> -n, the same overlap, contact point and R* (1e-9 relative).
// Warm starts from lambda_guess in {0.01, 0.3, 0.99, NaN} reach the same lambda.
TEST(EllipsoidPairs, SymmetricAndIndependentOfWarmStart) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < 100; ++k) {
    Ellipsoid A = random_body(rng, kSize), B = random_body(rng, kSize);
    place(A, B, random_direction(rng), 0.05 * smallest_semi_axis(A));
    const ContactGeometry g = ellipsoid_ellipsoid(A, B), h = ellipsoid_ellipsoid(B, A);
    EXPECT_NEAR(h.lambda, 1.0 - g.lambda, 1e-9);
    EXPECT_NEAR(h.overlap / g.overlap, 1.0, 1e-9);
    EXPECT_LE(norm(h.normal + g.normal), 1e-9);
    EXPECT_LE(norm(h.point - g.point), 1e-9 * kSize);
    EXPECT_NEAR(h.r_star / g.r_star, 1.0, 1e-9);
    for (double guess : {0.01, 0.3, 0.99, std::nan("")}) {
      const ContactGeometry w = ellipsoid_ellipsoid(A, B, guess);
      EXPECT_TRUE(w.converged);
      EXPECT_NEAR(w.lambda, g.lambda, 1e-9);
      EXPECT_LE(norm(w.normal - g.normal), 1e-9);
    }
  }
}

bool finite(const ContactGeometry& g) {
  return all_finite(g.normal) && all_finite(g.point) && all_finite(g.deepest_a) &&
         all_finite(g.deepest_b) && std::isfinite(g.overlap) && std::isfinite(g.r_star) &&
         std::isfinite(g.lambda) && std::isfinite(g.contact_function);
}

// Robustness sweep: 20000 pairs from separated to deeply overlapping (centre
// distance 0-100 % of the reach), identical orientations in a quarter,
// coincident or almost coincident centres in some, random warm starts.
// Reference: the contract of the header — never NaN, always converged within
// the cap, unit normal, R* > 0, touching iff overlap > 0. Failures must be 0.
TEST(EllipsoidPairs, NoFailuresOverManyPairs) {
  std::mt19937_64 rng(99);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int failures = 0, touching = 0;
  for (int k = 0; k < 20000; ++k) {
    Ellipsoid A = random_body(rng, kSize), B = random_body(rng, kSize);
    if (k % 4 == 0) B.orientation = A.orientation;
    const double reach = std::max({A.a, A.b, A.c}) + std::max({B.a, B.b, B.c});
    double distance = unit(rng) * reach;
    if (k % 50 == 0) distance = 0;
    if (k % 50 == 1) distance = 1e-13 * reach;
    B.centre = distance * random_direction(rng);
    const double guess = k % 7 == 0 ? std::nan("") : unit(rng);
    const ContactGeometry g = ellipsoid_ellipsoid(A, B, guess);
    touching += g.touching;
    const bool ok = finite(g) && g.converged && g.iterations <= 60 &&
                    (!g.touching || (std::fabs(norm(g.normal) - 1.0) < 1e-12 && g.r_star > 0 &&
                                     g.overlap > 0));
    if (!ok) {
      ++failures;
      ADD_FAILURE() << "pair " << k << " distance " << distance;
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(touching, 2000);
}

}  // namespace
}  // namespace ovoid::geometry
