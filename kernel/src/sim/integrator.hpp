// Second-order, time-reversible integration of translation and rotation
// (velocity Verlet: kick-drift-kick). Rotation follows the seed's body-frame
// Euler equations (Eqs. 3-5) with unit quaternions, split as in NO_SQUISH /
// Dullweber-Leimkuhler-McLachlan: each drift is a sequence of exact free
// rotations about the body axes (x' half, y' half, z' full, y' half, x' half),
// so energy and angular momentum of a free body stay bounded.
// Drag is implicit in each kick: v' = (v + h (F/m + g) + h (K/m) u) / (1 + h K/m),
// stable for any particle response time m / K.
#pragma once
#include "ovoid/particles.hpp"

namespace ovoid {

// Both run over the owned particles [begin, end) of one range
// (ParticleRanges), so that one stage can kick, drift and clear a range's
// particles in one pass.
struct Integrator {
  // Half kick (h = dt/2) of velocities and angular velocities from force/torque.
  static void kick(ParticleStore& p, std::size_t begin, std::size_t end, double h, Vec3 gravity);
  // Drift positions by dt and free-rotate orientations by dt.
  static void drift(ParticleStore& p, std::size_t begin, std::size_t end, double dt);
  static void drift(ParticleStore& p, double dt) { drift(p, 0, p.owned(), dt); }
};

// One free-rigid-body step of length dt for body-frame angular momentum L_b,
// principal moments I (exposed for tests).
void free_rotation(Quat& q, Vec3& L_body, Vec3 inertia, double dt);

}  // namespace ovoid
