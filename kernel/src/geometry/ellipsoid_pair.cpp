// Ellipsoid-ellipsoid contact: bounding spheres, then the Perram-Wertheim
// maximum as the maximum of a scalar rational function of lambda, then
// deepest points, overlap and Hertz R* along the resulting normal.
//
// With X = A^-1, Y = B^-1 (world frame, from PreparedEllipsoid), mu = 1 - lambda
// and G = mu X + lambda Y:
//   det G    = mu^3 d0 + mu^2 lambda d1 + mu lambda^2 d2 + lambda^3 d3,
//   adj(G) r = mu^2 u0 + mu lambda u1 + lambda^2 u2,
// d0 = det X, d1 = <adj X, Y>, d2 = <X, adj Y>, d3 = det Y, u0 = adj(X) r,
// u1 = M r with M the mixed adjugate of X and Y (the polarised cofactors),
// u2 = adj(Y) r. So F = lambda mu r.adj(G) r / det G = P / Delta with P and
// Delta polynomials of degree 4 and 3, set up once per pair: each Newton step
// then costs a few dozen flops and one division, and s = G^-1 r (the normal)
// is adj(G) r up to a positive factor.
#include <algorithm>
#include <cmath>

#include "ovoid/contact_geometry.hpp"

namespace ovoid::geometry {

namespace {

constexpr int kMaxIterations = 60;  // bisection alone reaches 1e-18 in 60
// The search ends with a third-order (Chebyshev) step h + k, k = -H'' h^2 /
// (2 H'), once the Newton step h is at most kFinalStep and the estimated
// error 4 (k/h)^2 |h| of the step is below kFinalError: lambda is then exact
// to ~1e-13, and the warm start of a pair that moved little usually ends the
// search after the first evaluation. (The bound on h guards the error term
// in the third derivative of H, which the estimate does not see.)
constexpr double kFinalStep = 1e-5;
constexpr double kFinalError = 1e-13;
// Bisection stops when the bracket is this narrow.
constexpr double kBracket = 1e-15;
// Centres closer than this fraction of the reach count as coincident.
constexpr double kCoincident = 1e-12;
// F at the starting lambda is a lower bound of max F. At or above this the
// pair is clearly apart (scaled by sqrt(1.01) about their centres the bodies
// still do not touch) and is returned without the search, with that bound.
constexpr double kClearlyApart = 1.01;

bool usable_guess(double guess) { return guess > 1e-6 && guess < 1 - 1e-6; }  // false for NaN

// Symmetric 3x3 matrices are 6 doubles [xx, xy, xz, yy, yz, zz], read in
// place from the PreparedEllipsoid (no copies: fewer register spills).
enum : int { XX = 0, XY = 1, XZ = 2, YY = 3, YZ = 4, ZZ = 5 };

Vec3 mul(const double* m, Vec3 v) {
  return {m[XX] * v.x + m[XY] * v.y + m[XZ] * v.z, m[XY] * v.x + m[YY] * v.y + m[YZ] * v.z,
          m[XZ] * v.x + m[YZ] * v.y + m[ZZ] * v.z};
}

// Frobenius product tr(P Q) of symmetric matrices.
double inner(const double* p, const double* q) {
  return p[XX] * q[XX] + p[YY] * q[YY] + p[ZZ] * q[ZZ] + 2.0 * (p[XY] * q[XY] + p[XZ] * q[XZ] + p[YZ] * q[YZ]);
}

// Deepest points, overlap, contact point and (if touching) R* along the
// normal n = w / |w| (w need not be unit). The support point of A along n is
// r_A + X n / h_A, h_A = sqrt(n.X n), that of B along -n is r_B - Y n / h_B;
// there |S (x - centre)| = 1 / h. The curvature tensors are h_A S_A and
// h_B S_B restricted to the tangent plane, S_A = X^-1 = adj(X) / det X and
// S_B = adj(Y) / det Y, so with
// Z = h_A adj(X) + h_B (det X / det Y) adj(Y) = det X (h_A S_A + h_B S_B),
// R* = 1 / sqrt(det(K_A + K_B)) = det X / sqrt(n^T adj(Z) n), n^T adj(Z) n
// being the determinant of Z restricted to the plane normal to n.
void finish(ContactGeometry& g, const PreparedEllipsoid& A, const PreparedEllipsoid& B, Vec3 cb,
            Vec3 r, Vec3 w) {
  const Vec3 xw = mul(A.inv_shape, w), yw = mul(B.inv_shape, w);
  // Three independent reciprocals (shorter dependency chain than one shared).
  const double inv_len = 1.0 / std::sqrt(dot(w, w));
  const double pa = std::sqrt(dot(w, xw)), pb = std::sqrt(dot(w, yw));  // |w| h_A, |w| h_B
  const Vec3 n = inv_len * w;
  g.normal = n;
  g.overlap = (pa + pb - dot(r, w)) * inv_len;  // = h_A + h_B - r.n = (C_i - C_j).n
  g.touching = g.overlap > 0;
  g.deepest_a = A.centre + (1.0 / pa) * xw;
  g.deepest_b = cb - (1.0 / pb) * yw;
  g.point = 0.5 * (g.deepest_a + g.deepest_b);
  if (!g.touching) return;
  const double ha = pa * inv_len, kb = pb * inv_len * (A.volume2 / B.volume2);  // h_A, h_B det X / det Y
  const double* ax = A.adj_inv_shape;
  const double* ay = B.adj_inv_shape;
  double z[6];
  for (int k = 0; k < 6; ++k) z[k] = ha * ax[k] + kb * ay[k];
  const double c00 = z[YY] * z[ZZ] - z[YZ] * z[YZ];
  const double c11 = z[XX] * z[ZZ] - z[XZ] * z[XZ];
  const double c22 = z[XX] * z[YY] - z[XY] * z[XY];
  const double c01 = z[XZ] * z[YZ] - z[XY] * z[ZZ];
  const double c02 = z[XY] * z[YZ] - z[XZ] * z[YY];
  const double c12 = z[XY] * z[XZ] - z[XX] * z[YZ];
  const double det_t = n.x * n.x * c00 + n.y * n.y * c11 + n.z * n.z * c22 +
                       2.0 * (n.x * n.y * c01 + n.x * n.z * c02 + n.y * n.z * c12);
  g.r_star = A.volume2 / std::sqrt(det_t);
}

// F(lambda) = P / Delta with mu = 1 - lambda,
//   P = mu lambda N,  N = mu^2 n0 + mu lambda n1 + lambda^2 n2,
//   Delta = mu^3 d0 + mu^2 lambda d1 + mu lambda^2 d2 + lambda^3 d3 (> 0).
// F' = H / Delta^2 with H = P' Delta - P Delta'; the search finds the root of
// H, whose sign is that of F'. Evaluated in this (Bernstein-like) form in mu
// and lambda: every term of N and Delta is non-negative on [0, 1], so there is
// no cancellation; the same polynomials in powers of lambda lose up to ~1e-6
// in lambda for aspect ratios of 100.
struct Rational {
  double n0, n1, n2, d0, d1, d2, d3;

  double value(double l) const {
    const double m = 1.0 - l;
    const double N = m * (m * n0 + l * n1) + l * l * n2;
    const double D = m * (m * (m * d0 + l * d1) + l * l * d2) + l * l * l * d3;
    return m * l * N / D;
  }

  // H, H', H'' at l.
  void derivatives(double l, double& h0, double& h1, double& h2) const {
    const double m = 1.0 - l, ml = m * l, dml = m - l, m2 = m * m, l2 = l * l;
    const double N = m2 * n0 + ml * n1 + l2 * n2;
    const double N1 = 2.0 * (l * n2 - m * n0) + dml * n1;
    const double N2 = 2.0 * (n0 - n1 + n2);
    const double P = ml * N, P1 = dml * N + ml * N1;
    const double P2 = 2.0 * (dml * N1 - N) + ml * N2;
    const double P3 = 3.0 * (dml * N2 - 2.0 * N1);
    const double D = m * (m2 * d0 + ml * d1) + l * (ml * d2 + l2 * d3);
    const double D1 = 3.0 * (l2 * d3 - m2 * d0) + (m2 - 2.0 * ml) * d1 + (2.0 * ml - l2) * d2;
    const double D2 = 6.0 * (m * d0 + l * d3) + (2.0 * l - 4.0 * m) * d1 + (2.0 * m - 4.0 * l) * d2;
    const double D3 = 6.0 * ((d1 - d0) + (d3 - d2));
    h0 = P1 * D - P * D1;
    h1 = P2 * D - P * D2;
    h2 = (P3 * D - P * D3) + (P2 * D1 - P1 * D2);
  }
};

// Maximises F on [0, 1]. F'(0) = r.A r > 0 and F'(1) = -r.B r < 0, so the
// root of H is bracketed from the start; Newton steps on H (with the
// Chebyshev correction where it is small) that leave the bracket, or meet
// H' >= 0, are replaced by bisection.
double maximise(const Rational& f, double start, int& iterations, bool& converged) {
  double lo = 0, hi = 1, l = start;
  converged = false;
  for (iterations = 1; iterations <= kMaxIterations; ++iterations) {
    double h0, h1, h2;
    f.derivatives(l, h0, h1, h2);
    (h0 > 0 ? lo : hi) = l;
    double next = 0.5 * (lo + hi);
    if (h1 < 0) {
      const double inv = 1.0 / h1;
      const double h = -h0 * inv;
      const double c = -0.5 * h2 * inv * h;  // k / h
      const double k = c * h;
      if (std::fabs(h) <= kFinalStep && 4.0 * c * c * std::fabs(h) <= kFinalError) {
        l = std::clamp(l + h + k, lo, hi);
        converged = true;
        break;
      }
      const double trial = l + (std::fabs(c) < 0.25 ? h + k : h);
      if (trial > lo && trial < hi) next = trial;
    }
    if (hi - lo <= kBracket) { converged = true; break; }
    l = next;
  }
  iterations = std::min(iterations, kMaxIterations);
  return l;
}

// Fills g (default-constructed; one named result object in every caller, so
// it is built in place).
void pair(ContactGeometry& g, const PreparedEllipsoid& A, const PreparedEllipsoid& B, Vec3 cb,
          double lambda_guess) {
  g.lambda = usable_guess(lambda_guess) ? lambda_guess : 0.5;  // kept if rejected
  g.iterations = 0;
  const Vec3 r = cb - A.centre;
  const double r2 = norm2(r);
  const double reach = A.largest + B.largest;
  // Lower bound of F from the bounding spheres (F only grows when the bodies shrink).
  g.contact_function = r2 / (reach * reach);
  if (r2 >= reach * reach) return;
  if (r2 <= kCoincident * kCoincident * reach * reach) {
    // F = 0 for every lambda: no direction to follow; take A's thinnest axis.
    g.contact_function = 0;
    finish(g, A, B, cb, r, A.shortest_axis);
    return;
  }
  const double* x = A.inv_shape;
  const double* y = B.inv_shape;
  // Mixed adjugate: adj(mu X + lambda Y) = mu^2 adj X + mu lambda M + lambda^2 adj Y.
  const double M[6] = {x[YY] * y[ZZ] + x[ZZ] * y[YY] - 2.0 * x[YZ] * y[YZ],
                       x[XZ] * y[YZ] + x[YZ] * y[XZ] - x[XY] * y[ZZ] - x[ZZ] * y[XY],
                       x[XY] * y[YZ] + x[YZ] * y[XY] - x[XZ] * y[YY] - x[YY] * y[XZ],
                       x[XX] * y[ZZ] + x[ZZ] * y[XX] - 2.0 * x[XZ] * y[XZ],
                       x[XY] * y[XZ] + x[XZ] * y[XY] - x[XX] * y[YZ] - x[YZ] * y[XX],
                       x[XX] * y[YY] + x[YY] * y[XX] - 2.0 * x[XY] * y[XY]};
  const Vec3 u0 = mul(A.adj_inv_shape, r), u1 = mul(M, r), u2 = mul(B.adj_inv_shape, r);
  const Rational F{dot(r, u0), dot(r, u1), dot(r, u2), A.volume2, inner(A.adj_inv_shape, y),
                   inner(x, B.adj_inv_shape), B.volume2};
  double start = lambda_guess;
  if (!usable_guess(start)) {
    // lambda = h_A / (h_A + h_B) along the centre line: exact for spheres
    // (r_A / (r_A + r_B)), close for ellipsoids.
    const double ha = std::sqrt(dot(r, mul(x, r))), hb = std::sqrt(dot(r, mul(y, r)));
    start = ha / (ha + hb);
  }
  const double f0 = F.value(start);
  if (f0 >= kClearlyApart) {
    g.lambda = start;
    g.contact_function = f0;
    return;
  }
  const double l = maximise(F, start, g.iterations, g.converged);
  const double m = 1.0 - l;
  g.lambda = l;
  g.contact_function = F.value(l);
  // s = G^-1 r ~ adj(G) r; n is along S_A (x_c - r_A) = (1 - lambda) s at the
  // touching point x_c of the scaled ellipsoids; s . r > 0, so it points from
  // A towards B.
  finish(g, A, B, cb, r, (m * m) * u0 + (m * l) * u1 + (l * l) * u2);
}

}  // namespace

PreparedEllipsoid prepare(const Ellipsoid& e) {
  PreparedEllipsoid p;
  p.centre = e.centre;
  double R[9];
  rotation_matrix(e.orientation, R);
  const double a2 = e.a * e.a, b2 = e.b * e.b, c2 = e.c * e.c;
  // R diag(d) R^T for d = semi-axes^2 and their cofactors, sharing R_ik R_jk.
  const int row[6] = {0, 0, 0, 1, 1, 2}, col[6] = {0, 1, 2, 1, 2, 2};
  const double cof[3] = {b2 * c2, a2 * c2, a2 * b2};
  for (int e = 0; e < 6; ++e) {
    const double* ri = R + 3 * row[e];
    const double* rj = R + 3 * col[e];
    const double q0 = ri[0] * rj[0], q1 = ri[1] * rj[1], q2 = ri[2] * rj[2];
    p.inv_shape[e] = q0 * a2 + q1 * b2 + q2 * c2;
    p.adj_inv_shape[e] = q0 * cof[0] + q1 * cof[1] + q2 * cof[2];
  }
  p.volume2 = a2 * b2 * c2;
  p.largest = std::max({e.a, e.b, e.c});
  const int k = e.c <= e.a && e.c <= e.b ? 2 : (e.b <= e.a ? 1 : 0);
  p.shortest_axis = {R[k], R[3 + k], R[6 + k]};
  return p;
}

ContactGeometry ellipsoid_ellipsoid(const PreparedEllipsoid& A, const PreparedEllipsoid& B,
                                    double lambda_guess, Vec3 b_shift) {
  ContactGeometry g;
  pair(g, A, B, B.centre + b_shift, lambda_guess);
  return g;
}

ContactGeometry ellipsoid_ellipsoid(const Ellipsoid& A, const Ellipsoid& B, double lambda_guess) {
  ContactGeometry g;
  const Vec3 r = B.centre - A.centre;
  const double reach = std::max({A.a, A.b, A.c}) + std::max({B.a, B.b, B.c});
  if (norm2(r) >= reach * reach) {  // as in pair(), without preparing the bodies
    g.lambda = usable_guess(lambda_guess) ? lambda_guess : 0.5;
    g.iterations = 0;
    g.contact_function = norm2(r) / (reach * reach);
    return g;
  }
  pair(g, prepare(A), prepare(B), B.centre, lambda_guess);
  return g;
}

}  // namespace ovoid::geometry
