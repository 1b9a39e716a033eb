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

}  // namespace ovoid
