// The fast paths of the ellipsoid-ellipsoid contact: prepared bodies, warm
// starts that end after one evaluation, and the contact function returned for
// separated pairs (the caller's proven gap rests on it being a lower bound of
// the Perram-Wertheim maximum).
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

constexpr double kSize = 1e-3;  // volume-equivalent radius, m

void expect_identical(const ContactGeometry& a, const ContactGeometry& b) {
  EXPECT_EQ(a.touching, b.touching);
  EXPECT_EQ(a.overlap, b.overlap);
  EXPECT_EQ(a.r_star, b.r_star);
  EXPECT_EQ(a.lambda, b.lambda);
  EXPECT_EQ(a.contact_function, b.contact_function);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.converged, b.converged);
  for (int k = 0; k < 3; ++k) {
    EXPECT_EQ(a.normal[k], b.normal[k]);
    EXPECT_EQ(a.point[k], b.point[k]);
    EXPECT_EQ(a.deepest_a[k], b.deepest_a[k]);
    EXPECT_EQ(a.deepest_b[k], b.deepest_b[k]);
  }
}

// The PreparedEllipsoid overload gives bit-for-bit the Ellipsoid overload's
// result (touching, separated, clearly apart, coincident and outside the
// bounding spheres), also for B given as a prepared body plus a shift
// (a periodic image) against the Ellipsoid at the shifted centre.
TEST(FastPaths, PreparedOverloadIsIdentical) {
  std::mt19937_64 rng(41);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const Vec3 shift{0.12, 0, -0.033};
  for (int k = 0; k < 2000; ++k) {
    Ellipsoid A = random_body(rng, kSize), B = random_body(rng, kSize);
    A.centre = {0.01, 0.02, -0.01};
    const double reach = std::max({A.a, A.b, A.c}) + std::max({B.a, B.b, B.c});
    double distance = 1.1 * unit(rng) * reach;
    if (k % 100 == 0) distance = 0;
    const Vec3 offset = distance * random_direction(rng);
    B.centre = A.centre + offset;
    const double guess = k % 3 == 0 ? -1 : unit(rng);
    SCOPED_TRACE("pair " + std::to_string(k));
    expect_identical(ellipsoid_ellipsoid(A, B, guess), ellipsoid_ellipsoid(prepare(A), prepare(B), guess));
    Ellipsoid home = B;
    home.centre = B.centre - shift;
    Ellipsoid image = home;
    image.centre = home.centre + shift;
    expect_identical(ellipsoid_ellipsoid(A, image, guess),
                     ellipsoid_ellipsoid(prepare(A), prepare(home), guess, shift));
  }
}

// A warm start from the same pair one small step earlier (a 1e-5 rad turn and
// a 1e-6 c approach) ends the search after one evaluation for most pairs,
// and agrees with the cold start: lambda and normal to 1e-11, overlap to
// 1e-12 c, R* to 1e-10 relative.
TEST(FastPaths, WarmStartAfterOneStepMatchesColdStart) {
  std::mt19937_64 rng(43);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int single = 0;
  const int pairs = 500;
  for (int k = 0; k < pairs; ++k) {
    Ellipsoid A = random_body(rng, kSize), B = random_body(rng, kSize);
    const double c = std::min(smallest_semi_axis(A), smallest_semi_axis(B));
    const Vec3 u = random_direction(rng);
    place(A, B, u, 0.05 * unit(rng) * c);
    Ellipsoid earlier = B;
    earlier.orientation = normalized(axis_angle(random_direction(rng), 1e-5) * B.orientation);
    earlier.centre = B.centre + 1e-6 * c * u;
    const double guess = ellipsoid_ellipsoid(A, earlier).lambda;
    const ContactGeometry cold = ellipsoid_ellipsoid(A, B), warm = ellipsoid_ellipsoid(A, B, guess);
    SCOPED_TRACE("pair " + std::to_string(k));
    ASSERT_TRUE(cold.touching && warm.touching && warm.converged);
    single += warm.iterations == 1;
    EXPECT_NEAR(warm.lambda, cold.lambda, 1e-11);
    EXPECT_LE(norm(warm.normal - cold.normal), 1e-11);
    EXPECT_NEAR(warm.overlap, cold.overlap, 1e-12 * c);
    EXPECT_NEAR(warm.r_star / cold.r_star, 1.0, 1e-10);
  }
  EXPECT_GT(single, pairs * 9 / 10);
}

// Beyond the shapes of the other tests: triaxial bodies with each semi-axis
// log-uniform in [0.1, 10] (aspect ratios up to 100), sizes 1e-9 m to 10 m,
// centres 0-100 % of the reach apart, warm starts anywhere in (0, 1). The
// touching pairs' lambda and normal must not depend on the start (1e-10:
// the search is well conditioned), every result finite and converged.
TEST(FastPaths, ExtremeShapesIndependentOfStart) {
  std::mt19937_64 rng(53);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int touching = 0, failures = 0;
  for (int k = 0; k < 20000; ++k) {
    const double s = std::pow(10.0, -9.0 + 10.0 * unit(rng));
    auto axis = [&] { return s * std::pow(10.0, 2.0 * unit(rng) - 1.0); };
    Ellipsoid A{{}, brute::random_rotation(rng), axis(), axis(), axis()};
    Ellipsoid B{{}, brute::random_rotation(rng), axis(), axis(), axis()};
    const double reach = std::max({A.a, A.b, A.c}) + std::max({B.a, B.b, B.c});
    B.centre = unit(rng) * reach * random_direction(rng);
    const ContactGeometry cold = ellipsoid_ellipsoid(A, B), warm = ellipsoid_ellipsoid(A, B, unit(rng));
    const bool ok = cold.converged && warm.converged && std::isfinite(cold.contact_function) &&
                    std::isfinite(warm.contact_function) && cold.touching == warm.touching &&
                    (!cold.touching || (std::fabs(warm.lambda - cold.lambda) <= 1e-10 &&
                                        norm(warm.normal - cold.normal) <= 1e-10 && cold.r_star > 0 &&
                                        std::isfinite(cold.r_star)));
    touching += cold.touching;
    if (!ok) {
      ++failures;
      ADD_FAILURE() << "pair " << k << " size " << s;
    }
  }
  EXPECT_EQ(failures, 0);
  EXPECT_GT(touching, 3000);
}

// Separated pairs, gaps 1e-4 c to c (some returned before the search,
// with F at the starting lambda). Reference, by brute force (no call to the
// code under test): scaling both bodies by mu about their centres is the
// same as bringing the centres to r / mu. With mu = sqrt(F) (1 - 1e-6) the
// bodies must still be apart (a separating axis: penetration depth < 0), so
// the caller's proven gap (sqrt(F) - 1)(c_A + c_B) is safe; for pairs that
// went through the search (F < 1.01), F is the maximum: with mu = sqrt(F)
// (1 + 1e-6) they touch.
TEST(FastPaths, ContactFunctionOfSeparatedPairsIsALowerBound) {
  std::mt19937_64 rng(47);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  int searched = 0, early = 0;
  for (int k = 0; k < 120; ++k) {
    Ellipsoid A = random_body(rng, kSize), B = random_body(rng, kSize);
    const double c = std::min(smallest_semi_axis(A), smallest_semi_axis(B));
    place(A, B, random_direction(rng), -std::pow(10.0, -4.0 + 4.0 * unit(rng)) * c);
    const double guess = k % 2 ? -1 : unit(rng);
    const ContactGeometry g = ellipsoid_ellipsoid(A, B, guess);
    SCOPED_TRACE("pair " + std::to_string(k));
    ASSERT_FALSE(g.touching);
    ASSERT_GT(g.contact_function, 1.0);
    const Vec3 r = B.centre - A.centre;
    const double mu = std::sqrt(g.contact_function);
    Ellipsoid near = B;
    near.centre = A.centre + (1.0 / (mu * (1 - 1e-6))) * r;
    EXPECT_LT(brute::penetration_depth(A, near).depth, 0.0);
    if (g.iterations == 0) {
      ++early;
      EXPECT_GE(g.contact_function, 1.01);
      continue;
    }
    ++searched;
    near.centre = A.centre + (1.0 / (mu * (1 + 1e-6))) * r;
    EXPECT_TRUE(brute::deepest_point(A, near).potential < 1.0 || brute::implicit(A, near.centre) < 1.0);
  }
  EXPECT_GT(searched, 20);
  EXPECT_GT(early, 10);
}

}  // namespace
}  // namespace ovoid::geometry
