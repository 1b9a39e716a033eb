// Following a renumbering of the particles (NeighbourList::renumbered): new
// index k takes what old index order[k] had.
#pragma once
#include <cstdint>
#include <vector>

namespace ovoid {

// Per-particle values, `width` consecutive entries per particle. An empty
// vector stays empty; one that does not yet cover particles inserted since
// it was filled gives them value-initialised entries.
template <class T>
void renumber(std::vector<T>& v, const std::vector<std::uint32_t>& order, std::size_t width = 1) {
  if (v.empty() || order.empty()) return;
  if (v.size() < order.size() * width) v.resize(order.size() * width);
  std::vector<T> out(order.size() * width);
  for (std::size_t k = 0; k < order.size(); ++k)
    for (std::size_t w = 0; w < width; ++w) out[k * width + w] = v[order[k] * width + w];
  v.swap(out);
}

// Per-particle rows of entries in compressed form (particle i holds entries
// [first[i], first[i + 1])), the rows taken in the new order: `first`
// becomes the new rows' starts; returns, for each new entry slot, the old
// entry it takes, for renumber(values, slots, width) of each per-entry array.
inline std::vector<std::uint32_t> renumber_rows(std::vector<std::uint32_t>& first,
                                                const std::vector<std::uint32_t>& order) {
  std::vector<std::uint32_t> slots, new_first(order.size() + 1, 0);
  slots.reserve(first.empty() ? 0 : first.back());
  for (std::size_t k = 0; k < order.size(); ++k) {
    for (std::uint32_t o = first[order[k]]; o < first[order[k] + 1]; ++o) slots.push_back(o);
    new_first[k + 1] = static_cast<std::uint32_t>(slots.size());
  }
  first.swap(new_first);
  return slots;
}

}  // namespace ovoid
