// One isolated particle against a drag law: the terminal speed in still gas
// (the drag coefficient for one slip is ovoid::single_particle_drag,
// ovoid/drag.hpp). Used by `ovoid drag`, the elutriation guard and the tests.
#pragma once
#include <cstdint>

#include "ovoid/drag.hpp"

namespace ovoid {

// Speed (m/s) at which drag balances weight less buoyancy, K(v) v = (m - rho_f V) g,
// for a particle falling along the unit vector `down` through gas at rest, by
// bisection to 1e-12 relative. Returns 0 without net weight; a law that gives
// (almost) no drag returns the bracket's upper end (1e6 m/s).
double terminal_speed(DragLaw& law, const ParticleStore& store, std::uint32_t type, Quat q, Vec3 down,
                      double gravity, double porosity, const GasProperties& gas);

}  // namespace ovoid
