// Every per-particle loop of a step (kicks, drift, the neighbour-list check,
// the contact sweep, adding the spills) gives each thread the same
// contiguous range of particles: the forces a thread's contact sweep adds
// are then still in its own cache when the same thread kicks them, and the
// positions its drift writes are the ones its sweep reads first. Without
// this, a particle's data moves between the cores several times a step.
// The loop over them, for_each_range, is in sim/range_loop.hpp (for the
// files built with OpenMP).
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

namespace ovoid {

class ThreadRanges {
 public:
  // Cuts [0, n) into `threads` ranges of about equal work: one unit per
  // particle (integration, walls) plus one per candidate pair listed under
  // it (pair_prefix: the neighbour list's first[], n + 1 entries; particles
  // deep in the bed list more pairs than those at its surface). Null:
  // particles only.
  void balance(std::size_t n, const std::uint32_t* pair_prefix, int threads) {
    threads = std::max(threads, 1);
    cut_.assign(static_cast<std::size_t>(threads) + 1, n);
    cut_[0] = 0;
    const auto work = [&](std::size_t i) -> std::uint64_t { return i + (pair_prefix ? pair_prefix[i] : 0); };
    std::size_t i = 0;
    for (int t = 1; t < threads; ++t) {
      const std::uint64_t share = work(n) * static_cast<std::uint64_t>(t) / static_cast<std::uint64_t>(threads);
      while (i < n && work(i) < share) ++i;
      cut_[static_cast<std::size_t>(t)] = i;
    }
    n_ = n;
  }
  int count() const { return static_cast<int>(cut_.size()) - 1; }
  std::size_t begin(int r) const { return cut_[static_cast<std::size_t>(r)]; }
  std::size_t end(int r) const { return cut_[static_cast<std::size_t>(r) + 1]; }
  // True when there is one range per thread and they cover exactly [0, n).
  bool fits(std::size_t n, int threads) const { return !cut_.empty() && n_ == n && count() == threads; }

 private:
  std::vector<std::size_t> cut_;
  std::size_t n_ = 0;
};

}  // namespace ovoid
