#include "parallel/halo.hpp"

#include <algorithm>

namespace ovoid {

// Called every step, so the check allocates nothing; the halos change only
// with a list build or a new cut.
void RangeHalos::update(const PairLists& pairs, std::uint64_t build, const ParticleRanges& ranges, std::size_t n) {
  const int count = ranges.count();
  ranges_ = count;
  if (count < 2) return;
  const auto slots = static_cast<std::size_t>(count);
  bool same = build == build_ && cut_.size() == slots;
  for (std::size_t r = 0; same && r < slots; ++r) same = cut_[r] == ranges.end(static_cast<int>(r));
  if (same) return;
  build_ = build;
  cut_.clear();
  for (int r = 0; r < count; ++r) cut_.push_back(ranges.end(r));
  if (spill_.size() < slots) spill_.resize(slots);
  const bool listed = pairs.first.size() == n + 1;
  for (int r = 0; r < count; ++r) {
    Spill& s = spill_[static_cast<std::size_t>(r)];
    s.member.clear();
    s.slot.assign(n, Spill::kNone);
    const std::size_t begin = ranges.begin(r), end = ranges.end(r);
    for (std::size_t k = listed ? pairs.first[begin] : 0, last = listed ? pairs.first[end] : 0; k < last; ++k) {
      const std::uint32_t j = pairs.partner[k];
      if ((j >= begin && j < end) || s.slot[j] != Spill::kNone) continue;
      s.slot[j] = static_cast<std::uint32_t>(s.member.size());
      s.member.push_back(j);
    }
    s.sum.assign(s.member.size(), Sum{});
  }
}

RangeHalos::Spill* RangeHalos::cleared(int range) {
  Spill& spill = spill_[static_cast<std::size_t>(range)];
  std::fill(spill.sum.begin(), spill.sum.end(), Sum{});
  return &spill;
}

void RangeHalos::add_to(Vec3* force, Vec3* torque, std::size_t begin, std::size_t end) const {
  if (!spilled()) return;
  for (int r = 0; r < ranges_; ++r) {
    const Spill& s = spill_[static_cast<std::size_t>(r)];
    for (std::size_t k = 0; k < s.member.size(); ++k) {
      const std::uint32_t j = s.member[k];
      if (j < begin || j >= end) continue;
      force[j] += s.sum[k].force;
      torque[j] += s.sum[k].torque;
    }
  }
}

std::size_t RangeHalos::bytes() const {
  std::size_t b = 0;
  for (const Spill& s : spill_)
    b += (s.slot.capacity() + s.member.capacity()) * sizeof(std::uint32_t) + s.sum.capacity() * sizeof(Sum);
  return b;
}

std::vector<std::uint32_t> border_order(const PairLists& pairs, const ParticleRanges& ranges, std::size_t n) {
  if (ranges.count() < 2 || pairs.first.size() != n + 1) return {};
  std::vector<std::uint32_t> range_of(n);
  for (int r = 0; r < ranges.count(); ++r)
    for (std::size_t i = ranges.begin(r); i < ranges.end(r); ++i) range_of[i] = static_cast<std::uint32_t>(r);
  // Per particle: 1 reached by a lower range's pairs, 2 by a higher one's
  // only, 0 by none (interior).
  enum : std::uint8_t { kInterior = 0, kFromLower = 1, kFromHigher = 2 };
  std::vector<std::uint8_t> reached(n, kInterior);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = pairs.first[i]; k < pairs.first[i + 1]; ++k) {
      const std::uint32_t j = pairs.partner[k];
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
