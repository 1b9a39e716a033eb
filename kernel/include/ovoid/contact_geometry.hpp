// Contact geometry of ellipsoids, spheres and planes: pure geometry, shared by
// the kernel's contact phase, the tests and any plugin that wants it.
//
// Ellipsoid-ellipsoid: Perram-Wertheim contact function
//   F(lambda) = lambda (1 - lambda) r^T [ (1-lambda) A^-1 + lambda B^-1 ]^-1 r,
// maximised over lambda in [0, 1] (a 1-D bracketed maximum that always
// converges); the ellipsoids overlap iff max F < 1. The normal comes from the
// touching point of the scaled ellipsoids; the "deepest" points C_i, C_j (seed,
// Lin & Ng 1995) are the support points of each body along that normal, the
// contact point is their midpoint and the overlap their distance along n.
#pragma once
#include "ovoid/vec3.hpp"

namespace ovoid::geometry {

struct Ellipsoid {
  Vec3 centre;       // m
  Quat orientation;  // body -> world
  double a = 0, b = 0, c = 0;  // semi-axes along body x', y', z', m
};

struct ContactGeometry {
  bool touching = false;
  Vec3 normal;          // unit, from body A towards body B (for a plane: into the plane)
  double overlap = 0;   // delta_n, m (> 0 when touching)
  Vec3 point;           // contact point C_ij, m
  Vec3 deepest_a, deepest_b;  // C_i, C_j, m
  double r_star = 0;    // effective radius R* = 1 / (2 sqrt(A' B')), m (Hertz)
  double lambda = 0.5;  // Perram-Wertheim maximiser (warm start for the next step)
  double contact_function = 0;  // max F; < 1 means overlap
  int iterations = 0;
  bool converged = true;
};

// Spheres: closed form. ra, rb radii (m).
ContactGeometry sphere_sphere(Vec3 ca, double ra, Vec3 cb, double rb);
// General ellipsoids; lambda_guess warm-starts the 1-D search.
ContactGeometry ellipsoid_ellipsoid(const Ellipsoid& A, const Ellipsoid& B,
                                    double lambda_guess = -1);
// Ellipsoid against the plane {x : dot(x - plane_point, n) = 0}, n the unit
// normal pointing out of the solid side, into the domain. Closed form.
ContactGeometry ellipsoid_plane(const Ellipsoid& A, Vec3 plane_point, Vec3 plane_normal);

// Support point: the point of the ellipsoid surface farthest along unit dir d.
Vec3 support_point(const Ellipsoid& A, Vec3 d);
// Principal curvatures (1/m) of the surface at a surface point, and their
// directions (world frame, unit, tangent).
void principal_curvatures(const Ellipsoid& A, Vec3 surface_point, double& k1, double& k2,
                          Vec3& dir1, Vec3& dir2);

}  // namespace ovoid::geometry
