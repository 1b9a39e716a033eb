// The simulation box: its extent, which faces are walls, which axes periodic.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "ovoid/vec3.hpp"

namespace ovoid {

struct Wall {
  std::string name;  // "x-", "x+", ... or a named plane
  Vec3 point;        // a point of the plane, m
  Vec3 normal;       // unit, pointing into the domain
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
