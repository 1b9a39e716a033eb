// Ellipsoid geometry shared by the kernel and the plugins. Semi-axes a, b, c
// (metres) lie along body axes x', y', z'. Everything here is pure geometry.
#pragma once
#include "ovoid/vec3.hpp"

namespace ovoid::shape {

double volume(double a, double b, double c);                     // m^3, 4/3 pi abc
double volume_equivalent_diameter(double a, double b, double c);  // d_v = 2 (abc)^(1/3), m
// Exact surface area (Legendre's incomplete elliptic integrals), m^2.
double surface_area(double a, double b, double c);
// Thomsen's approximation (p = 1.6075, max error ~1.06%): the seed's Table 3
// sphericities follow it rather than the exact area.
double surface_area_thomsen(double a, double b, double c);
// Sphericity phi = (area of the volume-equivalent sphere) / (ellipsoid area).
double sphericity(double a, double b, double c);
// Area of the shadow the ellipsoid casts on a plane normal to the unit
// direction d_body (body frame), m^2: pi abc sqrt(d.(D^-2)d) with D = diag(a,b,c).
double projected_area(double a, double b, double c, Vec3 d_body);
// Hoelzer & Sommerfeld (2008): crosswise sphericity = (pi d_v^2/4) / projected
// area normal to the flow; lengthwise sphericity = (pi d_v^2/2) / (area/2 -
// projected area normal to the flow), i.e. the longitudinal cross-section.
double crosswise_sphericity(double a, double b, double c, Vec3 flow_dir_body);
double lengthwise_sphericity(double a, double b, double c, Vec3 flow_dir_body);
// Largest semi-axis: the bounding-sphere radius used by neighbour search.
double bounding_radius(double a, double b, double c);
// Principal moments of inertia about the body axes for unit density... times mass:
// I_x' = m (b^2 + c^2) / 5 etc.
Vec3 principal_inertia(double mass, double a, double b, double c);

}  // namespace ovoid::shape
