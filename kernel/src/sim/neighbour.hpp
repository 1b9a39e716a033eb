// Neighbour search: linked cells build a Verlet list of candidate pairs whose
// bounding spheres (largest semi-axis: this covers any rotation) come within
// a skin. The list is rebuilt when some particle moved more than skin / 2.
// Per-pair contact history is carried over across rebuilds (as LAMMPS' fix
// neigh/history does). Each build first renumbers the particles in the
// Morton order of their cells (ParticleStore::reorder); the stores that hold
// per-particle state follow `renumbered`.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "ovoid/particles.hpp"
#include "sim/box.hpp"
#include "parallel/executor.hpp"

namespace ovoid {

class NeighbourList {
 public:
  void configure(double skin, int history_width);
  // A build is due when forced, when `moved` (some particle of the ranges
  // moved beyond skin / 2: the caller's own pass over the ranges ran
  // moved_beyond_half_skin), or when the ranges or the store changed.
  bool due(const ParticleStore& p, const ParticleRanges& ranges, bool force, bool moved) const;
  // A build, in stages of the team (the pair search over equal shares of
  // the particles, joined in order: the list is the same on any team).
  // Wraps periodic positions; `renumbered` then holds its renumbering.
  void build(ParticleStore& p, const Box& box, Team& team);
  // due(), then build(); true when it built.
  bool update(ParticleStore& p, const Box& box, Team& team, bool force, bool moved);
  // True when a particle of [begin, end) moved more than skin / 2 since the
  // last build (or the store changed size).
  bool moved_beyond_half_skin(const ParticleStore& p, std::size_t begin, std::size_t end) const;

  // Pairs (i, j) with id[i] < id[j] in CSR form: partners of i are
  // partner[first[i] .. first[i+1]), in ascending local index.
  std::vector<std::uint32_t> first;
  std::vector<std::uint32_t> partner;
  std::vector<Vec3> shift;          // periodic image shift added to x_j (empty: no periodic axis)
  Vec3 shift_of(std::size_t k) const { return shift.empty() ? Vec3{} : shift[k]; }
  std::vector<double> history;      // partner.size() * width
  std::vector<double> lambda;       // Perram-Wertheim warm start per pair
  std::vector<std::uint8_t> active; // pair was touching last step
  std::vector<float> gap;           // proven surface gap at the last check (rounded down), m; 0: check now
  std::vector<double> travel_at_gap;// travel_i + travel_j when gap was proven, m
  int width = 0;
  double skin = 0;
  std::uint64_t builds = 0;
  // The last build's renumbering: new index k is old index renumbered[k];
  // empty when the order did not change.
  std::vector<std::uint32_t> renumbered;

  std::size_t pairs() const { return partner.size(); }
  // Follows a renumbering of the particles between builds (new index k is
  // old index order[k]; ParticleStore::reorder): every pair keeps its owner,
  // history and checks, its partners ascending again.
  void renumber(const std::vector<std::uint32_t>& order);
  // Follows ParticleStore::retain(kept) between builds: the kept particles'
  // pairs among themselves stay, with their history and checks.
  void retain(const std::vector<std::uint32_t>& kept);
  void save(std::ostream& out) const;  // the whole list: a restart continues bit-for-bit
  void load(std::istream& in);
  std::size_t bytes() const;

 private:
  // The linked-cell grid: cells at least one pair reach wide.
  struct Grid {
    Vec3 lo, len;
    int nc[3];
    // Particles may sit slightly outside a non-periodic box: their cell is clamped.
    int cell(Vec3 x, int k) const {
      const int c = static_cast<int>(std::floor((x[k] - lo[k]) / len[k] * nc[k]));
      return std::clamp(c, 0, nc[k] - 1);
    }
    std::size_t index(Vec3 x) const {
      return cell(x, 0) + static_cast<std::size_t>(nc[0]) * (cell(x, 1) + static_cast<std::size_t>(nc[1]) * cell(x, 2));
    }
  };
  struct OldList {
    std::vector<std::uint32_t> first, partner;
    std::vector<double> history, lambda;
    std::vector<std::uint8_t> active;
  };
  // One share of a build's pair search.
  struct Part {
    std::vector<std::uint32_t> partner, mine;
    std::vector<Vec3> shift;
  };
  Grid grid_for(const ParticleStore& p, const Box& box) const;
  void find_partners(const ParticleStore& p, const Box& box, const Grid& grid, std::size_t i, bool periodic,
                     Part& part) const;
  std::vector<std::uint32_t> spatial_order(const ParticleStore& p, const Grid& grid) const;
  // What a build's stages share.
  struct Building {
    OldList old;
    Grid grid;
    std::vector<std::uint32_t> order;
    std::vector<Part> parts;  // one per share of the pair search
  };
  Building building_;
  void join_parts(const ParticleStore& p);
  void carry_history(const OldList& old, const std::vector<std::uint32_t>& order);
  std::vector<Vec3> reference_;  // positions at the last build
  std::vector<std::uint32_t> cell_head_, cell_next_;
};

}  // namespace ovoid
