// Ellipsoid-ellipsoid contact: cheap rejection (bounding spheres, separating
// axes), then the Perram-Wertheim maximum by safeguarded Newton on F'(lambda),
// then deepest points, overlap and Hertz R* along the resulting normal.
#include <algorithm>
#include <cmath>

#include "geometry/sym3.hpp"
#include "ovoid/contact_geometry.hpp"

namespace ovoid::geometry {

namespace {

using detail::Sym3;

// Newton stops when its step in lambda is below this; the step is then
// taken by a first-order update of s (no new evaluation), leaving an error of
// order step^2 ~ 1e-12 in lambda and the normal.
constexpr double kFinalStep = 1e-6;
constexpr int kMaxIterations = 60;  // bisection alone reaches 1e-18 in 60
// Centres closer than this fraction of the reach count as coincident.
constexpr double kCoincident = 1e-12;

bool usable_guess(double guess) { return guess > 1e-6 && guess < 1 - 1e-6; }  // false for NaN

double largest_semi_axis(const Ellipsoid& e) { return std::max({e.a, e.b, e.c}); }

// Column k of a row-major rotation matrix: body axis k in the world frame.
Vec3 axis(const double R[9], int k) { return {R[k], R[3 + k], R[6 + k]}; }

// Squared support function of an ellipsoid (semi-axes e) along a world
// vector u, given u's components along its body axes: sum e_k^2 u_k^2.
double support2(const Ellipsoid& e, double u0, double u1, double u2) {
  return e.a * e.a * u0 * u0 + e.b * e.b * u1 * u1 + e.c * e.c * u2 * u2;
}

// |x| > sqrt(h2) without the square root.
bool exceeds(double x, double h2) { return x > 0 && x * x > h2; }

// Supports of A and B along the centre line r (unnormalised: h(r) = |r| h(u)).
struct CentreLine {
  double ha = 0, hb = 0;
};

CentreLine centre_line(const Ellipsoid& A, const double RA[9], const Ellipsoid& B,
                       const double RB[9], Vec3 r) {
  return {std::sqrt(support2(A, dot(axis(RA, 0), r), dot(axis(RA, 1), r), dot(axis(RA, 2), r))),
          std::sqrt(support2(B, dot(axis(RB, 0), r), dot(axis(RB, 1), r), dot(axis(RB, 2), r)))};
}

// Separating-axis test on the centre line and on the six axes of the two
// oriented bounding boxes (the body axes). Along each axis the ellipsoids'
// exact extents are used, which is tighter than the boxes' half-widths.
// The nine edge-cross axes of the box test are left out: for smooth bodies
// they rarely separate what the face axes do not, and they cost as much.
bool separated(const Ellipsoid& A, const double RA[9], const Ellipsoid& B, const double RB[9],
               Vec3 r, double r2, const CentreLine& line) {
  if (line.ha + line.hb < r2) return true;  // h_A(u) + h_B(u) < |r|
  const double ea[3] = {A.a, A.b, A.c}, eb[3] = {B.a, B.b, B.c};
  Vec3 ca[3], cb[3];
  for (int k = 0; k < 3; ++k) { ca[k] = axis(RA, k); cb[k] = axis(RB, k); }
  double C[3][3];  // C[i][j] = A axis i . B axis j
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[i][j] = dot(ca[i], cb[j]);
  for (int i = 0; i < 3; ++i) {  // axes of A
    if (exceeds(std::fabs(dot(ca[i], r)) - ea[i], support2(B, C[i][0], C[i][1], C[i][2]))) return true;
  }
  for (int j = 0; j < 3; ++j) {  // axes of B
    if (exceeds(std::fabs(dot(cb[j], r)) - eb[j], support2(A, C[0][j], C[1][j], C[2][j]))) return true;
  }
  return false;
}

// State of the contact function F at one lambda, with everything the
// geometry needs afterwards.
struct Evaluation {
  double lambda = 0.5;
  Vec3 s;          // G^-1 r, G = (1 - lambda) A^-1 + lambda B^-1; the normal is along s
  Vec3 ua, ub;     // A^-1 s, B^-1 s
  double F = 0;    // lambda (1 - lambda) r.s
  double d1 = 0;   // F'  = (1-l)^2 s.A^-1 s - l^2 s.B^-1 s
  double d2 = -1;  // F'' (<= 0: F is concave)
  Vec3 t;          // -ds/dlambda
};

Evaluation evaluate(const Sym3& ainv, const Sym3& binv, Vec3 r, double lambda) {
  Evaluation e;
  e.lambda = lambda;
  const double m = 1.0 - lambda;
  const Sym3 ginv = detail::inverse(detail::blend(ainv, binv, lambda));
  e.s = detail::mul(ginv, r);
  e.ua = detail::mul(ainv, e.s);
  e.ub = detail::mul(binv, e.s);
  const double p = dot(e.s, e.ua), q = dot(e.s, e.ub);
  e.F = lambda * m * dot(r, e.s);
  e.d1 = m * m * p - lambda * lambda * q;
  // ds/dlambda = -t with t = G^-1 (B^-1 - A^-1) s.
  e.t = detail::mul(ginv, e.ub - e.ua);
  e.d2 = -2.0 * (m * p + lambda * q) - 2.0 * (m * m * dot(e.ua, e.t) - lambda * lambda * dot(e.ub, e.t));
  return e;
}

// Maximises F on [0, 1]. F'(0) = r.A r > 0 and F'(1) = -r.B r < 0, so the
// root of F' is bracketed from the start; a Newton step that leaves the
// bracket (or a non-negative F'') is replaced by bisection.
Evaluation maximise(const Sym3& ainv, const Sym3& binv, Vec3 r, double start, int& iterations,
                    bool& converged) {
  double lo = 0, hi = 1;
  double lambda = start;
  Evaluation e;
  converged = false;
  for (iterations = 1; iterations <= kMaxIterations; ++iterations) {
    e = evaluate(ainv, binv, r, lambda);
    (e.d1 > 0 ? lo : hi) = lambda;
    const bool newton = e.d2 < 0;
    const double step = newton ? -e.d1 / e.d2 : 0.0;
    if (newton && std::fabs(step) <= kFinalStep) {
      // Take the last step to first order: s(l + h) = s - h t, F(l + h) =
      // F + h F' + h^2 F''/2; for spheres t is parallel to s, so n stays exact.
      e.lambda += step;
      e.s -= step * e.t;
      e.F += step * e.d1 + 0.5 * step * step * e.d2;
      converged = true;
      break;
    }
    if (hi - lo <= kFinalStep * kFinalStep) { converged = true; break; }
    const double next = lambda + step;
    lambda = newton && next > lo && next < hi ? next : 0.5 * (lo + hi);
  }
  iterations = std::min(iterations, kMaxIterations);
  return e;
}

// Body axis with the smallest semi-axis, in the world frame (z' on a tie, so
// an axis-aligned sphere gets +z like sphere_sphere).
Vec3 shortest_axis(const Ellipsoid& e, const double R[9]) {
  if (e.c <= e.a && e.c <= e.b) return axis(R, 2);
  return e.b <= e.a ? axis(R, 1) : axis(R, 0);
}

// Deepest points, overlap, contact point and (if touching) R* along the unit
// normal n. The support point of A along n is r_A + A^-1 n / h_A with
// h_A = sqrt(n.A^-1 n), and there |S_A (x - r_A)| = 1 / h_A (S_A the shape
// matrix); likewise for B along -n.
void finish(ContactGeometry& g, const Ellipsoid& A, const double RA[9], const Sym3& ainv,
            const Ellipsoid& B, const double RB[9], const Sym3& binv, Vec3 n) {
  const Vec3 wa = detail::mul(ainv, n), wb = detail::mul(binv, n);
  const double ha = std::sqrt(dot(n, wa)), hb = std::sqrt(dot(n, wb));
  const double ka = 1.0 / ha, kb = 1.0 / hb;  // = |S (x - centre)| at the support points
  g.normal = n;
  g.deepest_a = A.centre + ka * wa;
  g.deepest_b = B.centre - kb * wb;
  g.overlap = ha + hb - dot(B.centre - A.centre, n);  // = (C_i - C_j).n
  g.touching = g.overlap > 0;
  g.point = 0.5 * (g.deepest_a + g.deepest_b);
  if (!g.touching) return;
  Vec3 t1, t2;
  detail::tangent_basis(n, t1, t2);
  g.r_star = detail::hertz_radius(
      detail::curvature_tensor(detail::shape_matrix(A, RA), t1, t2, ha),
      detail::curvature_tensor(detail::shape_matrix(B, RB), t1, t2, hb));
}

}  // namespace

ContactGeometry ellipsoid_ellipsoid(const Ellipsoid& A, const Ellipsoid& B, double lambda_guess) {
  ContactGeometry g;
  g.lambda = usable_guess(lambda_guess) ? lambda_guess : 0.5;  // kept if rejected
  g.iterations = 0;
  const Vec3 r = B.centre - A.centre;
  const double r2 = norm2(r);
  const double reach = largest_semi_axis(A) + largest_semi_axis(B);
  // Lower bound of F from the bounding spheres (F only grows when the bodies shrink).
  g.contact_function = r2 / (reach * reach);
  if (r2 >= reach * reach) return g;
  double RA[9], RB[9];
  rotation_matrix(A.orientation, RA);
  rotation_matrix(B.orientation, RB);
  if (r2 <= kCoincident * kCoincident * reach * reach) {
    // F = 0 for every lambda: no direction to follow; take A's thinnest axis.
    g.contact_function = 0;
    finish(g, A, RA, detail::inverse_shape_matrix(A, RA), B, RB, detail::inverse_shape_matrix(B, RB),
           shortest_axis(A, RA));
    return g;
  }
  const CentreLine line = centre_line(A, RA, B, RB, r);
  if (separated(A, RA, B, RB, r, r2, line)) {
    g.contact_function = std::max(g.contact_function, 1.0);  // separated: F > 1
    return g;
  }
  // Without a warm start, lambda = h_A / (h_A + h_B) along the centre line:
  // exact for spheres (r_A / (r_A + r_B)), close for ellipsoids.
  const double start = usable_guess(lambda_guess) ? lambda_guess : line.ha / (line.ha + line.hb);
  const Sym3 ainv = detail::inverse_shape_matrix(A, RA), binv = detail::inverse_shape_matrix(B, RB);
  const Evaluation e = maximise(ainv, binv, r, start, g.iterations, g.converged);
  g.lambda = e.lambda;
  g.contact_function = e.F;
  // n is along S_A (x_c - r_A) = (1 - lambda) s at the touching point x_c of
  // the scaled ellipsoids; s . r > 0 so it points from A towards B.
  finish(g, A, RA, ainv, B, RB, binv, (1.0 / norm(e.s)) * e.s);
  return g;
}

}  // namespace ovoid::geometry
