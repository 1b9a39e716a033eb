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
// Per face (x-, x+, y-, y+, z-, z+): open.
std::array<bool, 6> open_faces(const Box& box) {
  std::array<bool, 6> open{};
  for (int f = 0; f < 6; ++f) open[static_cast<std::size_t>(f)] = box.is_open(f / 2, f % 2 == 1);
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
  const std::array<bool, 6> open = open_faces(state_.box);
  if (std::find(open.begin(), open.end(), true) == open.end()) return false;
  std::vector<std::uint32_t> kept;
  kept.reserve(state_.particles.size());
  std::array<std::uint64_t, 6> left{};
  for (std::size_t i = 0; i < state_.particles.size(); ++i) {
    const int face = open_face_left(state_.box, open, state_.particles.position[i]);
    if (face < 0) kept.push_back(static_cast<std::uint32_t>(i));
    else ++left[static_cast<std::size_t>(face)];
  }
  if (kept.size() == state_.particles.size()) return false;
  if (!record_.guards.outflow_warned) {
    record_.guards.outflow_warned = true;
    std::ostringstream o;
    o << "particles left the domain through an open face at step " << state_.step << " (t = " << state_.time
      << " s) and were removed:";
    for (int f = 0; f < 6; ++f)
      if (left[static_cast<std::size_t>(f)]) o << ' ' << left[static_cast<std::size_t>(f)] << " through " << Box::face_name(f / 2, f % 2 == 1);
    o << "; summary.json particles_removed counts them all (close the face with [domain] walls to keep them)";
    warn(record_, o.str());
  }
  state_.particles.retain(kept);
  if (plugins_.contact) state_.neighbours.retain(kept);
  renumber_others(kept);
  porosity_history_stale_ = true;  // as for an insertion: the cells' solid changed without moving gas
  return true;
}

}  // namespace ovoid
