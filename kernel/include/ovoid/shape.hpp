// Ellipsoid geometry shared by the kernel and the plugins. Semi-axes a, b, c
// (metres) lie along body axes x', y', z'. Everything here is pure geometry.
// Every function throws std::invalid_argument for a semi-axis that is not
// finite and > 0, or a direction that is zero or not finite.
#pragma once
#include "ovoid/vec3.hpp"

namespace ovoid::shape {

double volume(double a, double b, double c);                     // m^3, 4/3 pi abc
double volume_equivalent_diameter(double a, double b, double c);  // d_v = 2 (abc)^(1/3), m
// Exact surface area, m^2: S = 4 pi abc R_G(a^-2, b^-2, c^-2) with Carlson's
// symmetric integral R_G (equivalent to Legendre's F and E form; robust for
// spheres, spheroids and near-degenerate a ~ b ~ c).
double surface_area(double a, double b, double c);
// Thomsen's approximation (p = 1.6075, max error ~1.06%), m^2. The seed's
// Table 3 and Table 2 sphericities follow it (to 3 decimals) rather than the
// exact area, which differs by up to 0.004 for those shapes.
double surface_area_thomsen(double a, double b, double c);
// Sphericity phi = (area of the volume-equivalent sphere, pi d_v^2) / (exact
// ellipsoid area), -.
double sphericity(double a, double b, double c);
// Area of the shadow the ellipsoid casts on a plane normal to the direction
// d_body (body frame, any length > 0), m^2: pi abc sqrt(d.(D^-2)d), d unit,
// D = diag(a,b,c). Along x' it is pi bc.
double projected_area(double a, double b, double c, Vec3 d_body);
// Mean longitudinal projected area, m^2: the projected area seen along a
// direction n normal to the flow, averaged over all such n (the particle seen
// from the side, averaged around the flow axis). Exact: 4 abc R_G(0, l1, l2),
// l1, l2 the eigenvalues of D^-2 restricted to the plane normal to the flow.
double mean_longitudinal_projected_area(double a, double b, double c, Vec3 flow_dir_body);
// Hoelzer & Sommerfeld (2008), Powder Technol. 184, 361-365:
// crosswise sphericity  phi_perp = (pi d_v^2/4) / (projected area normal to the flow);
// lengthwise sphericity phi_par  = (pi d_v^2/4) / (S/2 - mean longitudinal
//   projected area), S the exact surface area. Both are 1 for a sphere.
double crosswise_sphericity(double a, double b, double c, Vec3 flow_dir_body);
double lengthwise_sphericity(double a, double b, double c, Vec3 flow_dir_body);
// Largest semi-axis: the bounding-sphere radius used by neighbour search.
double bounding_radius(double a, double b, double c);
// Principal moments of inertia (kg m^2) of a solid ellipsoid of the given mass
// about its body axes: I_x' = m (b^2 + c^2) / 5, I_y' = m (a^2 + c^2) / 5,
// I_z' = m (a^2 + b^2) / 5.
Vec3 principal_inertia(double mass, double a, double b, double c);

}  // namespace ovoid::shape
