// Side view of the particles: each ellipsoid's shadow on the x-z plane, seen
// from -y (x to the right, z up), coloured by speed, as one SVG element.
//
// The ellipsoid of semi-axes a, b, c and rotation R is {x : x^T M^-1 x <= 1}
// with M = R diag(a^2, b^2, c^2) R^T; its projection along y is the ellipse
// of the 2x2 block S = [[M_xx, M_xz], [M_xz, M_zz]]: semi-axes the square
// roots of S's eigenvalues, directions its eigenvectors.
#pragma once
#include <cstddef>
#include <string>

#include "ovoid/particles.hpp"

namespace ovoid::output {

// The projected ellipse: semi-axis `rx` along the direction at `angle_deg`
// from +x towards +z, `rz` across it; |angle_deg| <= 45, so an ellipsoid with
// its axes on x, y, z gives angle 0, rx = its extent along x, rz along z.
struct ProjectedEllipse {
  double rx = 0, rz = 0;  // m
  double angle_deg = 0;
};
ProjectedEllipse project_on_xz(const ParticleType& type, Quat orientation);

struct SideViewOptions {
  std::size_t max_particles = 20000;  // at most this many drawn (evenly picked by index)
  Vec3 lo, hi;  // the box drawn, up to 10% of the bed height above the highest particle;
                // empty (hi <= lo in x or z): the particles' extent
};

// The <svg id="side-view"> element. The ellipses sit in a nested
// <svg id="side-view-particles"> whose user unit is 1 mm (y = -z), far
// particles (large y) first so near ones cover them.
std::string side_view_svg(const ParticleStore& particles, const SideViewOptions& options);

}  // namespace ovoid::output
