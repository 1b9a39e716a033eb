// Closed-form geometry of one ellipsoid surface (support points, principal
// curvatures) and the closed-form contacts: sphere-sphere, ellipsoid-plane.
#include <cmath>

#include "geometry/sym3.hpp"
#include "ovoid/contact_geometry.hpp"

namespace ovoid::geometry {

namespace {

Vec3 scale(Vec3 v, Vec3 s) { return {v.x * s.x, v.y * s.y, v.z * s.z}; }

// Eigen-decomposition of the symmetric 2x2 [p q; q r]: k1 >= k2 and the unit
// eigenvector (e1, e2) of k1, without trig.
void eigen2(const detail::Sym2& m, double& k1, double& k2, double& e1, double& e2) {
  const double mean = 0.5 * (m.p + m.r), half = 0.5 * (m.p - m.r);
  const double d = std::hypot(half, m.q);
  k1 = mean + d;
  // det / k1 avoids the cancellation of mean - d when k2 << k1.
  k2 = k1 != 0 ? (m.p * m.r - m.q * m.q) / k1 : mean - d;
  if (d == 0) {  // umbilic point: every tangent direction is principal
    e1 = 1; e2 = 0;
    return;
  }
  // Two equivalent eigenvector forms; take the better-conditioned one.
  double x = half + d, y = m.q;
  if (half < 0) { x = m.q; y = d - half; }
  const double len = std::hypot(x, y);
  e1 = x / len; e2 = y / len;
}

}  // namespace

Vec3 support_point(const Ellipsoid& A, Vec3 d) {
  const Vec3 semi2{A.a * A.a, A.b * A.b, A.c * A.c};
  const Vec3 db = rotate_inverse(A.orientation, d);
  const Vec3 w = scale(db, semi2);  // D^2 d, body frame
  const double h2 = dot(db, w);     // (support function)^2 times |d|^2
  if (!(h2 > 0)) return A.centre + rotate(A.orientation, Vec3{A.a, 0, 0});
  return A.centre + rotate(A.orientation, w / std::sqrt(h2));
}

void principal_curvatures(const Ellipsoid& A, Vec3 surface_point, double& k1, double& k2,
                          Vec3& dir1, Vec3& dir2) {
  const Vec3 inv_semi2{1 / (A.a * A.a), 1 / (A.b * A.b), 1 / (A.c * A.c)};
  Vec3 p = rotate_inverse(A.orientation, surface_point - A.centre);
  const double level = dot(p, scale(p, inv_semi2));
  // Radial projection onto the surface absorbs round-off in the given point.
  p = level > 0 ? p / std::sqrt(level) : Vec3{A.a, 0, 0};
  const Vec3 grad = scale(p, inv_semi2);  // S p, along the outward normal
  const double grad_norm = norm(grad);
  const Vec3 nb = grad / grad_norm;
  Vec3 t1, t2;
  detail::tangent_basis(nb, t1, t2);
  const detail::Sym3 shape{inv_semi2.x, 0, 0, inv_semi2.y, 0, inv_semi2.z};
  const detail::Sym2 K = detail::curvature_tensor(shape, t1, t2, 1.0 / grad_norm);
  double e1 = 1, e2 = 0;
  eigen2(K, k1, k2, e1, e2);
  const Vec3 d1 = e1 * t1 + e2 * t2;
  dir1 = rotate(A.orientation, d1);
  dir2 = rotate(A.orientation, cross(nb, d1));
}

ContactGeometry sphere_sphere(Vec3 ca, double ra, Vec3 cb, double rb) {
  ContactGeometry g;
  const Vec3 r = cb - ca;
  const double dist = norm(r);
  // Coincident centres: +z, the same choice as ellipsoid_ellipsoid makes for
  // an axis-aligned sphere (its "shortest" axis is z' on a tie).
  g.normal = dist > 0 ? r / dist : Vec3{0, 0, 1};
  g.overlap = ra + rb - dist;
  g.touching = g.overlap > 0;
  g.deepest_a = ca + ra * g.normal;
  g.deepest_b = cb - rb * g.normal;
  g.point = 0.5 * (g.deepest_a + g.deepest_b);
  g.r_star = ra * rb / (ra + rb);
  g.lambda = ra / (ra + rb);  // the Perram-Wertheim maximiser for spheres
  const double reach = ra + rb;
  g.contact_function = dist * dist / (reach * reach);
  return g;
}

ContactGeometry ellipsoid_plane(const Ellipsoid& A, Vec3 plane_point, Vec3 plane_normal) {
  ContactGeometry g;
  const Vec3 semi2{A.a * A.a, A.b * A.b, A.c * A.c};
  const Vec3 mb = rotate_inverse(A.orientation, plane_normal);
  const Vec3 w = scale(mb, semi2);  // D^2 m, body frame
  const double h2 = dot(mb, w);     // support function^2 along m
  const double h = std::sqrt(h2);
  g.normal = -plane_normal;
  g.deepest_a = A.centre - rotate(A.orientation, w / h);  // support point along -m
  g.overlap = dot(plane_point - g.deepest_a, plane_normal);
  g.touching = g.overlap > 0;
  g.deepest_b = g.deepest_a + g.overlap * plane_normal;  // projection on the plane
  g.point = g.deepest_a + (0.5 * g.overlap) * plane_normal;
  // Gaussian curvature at the support point along unit m is h^4 / (abc)^2,
  // so R* = 1 / sqrt(k1 k2) = abc / h^2 (flat body: K_plane = 0).
  g.r_star = A.a * A.b * A.c / h2;
  g.lambda = 0;
  // Scaling A about its centre by 1/sqrt(F) makes it touch the plane.
  const double height = dot(A.centre - plane_point, plane_normal);
  g.contact_function = height > 0 ? (height * height) / h2 : 0;
  return g;
}

}  // namespace ovoid::geometry
