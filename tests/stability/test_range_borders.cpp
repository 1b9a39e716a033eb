// Each thread range's border particles grouped at its ends (parallel/halo.hpp)
// and the neighbour list following a renumbering (NeighbourList::renumber),
// on a settled bed of ellipsoids and spheres with a periodic axis and walls.
// References, exact: the halo of each range (the particles of other ranges
// its pairs reach) computed from the list, which after the grouping must be
// a block at the start of its owner's range (reached from a lower range) or
// at its end (from a higher one only), each block in the order it had; every
// pair of the list, found again by its two particles after a random
// renumbering, with the same history, warm start, activity, gap and shift.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <tuple>
#include <vector>

#include "parallel/halo.hpp"
#include "sim/wall_candidates.hpp"
#include "stability_support.hpp"

using namespace ovoid;

namespace {
std::vector<int> range_of(const ParticleRanges& ranges, std::size_t n) {
  std::vector<int> r(n);
  for (int k = 0; k < ranges.count(); ++k)
    for (std::size_t i = ranges.begin(k); i < ranges.end(k); ++i) r[i] = k;
  return r;
}

// Per particle: reached by the pairs of a lower range (1), of a higher one
// only (2), or by none of another range (0).
std::vector<int> reached_from(const NeighbourList& nl, const ParticleRanges& ranges, std::size_t n) {
  const std::vector<int> r = range_of(ranges, n);
  std::vector<int> from(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = nl.first[i]; k < nl.first[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      if (r[j] > r[i]) from[j] = 1;
      else if (r[j] < r[i] && from[j] == 0) from[j] = 2;
    }
  return from;
}

// Cache lines of 64 bytes that the halos' 24-byte positions fill.
std::size_t halo_lines(const std::vector<int>& from) {
  std::set<std::size_t> lines;
  for (std::size_t i = 0; i < from.size(); ++i)
    if (from[i] != 0) lines.insert(i * 24 / 64);
  return lines.size();
}

// One pair as (owner id, partner id) -> its carried values.
using PairValues = std::tuple<std::vector<double>, double, int, float, double, double, double, double>;
std::map<std::pair<std::uint64_t, std::uint64_t>, PairValues> pairs_by_id(const NeighbourList& nl,
                                                                          const std::vector<std::uint64_t>& id) {
  std::map<std::pair<std::uint64_t, std::uint64_t>, PairValues> out;
  const auto w = static_cast<std::size_t>(nl.width);
  for (std::size_t i = 0; i + 1 < nl.first.size(); ++i)
    for (std::uint32_t k = nl.first[i]; k < nl.first[i + 1]; ++k) {
      const Vec3 s = nl.shift_of(k);
      out[{id[i], id[nl.partner[k]]}] =
          PairValues{std::vector<double>(nl.history.begin() + static_cast<std::ptrdiff_t>(k * w),
                                         nl.history.begin() + static_cast<std::ptrdiff_t>((k + 1) * w)),
                     nl.lambda[k], nl.active[k], nl.gap[k], nl.travel_at_gap[k], s.x, s.y, s.z};
    }
  return out;
}

std::vector<std::uint64_t> renumbered_ids(const std::vector<std::uint64_t>& id, const std::vector<std::uint32_t>& order) {
  std::vector<std::uint64_t> out(order.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = id[order[k]];
  return out;
}
}  // namespace

TEST(RangeBorders, EachRangesHaloIsABlockAtTheEndsOfItsOwnersRange) {
  auto [sim, unused] = stability::settled_mixed_bed_pair();
  const NeighbourList& nl = sim->state().neighbours;
  const std::size_t n = sim->state().particles.size();
  ASSERT_EQ(nl.first.size(), n + 1);
  for (const int threads : {2, 3}) {
    ParticleRanges ranges;
    ranges.balance(n, nl.first.data(), nl.active.data(), threads);
    const std::vector<std::uint32_t> order = border_order(PairLists{nl.first, nl.partner}, ranges, n);
    ASSERT_EQ(order.size(), n) << "the Morton order alone did not group the borders: nothing tested";
    // A renumbering within each range.
    const std::vector<int> before = range_of(ranges, n);
    std::vector<std::uint32_t> sorted = order;
    std::sort(sorted.begin(), sorted.end());
    for (std::size_t k = 0; k < n; ++k) {
      ASSERT_EQ(sorted[k], k) << "not a permutation";
      ASSERT_EQ(before[order[k]], before[k]) << "particle " << order[k] << " changed range";
    }
    const std::vector<int> from_before = reached_from(nl, ranges, n);
    NeighbourList grouped = nl;
    grouped.renumber(order);
    const std::vector<int> from = reached_from(grouped, ranges, n);
    for (int r = 0; r < threads; ++r) {
      // groups 1, 0, 2 in that order, each in its old order
      int group_rank = 0;
      std::uint32_t last_old = 0;
      for (std::size_t i = ranges.begin(r); i < ranges.end(r); ++i) {
        const int rank = from[i] == 1 ? 0 : from[i] == 0 ? 1 : 2;
        ASSERT_GE(rank, group_rank) << threads << " ranges: particle " << i << " of range " << r << " is out of its block";
        if (rank == group_rank && i > ranges.begin(r)) {
          EXPECT_GT(order[i], last_old) << "a block lost its order";
        }
        group_rank = rank;
        last_old = order[i];
      }
    }
    std::size_t members = 0;
    for (const int f : from) members += f != 0;
    const std::size_t lines_before = halo_lines(from_before), lines_after = halo_lines(from);
    std::printf("%d ranges: %zu halo members on %zu cache lines in Morton order, %zu grouped\n", threads, members,
                lines_before, lines_after);
    // Blocks: at most the members' own lines plus one split line per block end.
    EXPECT_LE(lines_after, members * 24 / 64 + 2 * static_cast<std::size_t>(threads));
    EXPECT_LT(lines_after, lines_before);
  }
}

TEST(RangeBorders, ARenumberedListKeepsEveryPairWithItsHistory) {
  auto [sim, unused] = stability::settled_mixed_bed_pair();
  const NeighbourList& nl = sim->state().neighbours;
  const std::vector<std::uint64_t>& id = sim->state().particles.id;
  const std::size_t n = id.size();
  ASSERT_GT(nl.pairs(), 500u);
  ASSERT_FALSE(nl.shift.empty()) << "the scene is periodic: shifts must be carried too";
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(7));
  NeighbourList moved = nl;
  moved.renumber(order);
  ASSERT_EQ(moved.first.size(), n + 1);
  ASSERT_EQ(moved.first.back(), nl.pairs());
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = moved.first[i] + 1; k < moved.first[i + 1]; ++k)
      EXPECT_LT(moved.partner[k - 1], moved.partner[k]) << "row " << i << " is not ascending";
  const auto expected = pairs_by_id(nl, id);
  const auto got = pairs_by_id(moved, renumbered_ids(id, order));
  EXPECT_EQ(got.size(), expected.size());
  EXPECT_TRUE(got == expected) << "a pair lost its owner, partner or carried values";
  std::size_t touching = 0;
  for (const auto& [key, values] : expected) touching += std::get<2>(values);
  EXPECT_GT(touching, 300u);  // histories that matter were carried
}

// A new cut's grouping renumbers the particles with no list build after it,
// so the wall list must follow at once: every (particle, wall) candidate with
// its history and activity, found again by the particle's id; an update for
// the same list build then changes nothing.
TEST(RangeBorders, ARenumberedWallListKeepsEveryCandidateWithItsHistory) {
  auto [sim, unused] = stability::settled_mixed_bed_pair();
  const ParticleStore& p = sim->state().particles;
  const std::size_t n = p.size();
  constexpr int width = 3;
  WallCandidates walls;
  walls.update(p, sim->state().box, sim->state().neighbours.skin, 1, width);
  ASSERT_GT(walls.wall.size(), 50u) << "too few wall candidates: nothing tested";
  for (std::size_t k = 0; k < walls.wall.size(); ++k) {  // distinct values, every other one touching
    walls.active[k] = static_cast<std::uint8_t>(k % 2);
    for (int w = 0; w < width; ++w) walls.history[k * width + static_cast<std::size_t>(w)] = 1000.0 * k + w;
  }
  using Key = std::pair<std::uint64_t, std::uint32_t>;
  const auto by_id = [&](const WallCandidates& list, const std::vector<std::uint64_t>& id) {
    std::map<Key, std::pair<std::vector<double>, int>> out;
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = list.first[i]; k < list.first[i + 1]; ++k)
        out[{id[i], list.wall[k]}] = {
            std::vector<double>(list.history.begin() + static_cast<std::ptrdiff_t>(k * width),
                                list.history.begin() + static_cast<std::ptrdiff_t>((k + 1) * width)),
            list.active[k]};
    return out;
  };
  const auto expected = by_id(walls, p.id);
  std::vector<std::uint32_t> order(n);
  std::iota(order.begin(), order.end(), 0u);
  std::shuffle(order.begin(), order.end(), std::mt19937(11));
  WallCandidates moved = walls;
  moved.renumber_particles(order);
  ParticleStore renumbered = p;
  renumbered.reorder(order);
  ASSERT_EQ(moved.first.size(), n + 1);
  EXPECT_TRUE(by_id(moved, renumbered.id) == expected) << "a candidate lost its particle, history or activity";
  moved.update(renumbered, sim->state().box, sim->state().neighbours.skin, 1, width);  // the same list build: kept as it is
  EXPECT_TRUE(by_id(moved, renumbered.id) == expected) << "the update after the renumbering changed the list";
}
