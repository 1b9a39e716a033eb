// Drag laws: given each particle's slip velocity, local porosity and
// orientation, return the drag coefficient K (kg/s) with F_drag = K (u - v).
// Returning K, not F, lets the kernel treat drag implicitly on both sides:
// the gas solver puts sum K / dV on its diagonal, the particle update is
// stable even when the response time m / K is below the time step.
#pragma once
#include <cstddef>
#include <cstdint>

#include "ovoid/particles.hpp"
#include "ovoid/plugin.hpp"
#include "ovoid/vec3.hpp"

namespace ovoid {

struct GasProperties {
  double density = 1.2;      // rho_f, kg/m^3
  double viscosity = 1.8e-5; // mu_f, Pa s
};

struct DragBatch {
  std::size_t count = 0;
  const std::uint32_t* type = nullptr;    // particle type index
  const Quat* orientation = nullptr;      // body -> world
  const Vec3* slip_velocity = nullptr;    // u - v, m/s
  const double* porosity = nullptr;       // epsilon_f at the particle, -
  double* drag_coefficient = nullptr;     // out: K, kg/s (>= 0)
};

struct DragContext {
  const ParticleStore* particles = nullptr;  // for types[] (shape, d_v, sphericity)
  GasProperties gas;
};

class DragLaw : public Plugin {
 public:
  virtual void compute(const DragContext& ctx, const DragBatch& batch) = 0;
  // Porosity clamps applied since the start (values outside the law's valid
  // range that were limited), reported in summary.json.
  virtual std::uint64_t porosity_clamps() const { return 0; }
};

// K (kg/s) in F = K (u - v) for one particle of `type` (an index into
// ctx.particles->types) with orientation q, slip u - v (m/s) and local
// porosity: the law asked with a batch of one, the way the kernel's coupling
// asks it for many. `ovoid drag`, the elutriation guard and the drag tests
// all go through this.
inline double single_particle_drag(DragLaw& law, const DragContext& ctx, std::uint32_t type, Quat q, Vec3 slip,
                                   double porosity) {
  double k = 0;
  DragBatch batch;
  batch.count = 1;
  batch.type = &type;
  batch.orientation = &q;
  batch.slip_velocity = &slip;
  batch.porosity = &porosity;
  batch.drag_coefficient = &k;
  law.compute(ctx, batch);
  return k;
}

}  // namespace ovoid
