// Small fixed-size linear algebra for the contact geometry hot path:
// symmetric 3x3 matrices stored as 6 doubles, no heap, no trig.
#pragma once
#include <cmath>

#include "ovoid/contact_geometry.hpp"
#include "ovoid/vec3.hpp"

namespace ovoid::geometry::detail {

// Symmetric matrix [xx xy xz; xy yy yz; xz yz zz].
struct Sym3 {
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
};

inline Vec3 mul(const Sym3& m, Vec3 v) {
  return {m.xx * v.x + m.xy * v.y + m.xz * v.z, m.xy * v.x + m.yy * v.y + m.yz * v.z,
          m.xz * v.x + m.yz * v.y + m.zz * v.z};
}

// u^T M v.
inline double form(Vec3 u, const Sym3& m, Vec3 v) { return dot(u, mul(m, v)); }

// (1 - t) P + t Q, entrywise.
inline Sym3 blend(const Sym3& p, const Sym3& q, double t) {
  const double s = 1.0 - t;
  return {s * p.xx + t * q.xx, s * p.xy + t * q.xy, s * p.xz + t * q.xz,
          s * p.yy + t * q.yy, s * p.yz + t * q.yz, s * p.zz + t * q.zz};
}

// Inverse by the adjugate; callers pass symmetric positive-definite matrices
// (a blend of two ellipsoid matrices), so det > 0.
inline Sym3 inverse(const Sym3& g) {
  const double c00 = g.yy * g.zz - g.yz * g.yz;
  const double c01 = g.xz * g.yz - g.xy * g.zz;
  const double c02 = g.xy * g.yz - g.xz * g.yy;
  const double c11 = g.xx * g.zz - g.xz * g.xz;
  const double c12 = g.xy * g.xz - g.xx * g.yz;
  const double c22 = g.xx * g.yy - g.xy * g.xy;
  const double inv_det = 1.0 / (g.xx * c00 + g.xy * c01 + g.xz * c02);
  return {c00 * inv_det, c01 * inv_det, c02 * inv_det,
          c11 * inv_det, c12 * inv_det, c22 * inv_det};
}

// R diag(d) R^T for a rotation matrix R (row-major, columns = body axes).
inline Sym3 rotate_diagonal(const double R[9], double d0, double d1, double d2) {
  auto e = [&](int i, int j) {
    return R[3 * i] * R[3 * j] * d0 + R[3 * i + 1] * R[3 * j + 1] * d1 +
           R[3 * i + 2] * R[3 * j + 2] * d2;
  };
  return {e(0, 0), e(0, 1), e(0, 2), e(1, 1), e(1, 2), e(2, 2)};
}

// World-frame matrices of one ellipsoid: R D^2 R^T (its support function is
// sqrt(n^T M n)) and the shape matrix R D^-2 R^T (x inside iff
// (x - c)^T S (x - c) <= 1). R is the ellipsoid's rotation matrix.
inline Sym3 inverse_shape_matrix(const Ellipsoid& e, const double R[9]) {
  return rotate_diagonal(R, e.a * e.a, e.b * e.b, e.c * e.c);
}
inline Sym3 shape_matrix(const Ellipsoid& e, const double R[9]) {
  return rotate_diagonal(R, 1.0 / (e.a * e.a), 1.0 / (e.b * e.b), 1.0 / (e.c * e.c));
}

// Orthonormal tangent basis (t1, t2) of the unit normal n, with (t1, t2, n)
// right-handed; branch-light and without trig (Duff et al. 2017, JCGT 6(1)).
inline void tangent_basis(Vec3 n, Vec3& t1, Vec3& t2) {
  const double sign = std::copysign(1.0, n.z);
  const double a = -1.0 / (sign + n.z);
  const double b = n.x * n.y * a;
  t1 = {1.0 + sign * n.x * n.x * a, sign * b, -sign * n.x};
  t2 = {b, sign + n.y * n.y * a, -n.y};
}

// Symmetric 2x2 matrix [p q; q r] in a tangent basis.
struct Sym2 {
  double p = 0, q = 0, r = 0;
};

// Second fundamental form (curvature tensor, 1/m) of an ellipsoid surface in
// the tangent basis (t1, t2): II(u, v) = u^T S v / |S x| for the surface
// point x (relative to the centre) of the shape matrix S.
// inv_grad_norm = 1 / |S x| (at a support point along n: h(n), in m).
inline Sym2 curvature_tensor(const Sym3& shape, Vec3 t1, Vec3 t2, double inv_grad_norm) {
  const Vec3 s1 = mul(shape, t1), s2 = mul(shape, t2);
  const double k = inv_grad_norm;
  return {k * dot(t1, s1), k * dot(t1, s2), k * dot(t2, s2)};
}

// Hertz effective radius of two convex surfaces touching with a common
// tangent plane: the gap is h = x^T (K_a + K_b) x / 2, whose eigenvalues are
// 2A', 2B'; so A'B' = det(K_a + K_b) / 4 and R* = 1 / (2 sqrt(A'B')) =
// 1 / sqrt(det(K_a + K_b)). Equal spheres: R/2; sphere on a plane: R.
inline double hertz_radius(const Sym2& ka, const Sym2& kb) {
  const double p = ka.p + kb.p, q = ka.q + kb.q, r = ka.r + kb.r;
  return 1.0 / std::sqrt(p * r - q * q);
}

}  // namespace ovoid::geometry::detail
