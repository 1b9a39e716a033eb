// Neighbour search: linked cells build a Verlet list of candidate pairs whose
// bounding spheres (largest semi-axis: this covers any rotation) come within
// a skin. The list is rebuilt when some particle moved more than skin / 2.
// Per-pair contact history is carried over across rebuilds (as LAMMPS' fix
// neigh/history does).
#pragma once
#include <cstdint>
#include <iosfwd>
#include <vector>

#include "ovoid/particles.hpp"
#include "sim/box.hpp"
#include "sim/thread_ranges.hpp"

namespace ovoid {

class NeighbourList {
 public:
  void configure(double skin, int history_width);
  // True when a rebuild is due (or forced); then rebuilds. Wraps periodic
  // positions. The check runs over the threads' ranges of particles.
  bool update(ParticleStore& p, const Box& box, const ThreadRanges& ranges, bool force = false);

  // Pairs (i, j) with i < j in CSR form: partners of i are j[first[i] .. first[i+1]).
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

  std::size_t pairs() const { return partner.size(); }
  void save(std::ostream& out) const;  // the whole list: a restart continues bit-for-bit
  void load(std::istream& in);
  std::size_t bytes() const;

 private:
  void build(ParticleStore& p, const Box& box);
  void carry_history(const std::vector<std::uint32_t>& old_first, const std::vector<std::uint32_t>& old_partner,
                     const std::vector<double>& old_history, const std::vector<double>& old_lambda,
                     const std::vector<std::uint8_t>& old_active);
  std::vector<Vec3> reference_;  // positions at the last build
  std::vector<std::uint32_t> cell_head_, cell_next_;
};

}  // namespace ovoid
