// Every per-particle loop of a step (kicks, drift, the neighbour-list check,
// the contact sweep, adding the spills) gives each thread the same
// contiguous range of particles: the forces a thread's contact sweep adds
// are then still in its own cache when the same thread kicks them, and the
// positions its drift writes are the ones its sweep reads first. Without
// this, a particle's data moves between the cores several times a step.
// The executor (parallel/executor.hpp) runs the stages over them.
#pragma once
#include <algorithm>
#include <cstdint>
#include <vector>

namespace ovoid {

class ParticleRanges {
 public:
  // Cuts [0, n) into `threads` ranges of about equal work. pair_prefix: the neighbour list's first[] (n + 1
  // entries), the candidate pairs listed under each particle; touching: per
  // pair, whether it touched at the last step (the list carries that over).
  // Null: particles only. The weights are the measured costs on the seed beds, in
  // units of one candidate's first pass (~3-10 ns): a particle's
  // integration, wall checks and list check about 4, a touching pair's
  // geometry, law and flush about 10 more.
  void balance(std::size_t n, const std::uint32_t* pair_prefix, const std::uint8_t* touching, int threads) {
    constexpr std::uint64_t kParticle = 4, kContact = 10;
    const auto work = [&](std::size_t i) {
      std::uint64_t w = kParticle;
      if (!pair_prefix) return w;
      w += pair_prefix[i + 1] - pair_prefix[i];
      if (touching)
        for (std::uint32_t k = pair_prefix[i]; k < pair_prefix[i + 1]; ++k) w += kContact * touching[k];
      return w;
    };
    threads = std::max(threads, 1);
    std::uint64_t total = 0;
    for (std::size_t i = 0; i < n; ++i) total += work(i);
    cut_.assign(static_cast<std::size_t>(threads) + 1, n);
    cut_[0] = 0;
    work_.assign(static_cast<std::size_t>(threads), 0);
    std::size_t i = 0;
    std::uint64_t done = 0;  // work of [0, i)
    for (int t = 0; t < threads; ++t) {
      const auto share = total * static_cast<std::uint64_t>(t + 1) / static_cast<std::uint64_t>(threads);
      const std::uint64_t before = done;
      while (i < n && done < share) done += work(i++);
      if (t + 1 < threads) cut_[static_cast<std::size_t>(t) + 1] = i;
      work_[static_cast<std::size_t>(t)] = done - before;
    }
    n_ = n;
  }
  // The work units of each range at the last balance(), and as fractions.
  const std::vector<std::uint64_t>& work() const { return work_; }
  std::vector<double> work_shares() const {
    double total = 0;
    for (const auto w : work_) total += static_cast<double>(w);
    std::vector<double> shares;
    for (const auto w : work_) shares.push_back(total > 0 ? static_cast<double>(w) / total : 0.0);
    return shares;
  }
  int count() const { return static_cast<int>(cut_.size()) - 1; }
  std::size_t begin(int r) const { return cut_[static_cast<std::size_t>(r)]; }
  std::size_t end(int r) const { return cut_[static_cast<std::size_t>(r) + 1]; }
  // True when there is one range per thread and they cover exactly [0, n).
  bool fits(std::size_t n, int threads) const { return !cut_.empty() && n_ == n && count() == threads; }

 private:
  std::vector<std::size_t> cut_;
  std::vector<std::uint64_t> work_;
  std::size_t n_ = 0;
};

}  // namespace ovoid
