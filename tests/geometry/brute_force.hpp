// Independent brute-force references for the contact geometry tests. None of
// these calls the code under test: they sample and minimise directly over
// directions and surface points (slow, simple, obviously right).
#pragma once
#include <functional>
#include <random>

#include "ovoid/contact_geometry.hpp"

namespace ovoid::geometry::brute {

// Surface point of A whose body-frame direction (from the centre, before
// stretching by the semi-axes) is the unit vector u: centre + R diag(a,b,c) u.
Vec3 surface_point(const Ellipsoid& A, Vec3 u);
// Implicit function (x - c)^T S (x - c): < 1 inside, 1 on the surface.
double implicit(const Ellipsoid& A, Vec3 x);
// Unit outward normal of A's surface at p, from the gradient of implicit().
Vec3 outward_normal(const Ellipsoid& A, Vec3 p);
// Support function max over the surface of (x - centre).n, from the body-frame
// formula sqrt(sum (a_k n_k)^2).
double support_h(const Ellipsoid& A, Vec3 n);

// Global minimum of f over unit vectors: a Fibonacci grid of grid_size
// directions, then compass search from the best few grid points.
struct SphereMin {
  Vec3 arg;
  double value = 0;
};
SphereMin minimise_on_sphere(const std::function<double(Vec3)>& f, int grid_size = 20000);

// Penetration depth (minimum translation separating A and B) by minimising
// delta(n) = h_A(n) + h_B(-n) - (r_B - r_A).n over unit n; negative for a
// separated pair (then minus the largest separation along any axis). The
// deepest points are the support points along +-n (common-normal points).
struct Depth {
  double depth = 0;
  Vec3 normal, point_a, point_b;
};
Depth penetration_depth(const Ellipsoid& A, const Ellipsoid& B);

// Point of the surface of A where B's implicit function is least: the point
// of A deepest inside B in the geometric-potential sense (Lin & Ng 1995).
struct Deepest {
  Vec3 point;
  double potential = 0;  // implicit function of B there (< 1: inside B)
};
Deepest deepest_point(const Ellipsoid& A, const Ellipsoid& B);

// The support point of A along d by dense search over the surface.
Vec3 support_by_search(const Ellipsoid& A, Vec3 d);

// Whether any of n points sampled uniformly inside A lies inside B.
bool sampled_overlap(const Ellipsoid& A, const Ellipsoid& B, int n, std::mt19937_64& rng);

// Normal curvature (1/m) of A's surface at the surface point p along the unit
// tangent t, from the surface heights at offsets +-h along t (finite
// differences on the exact surface, found by bisection along the normal).
double normal_curvature_numeric(const Ellipsoid& A, Vec3 p, Vec3 t);

// Hertz R* = 1 / sqrt(det(K_A + K_B)) with each body's curvature tensor
// rebuilt from normal_curvature_numeric along three tangent directions at
// pa (on A) and pb (on B), in the tangent plane of A's surface normal at pa.
double hertz_radius_numeric(const Ellipsoid& A, Vec3 pa, const Ellipsoid& B, Vec3 pb);

// Uniformly random unit quaternion (Shoemake 1992).
Quat random_rotation(std::mt19937_64& rng);

}  // namespace ovoid::geometry::brute
