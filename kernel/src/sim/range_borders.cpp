#include "sim/range_borders.hpp"

namespace ovoid {

std::vector<std::uint32_t> border_order(const NeighbourList& nl, const ThreadRanges& ranges, std::size_t n) {
  if (ranges.count() < 2 || nl.first.size() != n + 1) return {};
  std::vector<std::uint32_t> range_of(n);
  for (int r = 0; r < ranges.count(); ++r)
    for (std::size_t i = ranges.begin(r); i < ranges.end(r); ++i) range_of[i] = static_cast<std::uint32_t>(r);
  // Per particle: 1 reached by a lower range's pairs, 2 by a higher one's
  // only, 0 by none (interior).
  enum : std::uint8_t { kInterior = 0, kFromLower = 1, kFromHigher = 2 };
  std::vector<std::uint8_t> reached(n, kInterior);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = nl.first[i]; k < nl.first[i + 1]; ++k) {
      const std::uint32_t j = nl.partner[k];
      if (range_of[j] > range_of[i]) reached[j] = kFromLower;
      else if (range_of[j] < range_of[i] && reached[j] == kInterior) reached[j] = kFromHigher;
    }
  std::vector<std::uint32_t> order;
  order.reserve(n);
  for (int r = 0; r < ranges.count(); ++r)
    for (const std::uint8_t group : {kFromLower, kInterior, kFromHigher})
      for (std::size_t i = ranges.begin(r); i < ranges.end(r); ++i)
        if (reached[i] == group) order.push_back(static_cast<std::uint32_t>(i));
  bool same = true;
  for (std::size_t k = 0; same && k < n; ++k) same = order[k] == k;
  if (same) order.clear();
  return order;
}

}  // namespace ovoid
