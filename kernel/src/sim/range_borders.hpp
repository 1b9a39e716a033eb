// With several thread ranges, the particles a range's pairs reach in another
// range (its halo) are read by one core right after the other core moved
// them: each of their cache lines crosses between the cores twice a step.
// In plain Morton order a range's border particles are strewn over about
// twice as many lines as they fill. border_order() groups them at the ends
// of their range (those reached from a lower range first, those reached from
// a higher one last, each group in the order it had), so they fill their
// lines and the two blocks that cross lie side by side at each cut. Within a
// range the particles only move: its pairs, its work and the cut stay.
// Simulation::group_borders applies it after every new cut: a list build, a
// new thread count, a measured recut.
#pragma once
#include <cstdint>
#include <vector>

#include "sim/neighbour.hpp"
#include "sim/thread_ranges.hpp"

namespace ovoid {

// The renumbering (new index k takes old index order[k]) that groups each
// range's border particles; empty when they are grouped already, or with one
// range.
std::vector<std::uint32_t> border_order(const NeighbourList& nl, const ThreadRanges& ranges, std::size_t n);

}  // namespace ovoid
