// The halos of the thread ranges: the particles outside a range that its
// pairs reach. Two things follow from them.
//
// Spills. A range's pair sweep adds each contact's j side at once when j is
// its own, and into the range's spill (one force and torque sum per halo
// member) when j belongs to another range; the owners add the spills after
// every range is swept. Between list builds and new cuts only the sweeping
// thread writes a spill and only the members' owners read it: no per-step
// bookkeeping that the other core wrote last (each such cache line is a
// transfer between the cores, stalling the sweep). Unused with one range.
//
// Border order. A halo's particles are read by one core right after the
// other moved them; in plain Morton order they are strewn over about twice
// as many cache lines as they fill. border_order() groups them at the ends
// of their range (those reached from a lower range first, those reached from
// a higher one last, each group in the order it had), so the blocks that
// cross lie side by side at each cut. Within a range the particles only
// move: its pairs, its work and the cut stay.
#pragma once
#include <cstdint>
#include <vector>

#include "ovoid/vec3.hpp"
#include "parallel/particle_ranges.hpp"

namespace ovoid {

// Candidate pairs listed under their first particle (CSR): the pairs of
// particle i are partner[first[i] .. first[i + 1]).
struct PairLists {
  const std::vector<std::uint32_t>& first;
  const std::vector<std::uint32_t>& partner;
};

class RangeHalos {
 public:
  struct Sum {
    Vec3 force, torque;
  };
  struct Spill {
    static constexpr std::uint32_t kNone = UINT32_MAX;
    std::vector<std::uint32_t> member;  // the halo, in the order its pairs first reach it
    std::vector<std::uint32_t> slot;    // per particle: its index in member, or kNone
    std::vector<Sum> sum;               // sum[k]: this step's j sides on member[k]
    Sum& at(std::uint32_t j) { return sum[slot[j]]; }
  };
  // Lists each range's halo, unless the list build (`build`, a count that
  // grows with each) and the cut are those of the last call. With one range
  // there are none.
  void update(const PairLists& pairs, std::uint64_t build, const ParticleRanges& ranges, std::size_t n);
  // After a renumbering the halos are in the old indices: the next update
  // lists them anew.
  void invalidate() { build_ = UINT64_MAX; }
  bool spilled() const { return ranges_ > 1; }
  const std::vector<std::uint32_t>& members(int range) const { return spill_[static_cast<std::size_t>(range)].member; }
  // The range's spill, its sums cleared (by the thread that writes them).
  Spill* cleared(int range);
  // Every range's sums onto force and torque of the particles [begin, end),
  // in range order: each particle's additions run in the same order on any
  // thread. Only the halos are visited.
  void add_to(Vec3* force, Vec3* torque, std::size_t begin, std::size_t end) const;
  std::size_t bytes() const;

 private:
  std::vector<Spill> spill_;
  int ranges_ = 0;
  std::vector<std::size_t> cut_;
  std::uint64_t build_ = UINT64_MAX;
};

// The renumbering (new index k takes old index order[k]) that groups each
// range's border particles; empty when they are grouped already, or with one
// range.
std::vector<std::uint32_t> border_order(const PairLists& pairs, const ParticleRanges& ranges, std::size_t n);

}  // namespace ovoid
