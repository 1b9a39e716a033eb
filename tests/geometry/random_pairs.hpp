// Random ellipsoid pairs for the geometry tests: shapes with aspect ratios
// 0.1-10 (prolate, oblate, triaxial), random orientations, placed at a chosen
// overlap. Placement uses the Perram-Wertheim scaling F(t r) = t^2 F(r) of the
// code under test; the checks that follow compare with brute force only.
#pragma once
#include <algorithm>
#include <cmath>
#include <random>

#include "brute_force.hpp"
#include "ovoid/contact_geometry.hpp"

namespace ovoid::geometry::testing {

inline double smallest_semi_axis(const Ellipsoid& e) { return std::min({e.a, e.b, e.c}); }

// A body of volume-equivalent radius `size` (m): spheroid a = ar b = ar c, or
// triaxial, ar log-uniform in [0.1, 10] (largest / smallest <= 10).
inline Ellipsoid random_body(std::mt19937_64& rng, double size) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto aspect = [&] { return std::pow(10.0, 2.0 * u(rng) - 1.0); };
  double a = aspect(), b = 1, c = 1;
  if (u(rng) < 0.3) {  // triaxial, largest / smallest semi-axis still <= 10
    do { a = aspect(); c = aspect(); } while (std::max({a, b, c}) > 10 * std::min({a, b, c}));
  }
  const double k = size / std::cbrt(a * b * c);
  return {{}, brute::random_rotation(rng), a * k, b * k, c * k};
}

inline Vec3 random_direction(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  return normalized(Vec3{g(rng), g(rng), g(rng)});
}

// Moves B along the unit direction u from A's centre so that the overlap
// (along the contact normal) is `overlap` (m); negative = a gap.
// With r = t u the normal does not depend on t and F = t^2 F(u), so the
// touching distance is t0 = 1 / sqrt(F(u)) and the overlap (u.n)(t0 - t).
inline void place(const Ellipsoid& A, Ellipsoid& B, Vec3 u, double overlap) {
  const double probe = 1e-3 * smallest_semi_axis(A);
  B.centre = A.centre + probe * u;
  const ContactGeometry g = ellipsoid_ellipsoid(A, B);
  const double t0 = probe / std::sqrt(g.contact_function);
  B.centre = A.centre + (t0 - overlap / dot(u, g.normal)) * u;
}

}  // namespace ovoid::geometry::testing
