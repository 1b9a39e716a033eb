// The walls each particle may touch before the next neighbour-list rebuild
// (its bounding sphere within the skin of the wall at the last rebuild;
// nobody moves skin/2 before the next one), with the contact history of
// each such (particle, wall) pair. A bed touches its walls along a few
// layers only: history for every particle and wall would cost 24 B x walls
// per particle.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "ovoid/particles.hpp"
#include "sim/box.hpp"

namespace ovoid {

class WallCandidates {
 public:
  // Rebuilds the list when `build` (the neighbour list's build count) or the
  // particle count changed; history carries over by (particle, wall).
  void update(const ParticleStore& p, const Box& box, double skin, std::uint64_t build, int width);

  std::vector<std::uint32_t> first;  // candidates of particle i: [first[i], first[i+1])
  std::vector<std::uint32_t> wall;   // wall index of each candidate
  std::vector<double> history;       // width doubles per candidate
  std::vector<std::uint8_t> active;  // candidate touched last step

  // Follows a renumbering of the particles (new index k was order[k]). A
  // current list is permuted at once, candidates and history unchanged (a
  // renumbering between list builds, which no update follows); otherwise
  // (within a list build, or before the first update) the next update
  // carries each particle's history from its old index.
  void renumber_particles(const std::vector<std::uint32_t>& order);
  // Checkpoints hold the history dense, particle-major (n * walls slots), so
  // the file does not depend on where the list was cut.
  void save(std::ostream& out, std::size_t walls, int width) const;
  void load(std::istream& in);
  // The history for a store changed as a whole (a list build on several
  // ranks: migrants, ghosts anew), dense by particle and wall as load()
  // reads it, in the store's present indices: the next update takes it.
  void carry(std::vector<double> dense_history, std::vector<std::uint8_t> dense_active);
  // True when the rows follow the store's present indices (no renumbering
  // waits for the next update).
  bool current(std::size_t n) const { return !loaded_ && old_index_.empty() && first.size() == n + 1; }
  std::size_t bytes() const;

 private:
  std::uint64_t build_ = UINT64_MAX;
  // Read from a checkpoint, taken over at the next update.
  std::vector<double> loaded_history_;
  std::vector<std::uint8_t> loaded_active_;
  bool loaded_ = false;
  std::vector<std::uint32_t> old_index_;  // since the last update: new index -> old; empty: unchanged
};

}  // namespace ovoid
