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

// What a law met in a batch, for the run's figures: a law adds its batch's
// counts into DragBatch::tally. The kernel gives each thread's batches a
// tally of their own and adds them up.
struct DragTally {
  std::uint64_t evaluations = 0;      // particles
  std::uint64_t porosity_clamps = 0;  // porosities outside the law's range, limited to it
  std::uint64_t above_fitted_re = 0;  // Re above the range the law was fitted in
  double min_porosity_seen = 1;       // -, before the clamp
  double max_reynolds_seen = 0;       // -
  void add(const DragTally& o) {
    evaluations += o.evaluations;
    porosity_clamps += o.porosity_clamps;
    above_fitted_re += o.above_fitted_re;
    min_porosity_seen = o.min_porosity_seen < min_porosity_seen ? o.min_porosity_seen : min_porosity_seen;
    max_reynolds_seen = o.max_reynolds_seen > max_reynolds_seen ? o.max_reynolds_seen : max_reynolds_seen;
  }
};

struct DragBatch {
  std::size_t count = 0;
  const std::uint32_t* type = nullptr;    // particle type index
  const Quat* orientation = nullptr;      // body -> world
  const Vec3* slip_velocity = nullptr;    // u - v, m/s
  const double* porosity = nullptr;       // epsilon_f at the particle, -
  double* drag_coefficient = nullptr;     // out: K, kg/s (>= 0)
  DragTally* tally = nullptr;             // out, added to; null: not counted (a probe)
};

struct DragContext {
  const ParticleStore* particles = nullptr;  // for types[] (shape, d_v, sphericity)
  GasProperties gas;
};

// The kernel calls prepare() once, then compute() on batches that may run
// at the same time on several threads (each its own particles and tally):
// compute must write nothing but the batch's outputs. A call of compute
// without prepare() for the store's types (a probe of one particle) must
// still work.
class DragLaw : public Plugin {
 public:
  // Per-type constants for the batches to come (the types of ctx.particles).
  virtual void prepare(const DragContext& ctx) { (void)ctx; }
  virtual void compute(const DragContext& ctx, const DragBatch& batch) const = 0;
};

// K (kg/s) in F = K (u - v) for one particle of `type` (an index into
// ctx.particles->types) with orientation q, slip u - v (m/s) and local
// porosity: the law asked with a batch of one, the way the kernel's coupling
// asks it for many. `ovoid drag`, the elutriation guard and the drag tests
// all go through this.
inline double single_particle_drag(const DragLaw& law, const DragContext& ctx, std::uint32_t type, Quat q,
                                   Vec3 slip, double porosity, DragTally* tally = nullptr) {
  double k = 0;
  DragBatch batch;
  batch.count = 1;
  batch.type = &type;
  batch.orientation = &q;
  batch.slip_velocity = &slip;
  batch.porosity = &porosity;
  batch.drag_coefficient = &k;
  batch.tally = tally;
  law.compute(ctx, batch);
  return k;
}

}  // namespace ovoid
