// Particles that leave the domain through an open face (a face of a
// non-periodic axis without a wall) are removed: outside the box they are
// in no cell, so the gas coupling would otherwise clamp them into the edge
// cells and feel particles that are no longer there.
#include <algorithm>
#include <array>
#include <sstream>

#include "sim/guards.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

namespace {
const char* face_name(int axis, bool upper) {
  static const char* names[3][2] = {{"x-", "x+"}, {"y-", "y+"}, {"z-", "z+"}};
  return names[axis][upper ? 1 : 0];
}

// Per face (x-, x+, y-, y+, z-, z+): open, i.e. not periodic and no wall.
std::array<bool, 6> open_faces(const Box& box) {
  std::array<bool, 6> open{};
  for (int k = 0; k < 3; ++k) {
    if (box.periodic[k]) continue;
    for (int side = 0; side < 2; ++side) {
      bool walled = false;
      for (const Wall& w : box.walls) walled = walled || w.name == face_name(k, side == 1);
      open[static_cast<std::size_t>(2 * k + side)] = !walled;
    }
  }
  return open;
}

// The open face a position is beyond, or -1 (inside, or beyond a wall: an
// escape through a wall is the guards' business, not an outflow).
int open_face_left(const Box& box, const std::array<bool, 6>& open, Vec3 x) {
  for (int k = 0; k < 3; ++k) {
    if (open[static_cast<std::size_t>(2 * k)] && x[k] < box.lo[k]) return 2 * k;
    if (open[static_cast<std::size_t>(2 * k + 1)] && x[k] > box.hi[k]) return 2 * k + 1;
  }
  return -1;
}
}  // namespace

bool Simulation::remove_escaped() {
  const std::array<bool, 6> open = open_faces(box);
  if (std::find(open.begin(), open.end(), true) == open.end()) return false;
  std::vector<std::uint32_t> kept;
  kept.reserve(particles.size());
  std::array<std::uint64_t, 6> left{};
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const int face = open_face_left(box, open, particles.position[i]);
    if (face < 0) kept.push_back(static_cast<std::uint32_t>(i));
    else ++left[static_cast<std::size_t>(face)];
  }
  if (kept.size() == particles.size()) return false;
  if (!guards.outflow_warned) {
    guards.outflow_warned = true;
    std::ostringstream o;
    o << "particles left the domain through an open face at step " << step << " (t = " << time
      << " s) and were removed:";
    for (int f = 0; f < 6; ++f)
      if (left[static_cast<std::size_t>(f)]) o << ' ' << left[static_cast<std::size_t>(f)] << " through " << face_name(f / 2, f % 2 == 1);
    o << "; summary.json particles_removed counts them all (close the face with [domain] walls to keep them)";
    warn(*this, o.str());
  }
  particles.retain(kept);
  if (contact) neighbours.retain(kept);
  renumber_others(kept);
  porosity_history_stale_ = true;  // as for an insertion: the cells' solid changed without moving gas
  return true;
}

}  // namespace ovoid
