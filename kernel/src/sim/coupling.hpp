// Particle <-> cell coupling (the seed's coupling loop). Each particle is
// represented by sample points spread over its volume (a grid of points inside
// the ellipsoid, in the body frame), so the part of a particle that lies in a
// cell is counted in that cell (seed: "or part of the volume if the particle
// is not fully in the cell"). The same weights w_ic distribute drag to the
// cells and interpolate the gas back to the particles, so the momentum the
// gas loses is exactly what the particles gain.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "ovoid/cells.hpp"
#include "ovoid/drag.hpp"
#include "ovoid/particles.hpp"
#include "parallel/executor.hpp"

namespace ovoid {

struct CouplingStats {
  std::uint64_t porosity_clamps = 0;  // cells whose porosity fell below the floor (since start)
  double min_porosity = 1, max_porosity = 0;  // raw, last coupling step
};

// The per-particle loops run in stages of the team over its ranges of
// particles (which must cover the store); without a team, one range over
// all particles. Sums over particles into cells are made per range and
// added range by range in range order, so a run repeats bit for bit on the
// same cut, and on one range the sums are the plain loop's.
class Coupling {
 public:
  void configure(int samples_per_axis, double porosity_floor, double smoothing_width);
  // couple: porosity in cells, porosity and slip at particles, drag K from the
  // law, then beta = sum w K / dV and S = sum w K v / dV in cells.
  void particles_to_cells(ParticleStore& p, CellStore& cells, DragLaw& drag, const GasProperties& gas,
                          CouplingStats& stats, Team& team);
  void particles_to_cells(ParticleStore& p, CellStore& cells, DragLaw& drag, const GasProperties& gas,
                          CouplingStats& stats);
  // After the fluid step: gas velocity and pressure-gradient force at particles.
  // What the drag law met in the last particles_to_cells.
  const DragTally& drag_tally() const { return drag_tally_; }
  void cells_to_particles(ParticleStore& p, CellStore& cells, Team& team);
  void cells_to_particles(ParticleStore& p, CellStore& cells);
  // Every step: add -V grad p to the particle force and refresh fluid_force,
  // for the particles [begin, end).
  void apply_fluid_forces(ParticleStore& p, std::size_t begin, std::size_t end) const;
  void apply_fluid_forces(ParticleStore& p) const { apply_fluid_forces(p, 0, p.size()); }
  std::size_t bytes() const;
  // Follows a renumbering of the particles (NeighbourList::renumbered).
  void renumber_particles(const std::vector<std::uint32_t>& order);
  void save(std::ostream& out) const;  // state that outlives a step (pressure force)
  void load(std::istream& in);

 private:
  // One range's weights (CSR over its particles, cell, weight) and its
  // partial cell sums.
  struct RangePart {
    std::size_t begin = 0;
    std::vector<std::uint32_t> first, cell;
    std::vector<double> weight;
    std::vector<double> solid, beta;
    std::vector<Vec3> momentum;
    DragTally drag;  // this coupling step's
  };
  DragTally drag_tally_;  // the last couple phase's, added over the ranges
  const ParticleRanges& one_range(std::size_t n);
  void cell_porosity(CellStore& cells, CouplingStats& stats);
  void build_weights(const ParticleStore& p, const CellStore& cells, RangePart& part, std::size_t end) const;
  void smooth(CellStore& cells, std::vector<double>& field) const;
  void smooth(CellStore& cells, std::vector<Vec3>& field) const;
  const std::vector<Vec3>& seen_by_particles(CellStore& cells, const std::vector<Vec3>& field);
  int samples_ = 3;
  double floor_ = 0.1;
  double smoothing_width_ = 0;
  std::vector<std::vector<Vec3>> type_samples_;  // body-frame sample offsets per type
  std::vector<RangePart> parts_;                 // per range: particle -> (cell, weight)
  ParticleRanges one_range_;
  std::vector<Vec3> pressure_force_;             // -V grad p per particle, N
  std::vector<Vec3> slip_;
  std::vector<Vec3> smoothed_;
  // Shared by the stages of one call: the gas velocity and pressure
  // gradient as the particles see them.
  const std::vector<Vec3>* gas_seen_ = nullptr;
  std::vector<Vec3> grad_p_seen_;
};

}  // namespace ovoid
