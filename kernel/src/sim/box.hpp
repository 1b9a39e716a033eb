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
