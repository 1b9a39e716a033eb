// The simulation box: its extent, which faces are walls, which axes periodic.
#pragma once
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "geometry/cylinder_contact.hpp"
#include "ovoid/vec3.hpp"

namespace ovoid {

// A box face, a plane anywhere ([plane.NAME]) or a cylinder ([cylinder.NAME]).
struct Wall {
  std::string name;  // "x-", "x+", ... or the section's NAME
  Vec3 point;        // a point of the plane, m
  Vec3 normal;       // unit, pointing into the domain
  // A cylinder (point and normal unused): its axis and radius, and the side
  // the particles are on.
  std::optional<geometry::CylinderWall> cylinder;

  // Signed distance of x from the wall, positive on the particles' side, m.
  double gap(Vec3 x) const { return cylinder ? geometry::cylinder_gap(*cylinder, x) : dot(x - point, normal); }
};

struct Box {
  Vec3 lo, hi;                              // m
  std::array<bool, 3> periodic{false, false, false};
  std::vector<Wall> walls;

  Vec3 length() const { return hi - lo; }
  // The name of a box face: "x-", "x+", ... (axis 0..2, upper side or not).
  static const char* face_name(int axis, bool upper) {
    static const char* names[3][2] = {{"x-", "x+"}, {"y-", "y+"}, {"z-", "z+"}};
    return names[axis][upper ? 1 : 0];
  }
  // A face that is neither periodic nor a wall: particles leave through it.
  bool is_open(int axis, bool upper) const {
    if (periodic[static_cast<std::size_t>(axis)]) return false;
    for (const Wall& w : walls)
      if (w.name == face_name(axis, upper)) return false;
    return true;
  }
  // Shift that brings b next to a under the minimum image convention.
  Vec3 image_shift(Vec3 a, Vec3 b) const {
    Vec3 s;
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const double L = hi[k] - lo[k], d = b[k] - a[k];
      if (d > 0.5 * L) s[k] = -L;
      else if (d < -0.5 * L) s[k] = L;
    }
    return s;
  }
  // Maps a position back into the box along periodic axes.
  Vec3 wrap(Vec3 p) const {
    for (int k = 0; k < 3; ++k) {
      if (!periodic[k]) continue;
      const double L = hi[k] - lo[k];
      while (p[k] < lo[k]) p[k] += L;
      while (p[k] >= hi[k]) p[k] -= L;
    }
    return p;
  }
};

}  // namespace ovoid
