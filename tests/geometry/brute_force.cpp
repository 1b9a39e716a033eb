#include "brute_force.hpp"

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

namespace ovoid::geometry::brute {

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 semi_axes(const Ellipsoid& A) { return {A.a, A.b, A.c}; }
Vec3 times(Vec3 u, Vec3 v) { return {u.x * v.x, u.y * v.y, u.z * v.z}; }

// Any two unit tangents orthogonal to n (test code: clarity over speed).
void tangents(Vec3 n, Vec3& t1, Vec3& t2) {
  const Vec3 helper = std::fabs(n.x) < 0.6 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  t1 = normalized(cross(n, helper));
  t2 = cross(n, t1);
}

// Compass search over unit vectors from u: eight moves in the tangent plane,
// step halved when none improves, down to 1e-13 rad.
SphereMin refine(const std::function<double(Vec3)>& f, Vec3 u, double step) {
  SphereMin best{u, f(u)};
  const double dirs[8][2] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}};
  for (int it = 0; it < 20000 && step > 1e-13; ++it) {
    Vec3 t1, t2;
    tangents(best.arg, t1, t2);
    bool moved = false;
    for (const auto& d : dirs) {
      const Vec3 trial = normalized(best.arg + step * (d[0] * t1 + d[1] * t2));
      const double v = f(trial);
      if (v < best.value) { best = {trial, v}; moved = true; break; }
    }
    if (!moved) step *= 0.5;
  }
  return best;
}

}  // namespace

Vec3 surface_point(const Ellipsoid& A, Vec3 u) {
  return A.centre + rotate(A.orientation, times(semi_axes(A), u));
}

double implicit(const Ellipsoid& A, Vec3 x) {
  const Vec3 p = rotate_inverse(A.orientation, x - A.centre);
  return p.x * p.x / (A.a * A.a) + p.y * p.y / (A.b * A.b) + p.z * p.z / (A.c * A.c);
}

double support_h(const Ellipsoid& A, Vec3 n) {
  return norm(times(semi_axes(A), rotate_inverse(A.orientation, n)));
}

SphereMin minimise_on_sphere(const std::function<double(Vec3)>& f, int grid_size) {
  const double golden = kPi * (3.0 - std::sqrt(5.0));
  std::vector<std::pair<double, Vec3>> grid;
  grid.reserve(static_cast<std::size_t>(grid_size));
  for (int k = 0; k < grid_size; ++k) {
    const double z = 1.0 - 2.0 * (k + 0.5) / grid_size;
    const double rho = std::sqrt(1.0 - z * z), phi = golden * k;
    const Vec3 u{rho * std::cos(phi), rho * std::sin(phi), z};
    grid.emplace_back(f(u), u);
  }
  const std::size_t keep = std::min<std::size_t>(12, grid.size());
  std::partial_sort(grid.begin(), grid.begin() + static_cast<std::ptrdiff_t>(keep), grid.end(),
                    [](const auto& l, const auto& r) { return l.first < r.first; });
  const double spacing = std::sqrt(4.0 * kPi / grid_size);
  SphereMin best{grid[0].second, grid[0].first};
  for (std::size_t k = 0; k < keep; ++k) {
    const SphereMin m = refine(f, grid[k].second, spacing);
    if (m.value < best.value) best = m;
  }
  return best;
}

Depth penetration_depth(const Ellipsoid& A, const Ellipsoid& B) {
  const Vec3 r = B.centre - A.centre;
  auto delta = [&](Vec3 n) { return support_h(A, n) + support_h(B, -n) - dot(r, n); };
  const SphereMin m = minimise_on_sphere(delta);
  Depth d;
  d.depth = m.value;
  d.normal = m.arg;
  d.point_a = support_by_search(A, m.arg);
  d.point_b = support_by_search(B, -m.arg);
  return d;
}

Deepest deepest_point(const Ellipsoid& A, const Ellipsoid& B) {
  auto potential = [&](Vec3 u) { return implicit(B, surface_point(A, u)); };
  const SphereMin m = minimise_on_sphere(potential);
  return {surface_point(A, m.arg), m.value};
}

Vec3 support_by_search(const Ellipsoid& A, Vec3 d) {
  auto minus_height = [&](Vec3 u) { return -dot(surface_point(A, u) - A.centre, d); };
  return surface_point(A, minimise_on_sphere(minus_height, 4000).arg);
}

bool sampled_overlap(const Ellipsoid& A, const Ellipsoid& B, int n, std::mt19937_64& rng) {
  // surface_point of a vector inside the unit ball is a point inside A,
  // uniformly distributed since the map is linear.
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < n;) {
    const Vec3 u{unit(rng), unit(rng), unit(rng)};
    if (norm2(u) > 1.0) continue;  // rejection sampling of the unit ball
    ++k;
    if (implicit(B, surface_point(A, u)) < 1.0) return true;
  }
  return false;
}

Vec3 outward_normal(const Ellipsoid& A, Vec3 p) {
  const Vec3 q = rotate_inverse(A.orientation, p - A.centre);
  return normalized(rotate(A.orientation, Vec3{q.x / (A.a * A.a), q.y / (A.b * A.b), q.z / (A.c * A.c)}));
}

double normal_curvature_numeric(const Ellipsoid& A, Vec3 p, Vec3 t) {
  const Vec3 n = outward_normal(A, p);
  const double smallest = std::min({A.a, A.b, A.c});
  const double h = 1e-3 * smallest, reach = 1e-2 * smallest;
  // Height z of the surface above the tangent plane at offset s along t.
  auto height = [&](double s) {
    double lo = -reach, hi = reach;  // inside at lo, outside at hi (rolling balls)
    for (int k = 0; k < 200 && hi - lo > 1e-17 * smallest; ++k) {
      const double mid = 0.5 * (lo + hi);
      (implicit(A, p + s * t + mid * n) < 1.0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
  };
  return -(height(h) + height(-h) - 2.0 * height(0)) / (h * h);
}

double hertz_radius_numeric(const Ellipsoid& A, Vec3 pa, const Ellipsoid& B, Vec3 pb) {
  Vec3 t1, t2;
  tangents(outward_normal(A, pa), t1, t2);
  const Vec3 diagonal = normalized(t1 + t2);
  // Tensor from three normal curvatures: k(d) = (K11 + 2 K12 + K22) / 2.
  auto tensor = [&](const Ellipsoid& E, Vec3 p, double K[3]) {
    const Vec3 n = outward_normal(E, p);
    auto along = [&](Vec3 t) { return normal_curvature_numeric(E, p, normalized(t - dot(t, n) * n)); };
    K[0] = along(t1);
    K[2] = along(t2);
    K[1] = along(diagonal) - 0.5 * (K[0] + K[2]);
  };
  double ka[3], kb[3];
  tensor(A, pa, ka);
  tensor(B, pb, kb);
  const double p = ka[0] + kb[0], q = ka[1] + kb[1], r = ka[2] + kb[2];
  return 1.0 / std::sqrt(p * r - q * q);
}

Quat random_rotation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double u1 = u(rng), u2 = 2 * kPi * u(rng), u3 = 2 * kPi * u(rng);
  const double s1 = std::sqrt(1 - u1), s2 = std::sqrt(u1);
  return {s1 * std::sin(u2), s1 * std::cos(u2), s2 * std::sin(u3), s2 * std::cos(u3)};
}

}  // namespace ovoid::geometry::brute
