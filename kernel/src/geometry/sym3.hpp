// Small fixed-size linear algebra for the closed-form surface geometry
// (surface_geometry.cpp): symmetric 3x3 matrices stored as 6 doubles, no heap,
// no trig. (The ellipsoid pair works on PreparedEllipsoid arrays directly.)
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

}  // namespace ovoid::geometry::detail
