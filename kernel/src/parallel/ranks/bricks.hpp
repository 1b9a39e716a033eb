// The brick grid of a run on several ranks: n[0] x n[1] x n[2] bricks, cut
// along each axis at planes that follow the particle load (counts per
// plane), no brick thinner than the neighbour cutoff. Rank r owns brick r
// (x fastest) and the particles whose centres lie in it.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "ovoid/vec3.hpp"

namespace ovoid {

struct BrickGrid {
  std::array<int, 3> n{{1, 1, 1}};
  std::array<std::vector<double>, 3> cut;  // n[k] + 1 planes per axis, box.lo[k] .. box.hi[k]

  int count() const { return n[0] * n[1] * n[2]; }
  int rank_of(const std::array<int, 3>& b) const { return b[0] + n[0] * (b[1] + n[1] * b[2]); }
  std::array<int, 3> index_of(int rank) const;
  // The brick of a position (outside the box: the nearest brick).
  std::array<int, 3> brick_at(Vec3 x) const;
  int rank_at(Vec3 x) const { return rank_of(brick_at(x)); }
  // Squared distance from x to brick `rank` (0 inside it).
  double distance2(Vec3 x, int rank) const;
  // The other ranks whose bricks come within `cutoff` of this one's: the
  // only ranks it exchanges ghosts and migrants with.
  std::vector<int> neighbours(int rank, double cutoff) const;
};

// Particles per plane of one axis: `bins` equal bins over [lo, hi].
struct PlaneCounts {
  double lo = 0, hi = 1;
  std::vector<double> count;
  void add(double x);
};

// n slabs over the counts, each holding about the same particles and none
// thinner than `min_width` (needs n * min_width <= hi - lo).
std::vector<double> load_cuts(const PlaneCounts& counts, int n, double min_width);

// The most bricks that fit along each axis (1 on an axis that must not be
// cut: periodic, or thinner than two cutoffs).
std::array<int, 3> bricks_that_fit(Vec3 lo, Vec3 hi, const std::array<bool, 3>& periodic, double cutoff);

// The grid for `ranks` ranks over these particle centres: of every way to
// factor `ranks` into bricks that fit, the one whose busiest brick has the
// least work, its particles plus its ghosts (within the cutoff of its
// faces; a ghost's pairs with owned particles are computed on both sides,
// so it costs about what an owned particle does). Empty n (count 0) when
// none fits.
BrickGrid choose_bricks(const std::vector<Vec3>& centres, Vec3 lo, Vec3 hi, const std::array<bool, 3>& periodic,
                        double cutoff, int ranks);

// Cuts the same grid anew along each cut axis from the (summed) counts.
void recut(BrickGrid& grid, const std::array<PlaneCounts, 3>& counts, double cutoff);

// Counts per plane along each axis, the bins every rank uses alike.
std::array<PlaneCounts, 3> empty_counts(Vec3 lo, Vec3 hi, double cutoff);

}  // namespace ovoid
