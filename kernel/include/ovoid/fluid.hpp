// Fluid solvers advance the gas on the kernel's CellStore. The kernel fills
// porosity and the implicit drag fields (couple phase) before each call and
// interpolates gas velocity and pressure gradient back to the particles.
#pragma once
#include <cstddef>

#include "ovoid/cells.hpp"
#include "ovoid/particles.hpp"
#include "ovoid/plugin.hpp"
#include "ovoid/vec3.hpp"

namespace ovoid {

struct GridRequest {
  int nx = 0, ny = 0, nz = 0;  // all 0: the solver needs no cells
};

struct FluidContext {
  const ParticleStore* particles = nullptr;
  double gas_density = 0;    // rho_f, kg/m^3
  double gas_viscosity = 0;  // mu_f, Pa s
  Vec3 gravity;              // m/s^2
  double time = 0;           // simulated time at the start of this fluid step, s
};

class FluidSolver : public Plugin {
 public:
  virtual GridRequest grid() const = 0;
  // Called once after the kernel allocated the cells: set initial fields.
  virtual void initialise(const FluidContext& ctx, CellStore& cells) = 0;
  // Advance the gas by dt (s), reading porosity, drag_beta and
  // drag_solid_momentum, writing gas_velocity, pressure, pressure_gradient.
  // Throws ovoid::RunError (see ovoid/errors.hpp) if it cannot converge.
  virtual void advance(const FluidContext& ctx, CellStore& cells, double dt) = 0;
  // Particles were inserted (or removed) since the last advance(): the
  // porosity now in `cells` changed without any solid moving, so it displaces
  // no gas. A solver that keeps the previous porosity for d(eps)/dt takes this
  // one as the previous level too, keeping the gas volume flux (superficial
  // velocity) as it was. Called after the couple phase, before advance().
  virtual void reset_porosity_history(const CellStore& cells) { (void)cells; }
  // The lowest cell porosity (-) the solver's equations take (they divide
  // by it): the couple phase clamps each cell's porosity up to it and counts
  // the cells it clamped (summary.json porosity_clamps). The solver owns
  // this bound; a drag law's min_porosity is the range its correlation was
  // fitted in, applied to the law's input only.
  virtual double porosity_floor() const = 0;
  // Monitors for the time series: pressure_drop (Pa), superficial_velocity (m/s), ...
  virtual void monitors(const CellStore& cells, Figures& out) const = 0;
};

}  // namespace ovoid
