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

// Newton stops when its step in lambda is below this; the step is the error
// of the current iterate, so lambda is accurate to ~1e-10 (the last accepted
// iterate usually to round-off, Newton converging quadratically).
constexpr double kLambdaTolerance = 1e-10;
constexpr int kMaxIterations = 60;  // bisection alone reaches 1e-18 in 60
// Centres closer than this fraction of the reach count as coincident.
constexpr double kCoincident = 1e-12;

// A usable warm start: inside (0, 1), else 0.5 (also for NaN).
double start_lambda(double guess) { return guess > 1e-6 && guess < 1 - 1e-6 ? guess : 0.5; }

double largest_semi_axis(const Ellipsoid& e) { return std::max({e.a, e.b, e.c}); }

// Column k of a row-major rotation matrix: body axis k in the world frame.
Vec3 axis(const double R[9], int k) { return {R[k], R[3 + k], R[6 + k]}; }

// Support function of an ellipsoid (semi-axes e) along the world direction u,
// given u's components along its body axes: sqrt(sum e_k^2 u_k^2).
double support_h(const Ellipsoid& e, double u0, double u1, double u2) {
  return std::sqrt(e.a * e.a * u0 * u0 + e.b * e.b * u1 * u1 + e.c * e.c * u2 * u2);
}

// Separating-axis test on the centre line and on the six axes of the two
// oriented bounding boxes (the body axes). Along each axis the ellipsoids'
// exact extents are used, which is tighter than the boxes' half-widths.
// The nine edge-cross axes of the box test are left out: for smooth bodies
// they rarely separate what the face axes do not, and they cost as much.
bool separated(const Ellipsoid& A, const double RA[9], const Ellipsoid& B, const double RB[9],
               Vec3 r, double r2) {
  const Vec3 u = r / std::sqrt(r2);
  const double hA = support_h(A, dot(axis(RA, 0), u), dot(axis(RA, 1), u), dot(axis(RA, 2), u));
  const double hB = support_h(B, dot(axis(RB, 0), u), dot(axis(RB, 1), u), dot(axis(RB, 2), u));
  if (hA + hB < std::sqrt(r2)) return true;
  const double ea[3] = {A.a, A.b, A.c}, eb[3] = {B.a, B.b, B.c};
  Vec3 ca[3], cb[3];
  for (int k = 0; k < 3; ++k) { ca[k] = axis(RA, k); cb[k] = axis(RB, k); }
  double C[3][3];  // C[i][j] = A axis i . B axis j
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) C[i][j] = dot(ca[i], cb[j]);
  for (int i = 0; i < 3; ++i) {  // axes of A
    if (std::fabs(dot(ca[i], r)) > ea[i] + support_h(B, C[i][0], C[i][1], C[i][2])) return true;
  }
  for (int j = 0; j < 3; ++j) {  // axes of B
    if (std::fabs(dot(cb[j], r)) > eb[j] + support_h(A, C[0][j], C[1][j], C[2][j])) return true;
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
  const Vec3 t = detail::mul(ginv, e.ub - e.ua);
  e.d2 = -2.0 * (m * p + lambda * q) - 2.0 * (m * m * dot(e.ua, t) - lambda * lambda * dot(e.ub, t));
  return e;
}

// Maximises F on [0, 1]. F'(0) = r.A r > 0 and F'(1) = -r.B r < 0, so the
// root of F' is bracketed from the start; a Newton step that leaves the
// bracket (or a non-negative F'') is replaced by bisection.
Evaluation maximise(const Sym3& ainv, const Sym3& binv, Vec3 r, double guess, int& iterations,
                    bool& converged) {
  double lo = 0, hi = 1;
  double lambda = guess;
  Evaluation e;
  converged = false;
  for (iterations = 1; iterations <= kMaxIterations; ++iterations) {
    e = evaluate(ainv, binv, r, lambda);
    if (e.d1 == 0) { converged = true; break; }
    (e.d1 > 0 ? lo : hi) = lambda;
    const bool newton = e.d2 < 0;
    const double step = newton ? -e.d1 / e.d2 : 0.0;
    // A Newton step this small is the error of lambda itself: done (also
    // when the step rounds to nothing and so cannot enter the bracket).
    if ((newton && std::fabs(step) <= kLambdaTolerance) || hi - lo <= kLambdaTolerance) {
      converged = true;
      break;
    }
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

// Deepest points, overlap, contact point and R* along the unit normal n.
// The support point of A along n is r_A + A^-1 n / h_A with h_A = sqrt(n.A^-1 n),
// and there |S_A (x - r_A)| = 1 / h_A (S_A the shape matrix); likewise for B along -n.
void finish(ContactGeometry& g, const Ellipsoid& A, const detail::EllipsoidMatrices& ma,
            const Ellipsoid& B, const detail::EllipsoidMatrices& mb, Vec3 n) {
  const Vec3 wa = detail::mul(ma.inv, n), wb = detail::mul(mb.inv, n);
  const double ha = std::sqrt(dot(n, wa)), hb = std::sqrt(dot(n, wb));
  g.normal = n;
  g.deepest_a = A.centre + wa / ha;
  g.deepest_b = B.centre - wb / hb;
  g.overlap = ha + hb - dot(B.centre - A.centre, n);  // = (C_i - C_j).n
  g.touching = g.overlap > 0;
  g.point = 0.5 * (g.deepest_a + g.deepest_b);
  Vec3 t1, t2;
  detail::tangent_basis(n, t1, t2);
  g.r_star = detail::hertz_radius(detail::curvature_tensor(ma.shape, t1, t2, 1.0 / ha),
                                  detail::curvature_tensor(mb.shape, t1, t2, 1.0 / hb));
}

}  // namespace

ContactGeometry ellipsoid_ellipsoid(const Ellipsoid& A, const Ellipsoid& B, double lambda_guess) {
  ContactGeometry g;
  g.lambda = start_lambda(lambda_guess);  // kept as the next warm start if rejected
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
  const bool coincident = r2 <= kCoincident * kCoincident * reach * reach;
  if (!coincident && separated(A, RA, B, RB, r, r2)) {
    g.contact_function = std::max(g.contact_function, 1.0);  // separated: F > 1
    return g;
  }
  const detail::EllipsoidMatrices ma = detail::ellipsoid_matrices(A, RA);
  const detail::EllipsoidMatrices mb = detail::ellipsoid_matrices(B, RB);
  if (coincident) {  // F = 0 for every lambda: no direction to follow
    g.contact_function = 0;
    finish(g, A, ma, B, mb, shortest_axis(A, RA));
    return g;
  }
  const Evaluation e = maximise(ma.inv, mb.inv, r, g.lambda, g.iterations, g.converged);
  g.lambda = e.lambda;
  g.contact_function = e.F;
  // n is along S_A (x_c - r_A) = (1 - lambda) s at the touching point x_c of
  // the scaled ellipsoids; s . r > 0 so it points from A towards B.
  finish(g, A, ma, B, mb, e.s / norm(e.s));
  return g;
}

}  // namespace ovoid::geometry
