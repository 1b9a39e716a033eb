// Ellipsoid geometry against closed forms, an independent Legendre-integral
// evaluation, Cauchy's projection theorem and the seed's Tables 2 and 3.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "ovoid/shape.hpp"

namespace {

using namespace ovoid;
constexpr double pi = 3.14159265358979323846;

// Spheroid areas in closed form (polar semi-axis p, equatorial semi-axis q):
// prolate S = 2 pi q^2 (1 + p/(q e) asin e), e^2 = 1 - q^2/p^2;
// oblate  S = 2 pi q^2 (1 + (1-e^2)/e atanh e), e^2 = 1 - p^2/q^2.
double spheroid_area(double p, double q) {
  if (p > q) {
    const double e = std::sqrt(1 - q * q / (p * p));
    return 2 * pi * q * q * (1 + p / (q * e) * std::asin(e));
  }
  const double e = std::sqrt(1 - p * p / (q * q));
  return 2 * pi * q * q * (1 + (1 - e * e) / e * std::atanh(e));
}

// General tri-axial area from Legendre's incomplete integrals F and E
// (a >= b >= c): S = 2 pi c^2 + 2 pi ab / sin(phi) (E sin^2 phi + F cos^2 phi),
// cos phi = c/a, k^2 = a^2 (b^2 - c^2) / (b^2 (a^2 - c^2)).
double legendre_area(double a, double b, double c) {
  const double phi = std::acos(c / a);
  const double k = std::sqrt(a * a * (b * b - c * c) / (b * b * (a * a - c * c)));
  const double s = std::sin(phi), co = std::cos(phi);
  return 2 * pi * c * c +
         2 * pi * a * b / s * (std::ellint_2(k, phi) * s * s + std::ellint_1(k, phi) * co * co);
}

TEST(Shape, SphereLimits) {
  // Reference: sphere of radius r, analytic. Tolerance 1e-14 relative (round-off).
  const double r = 2.5e-3, m = 0.01;
  EXPECT_NEAR(shape::volume(r, r, r), 4.0 / 3.0 * pi * r * r * r, 1e-14 * r * r * r);
  EXPECT_NEAR(shape::volume_equivalent_diameter(r, r, r), 2 * r, 1e-14 * r);
  EXPECT_NEAR(shape::surface_area(r, r, r), 4 * pi * r * r, 1e-14 * r * r);
  EXPECT_NEAR(shape::surface_area_thomsen(r, r, r), 4 * pi * r * r, 1e-14 * r * r);
  EXPECT_NEAR(shape::sphericity(r, r, r), 1.0, 1e-14);
  const Vec3 d{0.3, -0.5, 0.8};
  EXPECT_NEAR(shape::projected_area(r, r, r, d), pi * r * r, 1e-14 * r * r);
  EXPECT_NEAR(shape::mean_longitudinal_projected_area(r, r, r, d), pi * r * r, 1e-14 * r * r);
  EXPECT_NEAR(shape::crosswise_sphericity(r, r, r, d), 1.0, 1e-13);
  EXPECT_NEAR(shape::lengthwise_sphericity(r, r, r, d), 1.0, 1e-13);
  const Vec3 inertia = shape::principal_inertia(m, r, r, r);  // 2/5 m r^2
  EXPECT_NEAR(inertia.x, 0.4 * m * r * r, 1e-14 * m * r * r);
  EXPECT_NEAR(inertia.z, 0.4 * m * r * r, 1e-14 * m * r * r);
  EXPECT_DOUBLE_EQ(shape::bounding_radius(r, r, r), r);
}

TEST(Shape, NearlySphericalAreaIsContinuous) {
  // Reference: a sphere of radius 1; a, b, c = 1 + e, 1, 1 - e changes the area
  // only at O(e^2) ~ 1e-12. Legendre's form would divide 0 by 0 here.
  for (double e : {1e-4, 1e-8, 1e-12}) {
    const double s = shape::surface_area(1 + e, 1, 1 - e);
    ASSERT_TRUE(std::isfinite(s));
    EXPECT_NEAR(s / (4 * pi), 1.0, 2 * e * e + 1e-14) << "e = " << e;
  }
  // Spheroids a hair from the sphere: closed form is ill-conditioned there, so
  // compare with 4 pi r^2 (1 + 2 mean(delta)) to first order: tolerance O(e^2).
  const double e = 1e-7;
  EXPECT_NEAR(shape::surface_area(1 + e, 1, 1) / (4 * pi), 1 + 2 * e / 3, 1e-12);
}

TEST(Shape, SpheroidAreasMatchClosedForms) {
  // Reference: closed-form prolate and oblate areas above; tolerance 1e-12
  // relative. Every placement of the polar axis must give the same area.
  const double cases[][2] = {{3.0, 1.0}, {1.2, 1.0}, {1.0, 4.0}, {0.1, 1.0}, {10.0, 1.0}};
  for (const auto& pq : cases) {
    const double p = pq[0], q = pq[1], ref = spheroid_area(p, q);
    EXPECT_NEAR(shape::surface_area(p, q, q), ref, 1e-12 * ref) << p << " " << q;
    EXPECT_NEAR(shape::surface_area(q, p, q), ref, 1e-12 * ref) << p << " " << q;
    EXPECT_NEAR(shape::surface_area(q, q, p), ref, 1e-12 * ref) << p << " " << q;
  }
}

TEST(Shape, TriaxialAreaMatchesLegendreIntegrals) {
  // Reference: the Legendre F/E formula evaluated with std::ellint_1/2, an
  // independent route to the same integral; tolerance 1e-12 relative.
  const double cases[][3] = {{3, 2, 1}, {5.5, 2.75, 0.841}, {1.1, 1.0, 0.9}, {10, 1, 0.1}};
  for (const auto& s : cases) {
    const double ref = legendre_area(s[0], s[1], s[2]);
    EXPECT_NEAR(shape::surface_area(s[0], s[1], s[2]), ref, 1e-12 * ref);
    EXPECT_NEAR(shape::surface_area(s[2], s[0], s[1]), ref, 1e-12 * ref);  // symmetric
  }
  // Thomsen's approximation stays within its published 1.061% of the exact area.
  for (const auto& s : cases) {
    const double exact = shape::surface_area(s[0], s[1], s[2]);
    EXPECT_LT(std::abs(shape::surface_area_thomsen(s[0], s[1], s[2]) / exact - 1), 0.01061);
  }
}

TEST(Shape, SeedTableSphericities) {
  // Reference: seed Table 3 (chocolate candies, 2a x 2b x 2c in mm, d_v = 8.634
  // mm) and Table 2 (plastic 1.682 x 5.5 x 5.5 mm, phi = 0.764).
  // Finding: the seed's figures are Thomsen-area sphericities. Thomsen agrees
  // with every printed value within 6e-4 (measured: 0.9352, 0.9861, 1.0000,
  // 0.9847, 0.9116, 0.7645); the exact area gives 0.9348, 0.9861, 1.0000,
  // 0.9848, 0.9129, 0.7680, off by up to 4e-3 (the plastic particle).
  struct Case { double a2, b2, table; };
  const Case cases[] = {{13.4, 6.93, 0.935}, {10.459, 7.844, 0.986}, {8.634, 8.634, 1.0},
                        {7.1265, 9.502, 0.985}, {5.439, 10.878, 0.912}, {1.682, 5.5, 0.764}};
  for (const auto& k : cases) {
    const double a = 0.5e-3 * k.a2, b = 0.5e-3 * k.b2;
    const double dv = shape::volume_equivalent_diameter(a, b, b);
    const double thomsen = pi * dv * dv / shape::surface_area_thomsen(a, b, b);
    EXPECT_NEAR(thomsen, k.table, 6e-4) << k.a2 << " x " << k.b2;
    EXPECT_NEAR(shape::sphericity(a, b, b), k.table, 4.5e-3) << k.a2 << " x " << k.b2;
  }
  // Table 2: d_v = 3.7 mm for the plastic particle (printed to 2 significant decimals).
  EXPECT_NEAR(shape::volume_equivalent_diameter(0.841e-3, 2.75e-3, 2.75e-3), 3.7e-3, 0.01e-3);
}

TEST(Shape, ProjectedAreasOnTheAxes) {
  // Reference: the shadow along a body axis is the ellipse of the two other
  // semi-axes, pi * (their product); tolerance 1e-14 relative. The direction's
  // length and sign must not matter.
  const double a = 1.0, b = 2.0, c = 3.0;
  EXPECT_NEAR(shape::projected_area(a, b, c, {1, 0, 0}), pi * b * c, 1e-14 * pi * b * c);
  EXPECT_NEAR(shape::projected_area(a, b, c, {0, -5, 0}), pi * a * c, 1e-14 * pi * a * c);
  EXPECT_NEAR(shape::projected_area(a, b, c, {0, 0, 0.1}), pi * a * b, 1e-14 * pi * a * b);
}

TEST(Shape, MeanProjectedAreaIsAQuarterOfTheSurface) {
  // Reference: Cauchy's theorem, the projected area of a convex body averaged
  // over all directions is S/4. Midpoint quadrature over (cos theta, phi) with
  // 400 x 400 points, error ~1e-6 relative; tolerance 1e-5 (a wrong factor in
  // either the area or the projection would fail it).
  const double a = 0.841, b = 2.75, c = 1.9;
  const int n = 400;
  double sum = 0;
  for (int i = 0; i < n; ++i) {
    const double mu = -1 + (i + 0.5) * 2.0 / n, s = std::sqrt(1 - mu * mu);
    for (int j = 0; j < n; ++j) {
      const double phi = (j + 0.5) * 2 * pi / n;
      sum += shape::projected_area(a, b, c, {s * std::cos(phi), s * std::sin(phi), mu});
    }
  }
  const double mean = sum / (n * n), quarter = 0.25 * shape::surface_area(a, b, c);
  EXPECT_NEAR(mean / quarter, 1.0, 1e-5);
}

TEST(Shape, MeanLongitudinalAreaAveragesSideViews) {
  // Reference: the side views' projected areas averaged directly with the
  // periodic trapezoidal rule (256 angles, spectrally accurate); tolerance 1e-10.
  const double a = 0.5, b = 1.5, c = 1.0;
  const Vec3 flow = normalized(Vec3{0.3, 0.7, -0.4});
  const Vec3 e1 = normalized(cross(flow, Vec3{1, 0, 0}));
  const Vec3 e2 = cross(flow, e1);
  const int n = 256;
  double sum = 0;
  for (int j = 0; j < n; ++j) {
    const double t = j * 2 * pi / n;
    sum += shape::projected_area(a, b, c, std::cos(t) * e1 + std::sin(t) * e2);
  }
  EXPECT_NEAR(shape::mean_longitudinal_projected_area(a, b, c, flow) / (sum / n), 1.0, 1e-10);
  // Flow along the symmetry axis of a spheroid: every side view is pi * a * b.
  EXPECT_NEAR(shape::mean_longitudinal_projected_area(3, 1, 1, {1, 0, 0}), pi * 3, 1e-13);
}

TEST(Shape, HoelzerSommerfeldSphericitiesOfAProlateSpheroid) {
  // Reference: Hoelzer & Sommerfeld (2008) definitions evaluated by hand for a
  // prolate spheroid (a = 2, b = c = 1) with closed-form area; tolerance 1e-12.
  // Along the axis: phi_perp = (pi dv^2/4)/(pi b^2), phi_par = (pi dv^2/4)/(S/2 - pi a b).
  // Across it (along y'): A_perp = pi a c; side views average pi b c and pi a b.
  const double a = 2, b = 1, dv = 2 * std::cbrt(a * b * b), s = spheroid_area(a, b);
  const double sphere_section = 0.25 * pi * dv * dv;
  EXPECT_NEAR(shape::crosswise_sphericity(a, b, b, {1, 0, 0}), sphere_section / (pi * b * b), 1e-12);
  EXPECT_NEAR(shape::lengthwise_sphericity(a, b, b, {1, 0, 0}),
              sphere_section / (0.5 * s - pi * a * b), 1e-12);
  EXPECT_NEAR(shape::crosswise_sphericity(a, b, b, {0, 1, 0}), sphere_section / (pi * a * b), 1e-12);
  // Side views across the axis: n = cos t x' + sin t z', area pi abc sqrt(cos^2/a^2 +
  // sin^2/c^2); its mean is 2 a b E(k), k^2 = 1 - c^2/a^2 (complete integral, c = b).
  const double mean_side = 2 * a * b * std::comp_ellint_2(std::sqrt(1 - b * b / (a * a)));
  EXPECT_NEAR(shape::lengthwise_sphericity(a, b, b, {0, 1, 0}),
              sphere_section / (0.5 * s - mean_side), 1e-12);
}

TEST(Shape, InertiaOfATriaxialEllipsoid) {
  // Reference: solid ellipsoid, I_x' = m (b^2 + c^2)/5 etc.; tolerance 1e-15 relative.
  const Vec3 i = shape::principal_inertia(2.0, 1.0, 2.0, 3.0);
  EXPECT_NEAR(i.x, 2.0 * 13 / 5, 1e-14);
  EXPECT_NEAR(i.y, 2.0 * 10 / 5, 1e-14);
  EXPECT_NEAR(i.z, 2.0 * 5 / 5, 1e-14);
  EXPECT_DOUBLE_EQ(shape::bounding_radius(1.0, 3.0, 2.0), 3.0);
}

// Semi-axes 1e200 apart: 1/a^2 and (s/a)^2 overflow the doubles, the
// shapes do not. References: the limits of an ellipsoid flattened to a disc
// (a -> 0: both faces, S = 2 pi bc) and drawn to a needle (b = c -> 0: the
// prolate closed form's limit, S = pi^2 a b); d_v and sphericity from the
// same shape at unit scale (phi does not depend on size). Tolerance 1e-12
// relative (round-off; the neglected terms are ~1e-400 of the result).
TEST(Shape, ExtremeRatiosAndSizesStayFinite) {
  EXPECT_NEAR(shape::surface_area(1e-200, 1, 1), 2 * pi, 2 * pi * 1e-12);
  EXPECT_NEAR(shape::surface_area(2, 1e-200, 3), 2 * pi * 6, 12 * pi * 1e-12);
  EXPECT_NEAR(shape::surface_area(1, 1e-200, 1e-200), pi * pi * 1e-200, pi * pi * 1e-212);
  const double dv = 2 * std::cbrt(1e-200);
  EXPECT_NEAR(shape::sphericity(1e-200, 1, 1), pi * dv * dv / (2 * pi), pi * dv * dv * 1e-12);
  EXPECT_NEAR(shape::volume_equivalent_diameter(1e200, 1e200, 1e200), 2e200, 2e200 * 1e-15);
  EXPECT_NEAR(shape::sphericity(1e200, 1e200, 1e199), shape::sphericity(1, 1, 0.1), 1e-14);
  EXPECT_NEAR(shape::surface_area_thomsen(1e150, 1e150, 1e150), 4 * pi * 1e300, 4 * pi * 1e300 * 1e-12);
  EXPECT_NEAR(shape::projected_area(1e-200, 1, 1, {1, 0, 0}), pi, pi * 1e-12);
  EXPECT_NEAR(shape::projected_area(1e-200, 1, 1, {0, 0, 1}), pi * 1e-200, pi * 1e-212);
  // a disc seen edge-on from every side: pi a b = pi a c
  EXPECT_NEAR(shape::mean_longitudinal_projected_area(1e-200, 1, 1, {1, 0, 0}), pi * 1e-200, pi * 1e-212);
}

TEST(Shape, RejectsBadInput) {
  EXPECT_THROW(shape::volume(-1, 1, 1), std::invalid_argument);
  EXPECT_THROW(shape::surface_area(1, 0, 1), std::invalid_argument);
  EXPECT_THROW(shape::sphericity(1, 1, std::nan("")), std::invalid_argument);
  EXPECT_THROW(shape::projected_area(1, 1, 1, {0, 0, 0}), std::invalid_argument);
  EXPECT_THROW(shape::crosswise_sphericity(1, 2, 1, {0, std::nan(""), 0}), std::invalid_argument);
  EXPECT_THROW(shape::principal_inertia(-1, 1, 1, 1), std::invalid_argument);
}

}  // namespace
