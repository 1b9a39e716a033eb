#include "sim/wall_candidates.hpp"

#include <algorithm>

#include "core/binary_io.hpp"
#include "core/renumber.hpp"

namespace ovoid {

void WallCandidates::update(const ParticleStore& p, const Box& box, double skin, std::uint64_t build, int width) {
  const std::size_t n = p.size(), walls = box.walls.size(), w_ = static_cast<std::size_t>(width);
  if (build == build_ && first.size() == n + 1) return;
  build_ = build;
  std::vector<std::uint32_t> old_first = std::move(first), old_wall = std::move(wall);
  std::vector<double> old_history = std::move(history);
  std::vector<std::uint8_t> old_active = std::move(active);
  first.assign(n + 1, 0);
  wall.clear();
  for (std::size_t i = 0; i < n; ++i) {
    first[i] = static_cast<std::uint32_t>(wall.size());
    const double reach = p.types[p.type[i]].bounding_radius + skin;
    for (std::size_t w = 0; w < walls; ++w)
      if (box.walls[w].gap(p.position[i]) < reach)
        wall.push_back(static_cast<std::uint32_t>(w));
  }
  first[n] = static_cast<std::uint32_t>(wall.size());
  history.assign(wall.size() * w_, 0.0);
  active.assign(wall.size(), 0);
  // A touching pair stays a candidate (it is within the bounding radius), so
  // only pairs that no longer touch can drop out of the list.
  auto take = [&](std::size_t k, const double* h) {
    active[k] = 1;
    std::copy_n(h, w_, history.begin() + static_cast<std::ptrdiff_t>(k * w_));
  };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t from = i < old_index_.size() ? old_index_[i] : i;  // its index in the old list
    for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
      if (loaded_) {
        const std::size_t slot = from * walls + wall[k];
        if (slot < loaded_active_.size() && loaded_active_[slot]) take(k, &loaded_history_[slot * w_]);
      } else if (from + 1 < old_first.size()) {
        for (std::uint32_t o = old_first[from]; o < old_first[from + 1]; ++o)
          if (old_wall[o] == wall[k] && old_active[o]) take(k, &old_history[o * w_]);
      }
    }
  }
  old_index_.clear();
  loaded_ = false;
  loaded_history_.clear();
  loaded_active_.clear();
}

void WallCandidates::renumber_particles(const std::vector<std::uint32_t>& order) {
  if (!loaded_ && old_index_.empty() && first.size() == order.size() + 1) {
    // A current list (a renumbering between list builds: a new cut's
    // grouping): its rows follow their particles now, so the candidates and
    // their history stay exactly what they were.
    const std::size_t width = wall.empty() ? 0 : history.size() / wall.size();
    const std::vector<std::uint32_t> from = renumber_rows(first, order);
    renumber(wall, from); renumber(active, from); renumber(history, from, width);
    return;
  }
  if (old_index_.empty()) {
    old_index_ = order;
    return;
  }
  // A second renumbering before an update: compose (entries past the first
  // one's are particles inserted since, with no candidates yet).
  std::vector<std::uint32_t> composed(order.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    composed[k] = order[k] < old_index_.size() ? old_index_[order[k]] : order[k];
  old_index_.swap(composed);
}

void WallCandidates::save(std::ostream& out, std::size_t walls, int width) const {
  if (loaded_) {  // restored and saved again before any step
    io::put(out, loaded_history_);
    io::put(out, loaded_active_);
    return;
  }
  const std::size_t n = first.empty() ? 0 : first.size() - 1, w_ = static_cast<std::size_t>(width);
  std::vector<double> dense_history(n * walls * w_, 0.0);
  std::vector<std::uint8_t> dense_active(n * walls, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (std::uint32_t k = first[i]; k < first[i + 1]; ++k) {
      const std::size_t slot = i * walls + wall[k];
      dense_active[slot] = active[k];
      std::copy_n(&history[k * w_], w_, &dense_history[slot * w_]);
    }
  io::put(out, dense_history);
  io::put(out, dense_active);
}

void WallCandidates::load(std::istream& in) {
  io::get(in, loaded_history_);
  io::get(in, loaded_active_);
  loaded_ = true;
  build_ = UINT64_MAX;  // rebuilt, from the loaded history, at the next update
}

void WallCandidates::carry(std::vector<double> dense_history, std::vector<std::uint8_t> dense_active) {
  loaded_history_ = std::move(dense_history);
  loaded_active_ = std::move(dense_active);
  loaded_ = true;
  old_index_.clear();
  build_ = UINT64_MAX;
}

std::size_t WallCandidates::bytes() const {
  return (first.capacity() + wall.capacity()) * sizeof(std::uint32_t) + history.capacity() * sizeof(double) +
         active.capacity();
}

}  // namespace ovoid
