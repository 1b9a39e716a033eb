// The contact history of a rank's touching pairs and wall contacts keyed by
// particle id, not local index: what a list build on several ranks carries
// across the change of its store (migrants in and out, ghosts anew), as
// NeighbourList::carry_history carries it across a renumbering.
#pragma once
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "ovoid/particles.hpp"
#include "sim/neighbour.hpp"
#include "sim/wall_candidates.hpp"

namespace ovoid {

struct HistoryRecords {
  std::size_t width = 0;  // doubles of history per contact
  // pairs: ids (the listing particle, of smaller id, first), warm start, history
  std::vector<std::uint64_t> pair_id;   // 2 per pair
  std::vector<double> pair_lambda;
  std::vector<double> pair_history;     // width per pair
  // wall contacts: particle id, wall, history
  std::vector<std::uint64_t> wall_id;
  std::vector<std::uint32_t> wall;
  std::vector<double> wall_history;     // width per contact

  std::size_t pairs() const { return pair_lambda.size(); }
  std::size_t walls() const { return wall.size(); }
  void add_pair(std::uint64_t a, std::uint64_t b, double lambda, const double* h);
  void add_wall(std::uint64_t id, std::uint32_t w, const double* h);

  // The touching pairs of the list, and the wall contacts of the owned
  // particles (walls: only when the candidates follow the store's indices).
  static HistoryRecords of(const ParticleStore& p, const NeighbourList& nl, const WallCandidates& walls,
                           bool walls_current);
  // The records that involve particle `id` (index: by_particle()).
  void put_for(std::vector<char>& b, std::uint64_t id,
               const std::unordered_multimap<std::uint64_t, std::size_t>& pair_index,
               const std::unordered_multimap<std::uint64_t, std::size_t>& wall_index) const;
  // Reads what put_for wrote for particle `id`.
  void append_from(const char*& at, std::uint64_t id);
  std::unordered_multimap<std::uint64_t, std::size_t> pair_index() const;
  std::unordered_multimap<std::uint64_t, std::size_t> wall_index() const;

  // Into the new store: the list's old-list form in the store's indices
  // (touching pairs with both particles present and one of them owned),
  // which the next build carries over; and the wall history, dense by
  // particle and wall, which the candidates' next update takes.
  void into_list(const ParticleStore& p, NeighbourList& nl) const;
  void into_walls(const ParticleStore& p, std::size_t nwalls, WallCandidates& candidates) const;
};

}  // namespace ovoid
