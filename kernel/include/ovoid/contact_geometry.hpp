// Contact geometry of ellipsoids, spheres and planes: pure geometry, shared by
// the kernel's contact phase, the tests and any plugin that wants it.
// Full description and accuracy figures: docs/contact-geometry.md.
//
// Ellipsoid-ellipsoid (geometric potential idea of Lin & Ng 1995, as in the
// seed; contact function of Perram & Wertheim 1985):
//   F(lambda) = lambda (1 - lambda) r^T [ (1-lambda) A^-1 + lambda B^-1 ]^-1 r,
// r = r_B - r_A, A and B the shape matrices (x inside A iff
// (x - r_A)^T A (x - r_A) <= 1). F is concave; the ellipsoids overlap iff
// max F < 1; sqrt(max F) is the factor by which both would have to be scaled
// about their centres to just touch, and F at any lambda is a lower bound of
// max F. F is a ratio of two polynomials in lambda whose coefficients follow
// once per pair from A^-1, B^-1 and their adjugates; its maximum over [0, 1]
// is found by Newton on F' = 0 (third-order final step) safeguarded by
// bisection (always converges; at most 60 iterations). Before the search:
// bounding spheres (largest semi-axes); a pair with F >= 1.01 at the starting
// lambda is returned as clearly apart with that lower bound.
// From lambda*: the scaled ellipsoids touch at x_c, where the normal is
// n ~ A (x_c - r_A) ~ s = G^-1 r; the "deepest" points C_i, C_j are the
// support points of A along +n and of B along -n; overlap
// delta = (C_i - C_j).n = (r.n)(1/sqrt(F) - 1); contact point = midpoint.
// This is the support-point (common-normal) approximation of the deepest
// points: it agrees with the exact geometric-potential deepest points and the
// penetration depth to second order in delta (see the doc for figures).
// R* = 1 / (2 sqrt(A'B')) (Hertz), A', B' the eigenvalues of (K_A + K_B)/2,
// K the curvature tensors of both surfaces at C_i, C_j in the common tangent
// plane: A'+B' = (k1+k2+k1'+k2')/2 and B'-A' from the angle between the
// principal directions, computed without angles as R* = 1/sqrt(det(K_A+K_B)),
// the determinant of h_A A + h_B B restricted to the tangent plane.
// Equal spheres: R/2; sphere on a plane: R.
#pragma once
#include "ovoid/vec3.hpp"

namespace ovoid::geometry {

struct Ellipsoid {
  Vec3 centre;       // m
  Quat orientation;  // body -> world
  double a = 0, b = 0, c = 0;  // semi-axes along body x', y', z', m
};

// When touching is false only touching, lambda, contact_function, iterations
// and converged are defined (a pair that reached the lambda search, i.e.
// iterations > 0, also gets normal, overlap <= 0, the deepest points and the
// contact point; r_star stays 0).
struct ContactGeometry {
  bool touching = false;
  Vec3 normal;          // unit, from body A towards body B (for a plane: into the plane)
  double overlap = 0;   // delta_n, m (> 0 when touching)
  Vec3 point;           // contact point C_ij, m
  Vec3 deepest_a, deepest_b;  // C_i, C_j, m
  double r_star = 0;    // effective radius R* = 1 / (2 sqrt(A' B')), m (Hertz)
  // Perram-Wertheim maximiser (warm start for the next step); for a pair found
  // clearly apart before the search, the starting lambda.
  double lambda = 0.5;
  // max F; < 1 means overlap. For a pair rejected before the search, a lower
  // bound: from the bounding spheres, or F at the starting lambda (>= 1.01)
  // for a clearly separated pair. Always <= max F, so (sqrt(F) - 1) times the
  // smallest semi-axes is a proven gap.
  double contact_function = 0;
  int iterations = 0;     // evaluations of F in the lambda search (0: not searched)
  bool converged = true;  // false: the iteration cap was hit (geometry still finite)
};

// Spheres: closed form. ra, rb radii (m). R* = ra rb / (ra + rb); lambda =
// ra / (ra + rb). Coincident centres: normal +z. All fields always filled.
ContactGeometry sphere_sphere(Vec3 ca, double ra, Vec3 cb, double rb);
// General ellipsoids. lambda_guess warm-starts the 1-D search: pass the
// previous step's lambda of this pair (after a small step the search usually
// ends after one evaluation); a value outside (0, 1) (the default,
// also NaN or a zeroed history) starts from h_A/(h_A + h_B), the supports
// along the centre line (exact for spheres). Coincident centres (closer than
// 1e-12 of the summed largest semi-axes): normal along A's shortest axis.
// Never NaN for positive semi-axes and unit quaternions.
ContactGeometry ellipsoid_ellipsoid(const Ellipsoid& A, const Ellipsoid& B,
                                    double lambda_guess = -1);
// An ellipsoid with the world-frame matrices every pair it takes part in
// reuses. Build it once per step per particle (prepare, ~20 ns) and pass it
// to the overload below, which saves that work in every pair; the result is
// the same as from the Ellipsoid overload (which prepares both bodies itself
// after the bounding-sphere test), to the last bit.
struct PreparedEllipsoid {
  Vec3 centre;  // m
  // A^-1 = R diag(a^2, b^2, c^2) R^T (support function h(n) = sqrt(n.A^-1 n)),
  // symmetric, stored xx, xy, xz, yy, yz, zz; m^2.
  double inv_shape[6] = {0, 0, 0, 0, 0, 0};
  // adj(A^-1) = (abc)^2 A = R diag(b^2 c^2, a^2 c^2, a^2 b^2) R^T, same layout; m^4.
  double adj_inv_shape[6] = {0, 0, 0, 0, 0, 0};
  double volume2 = 0;   // (abc)^2 = det A^-1, m^6
  double inv_volume2 = 0;  // 1 / (abc)^2, 1/m^6
  double largest = 0;   // largest semi-axis (bounding sphere), m
  Vec3 shortest_axis;   // world direction of the smallest semi-axis (z' on a tie)
};
PreparedEllipsoid prepare(const Ellipsoid& e);
// Same as ellipsoid_ellipsoid(A, B, lambda_guess) for prepared bodies; B is
// taken at B.centre + b_shift (a periodic image without a copy).
ContactGeometry ellipsoid_ellipsoid(const PreparedEllipsoid& A, const PreparedEllipsoid& B,
                                    double lambda_guess = -1, Vec3 b_shift = {});

// Ellipsoid against the plane {x : dot(x - plane_point, n) = 0}, n the unit
// normal pointing out of the solid side, into the domain. Closed form: C_i the
// support point along -n, C_j its projection on the plane, point = midpoint,
// overlap = depth of C_i (< 0: gap), R* = 1/sqrt(k1 k2) at C_i = abc / h(n)^2.
// All fields always filled; lambda = 0; contact_function = (height / h(n))^2.
ContactGeometry ellipsoid_plane(const Ellipsoid& A, Vec3 plane_point, Vec3 plane_normal);

// Support point: the point of the ellipsoid surface farthest along dir d
// (need not be unit): centre + R D^2 R^T d / sqrt(d^T R D^2 R^T d).
Vec3 support_point(const Ellipsoid& A, Vec3 d);
// Principal curvatures k1 >= k2 (1/m) of the surface at a surface point (a
// point off the surface is first projected radially onto it), and their
// directions (world frame, unit, tangent): eigen-pairs of the second
// fundamental form u^T S v / |S x| in the tangent plane.
void principal_curvatures(const Ellipsoid& A, Vec3 surface_point, double& k1, double& k2,
                          Vec3& dir1, Vec3& dir2);

}  // namespace ovoid::geometry
