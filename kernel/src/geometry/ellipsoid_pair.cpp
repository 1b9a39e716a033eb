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

// Mixed adjugate of symmetric p and q (the polarised cofactors):
// adj(p + t q) = adj p + t m + t^2 adj q. Inlined: called out of line, its
// scalar stores are read back as vectors, which stalls store forwarding.
[[gnu::always_inline]] inline void mixed_adjugate(const double* p, const double* q, double* m) {
  m[XX] = p[YY] * q[ZZ] + p[ZZ] * q[YY] - 2.0 * p[YZ] * q[YZ];
  m[XY] = p[XZ] * q[YZ] + p[YZ] * q[XZ] - p[XY] * q[ZZ] - p[ZZ] * q[XY];
  m[XZ] = p[XY] * q[YZ] + p[YZ] * q[XY] - p[XZ] * q[YY] - p[YY] * q[XZ];
  m[YY] = p[XX] * q[ZZ] + p[ZZ] * q[XX] - 2.0 * p[XZ] * q[XZ];
  m[YZ] = p[XY] * q[XZ] + p[XZ] * q[XY] - p[XX] * q[YZ] - p[YZ] * q[XX];
  m[ZZ] = p[XX] * q[YY] + p[YY] * q[XX] - 2.0 * p[XY] * q[XY];
}

// Quadratic form v^T m v of a symmetric m.
double quadratic(const double* m, Vec3 v) {
  return m[XX] * v.x * v.x + m[YY] * v.y * v.y + m[ZZ] * v.z * v.z +
         2.0 * (m[XY] * v.x * v.y + m[XZ] * v.x * v.z + m[YZ] * v.y * v.z);
}

// Deepest points, overlap, contact point and (if touching) R* along the
// normal n = w / |w| (w need not be unit). The support point of A along n is
// r_A + X n / h_A, h_A = sqrt(n.X n), that of B along -n is r_B - Y n / h_B;
// there |S (x - centre)| = 1 / h. The curvature tensors are h_A S_A and
// h_B S_B restricted to the tangent plane, S_A = X^-1 = adj(X) / det X and
// S_B = adj(Y) / det Y, and R* = 1 / sqrt(det(K_A + K_B)), det(K_A + K_B) =
// n^T adj(h_A S_A + h_B S_B) n (the determinant of the sum restricted to the
// plane normal to n). Expanded in h_A and h_B, with n^T adj(S_A) n =
// n.X n / det X = h_A^2 / det X and K the mixed adjugate of adj X and adj Y:
//   det(K_A + K_B) = h_A^4 / det X + h_B^4 / det Y + h_A h_B n^T K n / (det X det Y),
// three positive terms. In terms of w (|w| h_A = sqrt(w.X w)) this is
// Q / |w|^4, so R* = w.w / sqrt(Q): it needs neither |w| nor a matrix formed
// after the search (K depends only on the bodies), which keeps the chain of
// dependent operations after w short. (Q ~ size^18: in double range for
// bodies from 1e-15 m to 1e15 m.)
// Inlined: out of line, its Vec3 arguments go through the stack as scalars
// and are read back as vectors (a store-forwarding stall on every pair).
[[gnu::always_inline]] inline void finish(ContactGeometry& g, const PreparedEllipsoid& A,
                                          const PreparedEllipsoid& B, Vec3 cb, Vec3 r, Vec3 w) {
  const Vec3 xw = mul(A.inv_shape, w), yw = mul(B.inv_shape, w);
  const double ww = dot(w, w), wxw = dot(w, xw), wyw = dot(w, yw);
  // Three independent reciprocals (shorter dependency chain than one shared).
  const double inv_len = 1.0 / std::sqrt(ww);
  const double pa = std::sqrt(wxw), pb = std::sqrt(wyw);  // |w| h_A, |w| h_B
  g.normal = inv_len * w;
  g.overlap = (pa + pb - dot(r, w)) * inv_len;  // = h_A + h_B - r.n = (C_i - C_j).n
  g.touching = g.overlap > 0;
  g.deepest_a = A.centre + (1.0 / pa) * xw;
  g.deepest_b = cb - (1.0 / pb) * yw;
  g.point = 0.5 * (g.deepest_a + g.deepest_b);
  if (!g.touching) return;
  double k[6];
  mixed_adjugate(A.adj_inv_shape, B.adj_inv_shape, k);
  const double ia = A.inv_volume2, ib = B.inv_volume2;
  const double q = wxw * (wxw * ia) + wyw * (wyw * ib) + (quadratic(k, w) * ia) * (pa * pb * ib);
  g.r_star = ww / std::sqrt(q);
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

  // N and Delta at l (P = mu l N).
  void parts(double l, double& N, double& D) const {
    const double m = 1.0 - l;
    N = m * (m * n0 + l * n1) + l * l * n2;
    D = m * (m * (m * d0 + l * d1) + l * l * d2) + l * l * l * d3;
  }

  double value(double l) const {
    double N, D;
    parts(l, N, D);
    return (1.0 - l) * l * N / D;
  }

  // H, H', H'' at l, given N and Delta there (from parts).
  void derivatives(double l, double N, double D, double& h0, double& h1, double& h2) const {
    const double m = 1.0 - l, ml = m * l, dml = m - l, m2 = m * m, l2 = l * l;
    const double N1 = 2.0 * (l * n2 - m * n0) + dml * n1;
    const double N2 = 2.0 * (n0 - n1 + n2);
    const double P = ml * N, P1 = dml * N + ml * N1;
    const double P2 = 2.0 * (dml * N1 - N) + ml * N2;
    const double P3 = 3.0 * (dml * N2 - 2.0 * N1);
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
// H' >= 0, are replaced by bisection. N and D: F.parts at start.
double maximise(const Rational& f, double start, double N, double D, int& iterations,
                bool& converged) {
  double lo = 0, hi = 1, l = start;
  converged = false;
  for (iterations = 1; iterations <= kMaxIterations; ++iterations) {
    double h0, h1, h2;
    f.derivatives(l, N, D, h0, h1, h2);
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
    f.parts(l, N, D);
  }
  iterations = std::min(iterations, kMaxIterations);
  return l;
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
  p.inv_volume2 = 1.0 / p.volume2;
  p.largest = std::max({e.a, e.b, e.c});
  const int k = e.c <= e.a && e.c <= e.b ? 2 : (e.b <= e.a ? 1 : 0);
  p.shortest_axis = {R[k], R[3 + k], R[6 + k]};
  return p;
}

// One named result object, returned from every exit: built in place.
ContactGeometry ellipsoid_ellipsoid(const PreparedEllipsoid& A, const PreparedEllipsoid& B,
                                    double lambda_guess, Vec3 b_shift) {
  ContactGeometry g;
  const Vec3 cb = B.centre + b_shift;
  g.lambda = usable_guess(lambda_guess) ? lambda_guess : 0.5;  // kept if rejected
  g.iterations = 0;
  const Vec3 r = cb - A.centre;
  const double r2 = norm2(r);
  const double reach = A.largest + B.largest;
  // Lower bound of F from the bounding spheres (F only grows when the bodies shrink).
  g.contact_function = r2 / (reach * reach);
  if (r2 >= reach * reach) return g;
  if (r2 <= kCoincident * kCoincident * reach * reach) {
    // F = 0 for every lambda: no direction to follow; take A's thinnest axis.
    g.contact_function = 0;
    finish(g, A, B, cb, r, A.shortest_axis);
    return g;
  }
  const double* x = A.inv_shape;
  const double* y = B.inv_shape;
  // adj(mu X + lambda Y) = mu^2 adj X + mu lambda M + lambda^2 adj Y.
  double M[6];
  mixed_adjugate(x, y, M);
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
  double N, D;
  F.parts(start, N, D);
  const double p0 = (1.0 - start) * start * N;
  if (p0 >= kClearlyApart * D) {  // F(start) >= kClearlyApart, tested without the division
    g.lambda = start;
    g.contact_function = p0 / D;
    return g;
  }
  const double l = maximise(F, start, N, D, g.iterations, g.converged);
  g.lambda = l;
  g.contact_function = F.value(l);
  // s = G^-1 r ~ adj(G) r; n is along S_A (x_c - r_A) = (1 - lambda) s at the
  // touching point x_c of the scaled ellipsoids; s . r > 0, so it points from
  // A towards B.
  Vec3 w;
  if (g.iterations == 1) {
    // One evaluation (the usual warm start): w as its exact expansion about
    // l0 = start, w(l0) + d w'(l0) + d^2 w''/2 with d = l - l0 <= ~1e-5. All
    // but the last two operations are independent of the search, so they run
    // during it and less of the geometry waits for lambda.
    const double l0 = start, m0 = 1.0 - l0, d = l - l0;
    const Vec3 w0 = (m0 * m0) * u0 + (m0 * l0) * u1 + (l0 * l0) * u2;
    const Vec3 w1 = (m0 - l0) * u1 + 2.0 * (l0 * u2 - m0 * u0);
    w = w0 + d * (w1 + d * (u0 - u1 + u2));
  } else {
    const double m = 1.0 - l;
    w = (m * m) * u0 + (m * l) * u1 + (l * l) * u2;
  }
  finish(g, A, B, cb, r, w);
  return g;
}

ContactGeometry ellipsoid_ellipsoid(const Ellipsoid& A, const Ellipsoid& B, double lambda_guess) {
  ContactGeometry g;
  const Vec3 r = B.centre - A.centre;
  const double reach = std::max({A.a, A.b, A.c}) + std::max({B.a, B.b, B.c});
  if (norm2(r) >= reach * reach) {  // as in the overload above, without preparing the bodies
    g.lambda = usable_guess(lambda_guess) ? lambda_guess : 0.5;
    g.iterations = 0;
    g.contact_function = norm2(r) / (reach * reach);
    return g;
  }
  return ellipsoid_ellipsoid(prepare(A), prepare(B), lambda_guess);
}

}  // namespace ovoid::geometry
