// An ellipsoid against a cylindrical wall (a column, a drum, an immersed
// tube): the exact deepest point, reduced to the plane that touches the
// cylinder there, so the contact models see a wall as they see a plane.
//
// Inside a cylinder (axis through a0 along unit e, radius R) the deepest
// point of the ellipsoid x = c + M u, |u| = 1, M = R_q diag(a, b, c), is
// where the distance from the axis rho(x) = |P (x - a0)| (P = I - e e^T) is
// largest; outside it, where it is smallest. With d = P (c - a0), B = P M,
// H = B^T B and g = B^T d this is the extremum of |d + B u|^2 on the unit
// sphere: (H - lambda I) u = -g, |u| = 1, with lambda >= the largest
// eigenvalue of H for the maximum and lambda <= 0 for the minimum — the
// trust-region secular equation, solved in H's eigenbasis by a safeguarded
// Newton iteration on 1/|u(lambda)|. There the ellipsoid's normal is radial,
// so the plane through the wall point R e_r with normal -e_r (inside) or
// +e_r (outside) has that point as the ellipsoid's support point: the plane
// contact on it has the exact overlap rho - R (or R - rho), normal and
// contact point.
#pragma once
#include "ovoid/contact_geometry.hpp"

namespace ovoid::geometry {

struct CylinderWall {
  Vec3 axis_point;      // a point of the axis, m
  Vec3 axis;            // unit
  double radius = 0;    // m
  bool inside = true;   // the particles are inside the cylinder
};

// Signed distance of x from the cylinder's surface, positive on the
// particles' side (m).
double cylinder_gap(const CylinderWall& w, Vec3 x);
// The plane that touches the cylinder at the wall point nearest to x: a
// point of it and its unit normal into the particles' side. Where x is on
// the axis (no nearest point), any radial direction.
void cylinder_tangent_plane(const CylinderWall& w, Vec3 x, Vec3& point, Vec3& normal);

// The contact of ellipsoid A with the wall, exact as above; r_star from the
// relative curvature of the two surfaces at the deepest point (the
// cylinder's 1/R along its circumference, concave inside, convex outside).
ContactGeometry ellipsoid_cylinder(const Ellipsoid& A, const CylinderWall& w);
// A sphere of radius r centred at x: the plane at the nearest wall point;
// r_star = 1 / sqrt(k1 k2) with k = 1/r and 1/r -+ 1/R.
ContactGeometry sphere_cylinder(Vec3 x, double r, const CylinderWall& w);

}  // namespace ovoid::geometry
