#include "sim/neighbour.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>

#include "sim/binary_io.hpp"
#include "sim/range_loop.hpp"

namespace ovoid {

void NeighbourList::configure(double skin_, int history_width) {
  skin = skin_;
  width = history_width;
}

std::size_t NeighbourList::bytes() const {
  auto cap = [](const auto& v) { return v.capacity() * sizeof(v[0]); };
  return cap(first) + cap(partner) + cap(shift) + cap(history) + cap(lambda) + cap(active) + cap(gap) +
         cap(travel_at_gap) +
         cap(reference_) + cap(cell_head_) + cap(cell_next_);
}

bool NeighbourList::update(ParticleStore& p, const Box& box, const ThreadRanges& ranges, bool force) {
  // (Ranges that do not cover the store cannot check it: rebuilding is always safe.)
  bool due = force || reference_.size() != p.size() || !ranges.fits(p.size(), ranges.count());
  if (!due) {
    const double limit2 = 0.25 * skin * skin;
    std::atomic<bool> moved{false};
    for_each_range(ranges, [&](int, std::size_t begin, std::size_t end) {
      bool far = false;
      #pragma omp simd reduction(|| : far)
      for (std::size_t i = begin; i < end; ++i) far = far || norm2(p.position[i] - reference_[i]) > limit2;
      if (far) moved.store(true, std::memory_order_relaxed);
    });
    due = moved.load(std::memory_order_relaxed);
  }
  if (!due) return false;
  for (auto& x : p.position) x = box.wrap(x);
  build(p, box);
  return true;
}

// Particles keep their index for good (a store only grows), and both lists
// hold each particle's partners in ascending order: the history of a pair
// still listed is found by walking the two lists side by side, as LAMMPS'
// fix neigh/history carries it by tags.
void NeighbourList::carry_history(const std::vector<std::uint32_t>& old_first,
                                  const std::vector<std::uint32_t>& old_partner,
                                  const std::vector<double>& old_history, const std::vector<double>& old_lambda,
                                  const std::vector<std::uint8_t>& old_active) {
  const std::size_t old_n = old_first.empty() ? 0 : std::min(old_first.size() - 1, first.size() - 1);
  const std::size_t w = static_cast<std::size_t>(width);
  for (std::size_t i = 0; i < old_n; ++i) {
    std::uint32_t k = first[i];
    for (std::uint32_t o = old_first[i]; o < old_first[i + 1]; ++o) {
      if (!old_active[o]) continue;
      while (k < first[i + 1] && partner[k] < old_partner[o]) ++k;
      if (k == first[i + 1]) break;
      if (partner[k] != old_partner[o]) continue;  // the pair left the list
      active[k] = 1;
      lambda[k] = old_lambda[o];
      std::copy_n(old_history.begin() + o * w, w, history.begin() + k * w);
    }
  }
}

void NeighbourList::build(ParticleStore& p, const Box& box) {
  const std::size_t n = p.size();
  // The old list, for the history of its touching pairs.
  const std::vector<std::uint32_t> old_first = std::move(first), old_partner = std::move(partner);
  const std::vector<double> old_history = std::move(history), old_lambda = std::move(lambda);
  const std::vector<std::uint8_t> old_active = std::move(active);
  double rmax = 0;
  for (const auto& t : p.types) rmax = std::max(rmax, t.bounding_radius);
  const double cell = 2 * rmax + skin;
  int nc[3];
  Vec3 len = box.length();
  for (int k = 0; k < 3; ++k) nc[k] = std::max(1, static_cast<int>(std::floor(len[k] / cell)));
  // A dilute scene in a big box (a freeboard, a falling particle) must not
  // pay for empty bins: keep at most ~4 bins per particle by coarsening.
  const double bins_allowed = 4.0 * static_cast<double>(n) + 64;
  for (double bins = static_cast<double>(nc[0]) * nc[1] * nc[2]; bins > bins_allowed;
       bins = static_cast<double>(nc[0]) * nc[1] * nc[2]) {
    const int k = static_cast<int>(std::max_element(nc, nc + 3) - nc);
    nc[k] = std::max(1, nc[k] / 2);
  }
  // Particles may sit slightly outside a non-periodic box: clamp their cell.
  auto cell_of = [&](Vec3 x, int k) {
    const int c = static_cast<int>(std::floor((x[k] - box.lo[k]) / len[k] * nc[k]));
    return std::clamp(c, 0, nc[k] - 1);
  };
  const std::size_t ncell = static_cast<std::size_t>(nc[0]) * nc[1] * nc[2];
  const std::uint32_t none = UINT32_MAX;
  cell_head_.assign(ncell, none);
  cell_next_.assign(n, none);
  std::vector<std::uint32_t> cell_index(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = p.position[i];
    const std::size_t c = cell_of(x, 0) + static_cast<std::size_t>(nc[0]) * (cell_of(x, 1) + static_cast<std::size_t>(nc[1]) * cell_of(x, 2));
    cell_index[i] = static_cast<std::uint32_t>(c);
    cell_next_[i] = cell_head_[c];
    cell_head_[c] = static_cast<std::uint32_t>(i);
  }
  first.assign(n + 1, 0);
  partner.clear();
  shift.clear();
  std::vector<std::uint32_t> mine;
  const bool periodic = box.periodic[0] || box.periodic[1] || box.periodic[2];
  for (std::size_t i = 0; i < n; ++i) {
    first[i] = static_cast<std::uint32_t>(partner.size());
    const Vec3 xi = p.position[i];
    const double ri = p.types[p.type[i]].bounding_radius;
    const int ci[3] = {cell_of(xi, 0), cell_of(xi, 1), cell_of(xi, 2)};
    mine.clear();
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          int c[3] = {ci[0] + dx, ci[1] + dy, ci[2] + dz};
          bool skip = false;
          for (int k = 0; k < 3; ++k) {
            if (c[k] >= 0 && c[k] < nc[k]) continue;
            if (!box.periodic[k]) { skip = true; break; }
            c[k] = (c[k] + nc[k]) % nc[k];
          }
          if (skip) continue;
          const std::size_t cc = c[0] + static_cast<std::size_t>(nc[0]) * (c[1] + static_cast<std::size_t>(nc[1]) * c[2]);
          for (std::uint32_t j = cell_head_[cc]; j != none; j = cell_next_[j]) {
            if (j <= i) continue;
            mine.push_back(j);
          }
        }
    // With fewer than 3 cells along a periodic axis the same j can be reached twice.
    std::sort(mine.begin(), mine.end());
    mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
    for (std::uint32_t j : mine) {
      const Vec3 s = box.image_shift(xi, p.position[j]);
      const double rc = ri + p.types[p.type[j]].bounding_radius + skin;
      if (norm2(p.position[j] + s - xi) > rc * rc) continue;
      partner.push_back(j);
      if (periodic) shift.push_back(s);
    }
  }
  first[n] = static_cast<std::uint32_t>(partner.size());
  partner.shrink_to_fit();
  shift.shrink_to_fit();
  history.assign(partner.size() * width, 0.0);
  lambda.assign(partner.size(), -1.0);  // no warm start yet
  active.assign(partner.size(), 0);
  gap.assign(partner.size(), 0.0f);
  travel_at_gap.assign(partner.size(), 0.0);
  carry_history(old_first, old_partner, old_history, old_lambda, old_active);
  reference_ = p.position;
  ++builds;
}

}  // namespace ovoid

namespace ovoid {

void NeighbourList::save(std::ostream& out) const {
  io::put(out, first); io::put(out, partner); io::put(out, shift); io::put(out, history);
  io::put(out, lambda); io::put(out, active); io::put(out, gap); io::put(out, travel_at_gap);
  io::put(out, reference_); io::put(out, builds);
}

void NeighbourList::load(std::istream& in) {
  io::get(in, first); io::get(in, partner); io::get(in, shift); io::get(in, history);
  io::get(in, lambda); io::get(in, active); io::get(in, gap); io::get(in, travel_at_gap);
  io::get(in, reference_); io::get(in, builds);
}

}  // namespace ovoid
