#include "sim/neighbour.hpp"


#include <algorithm>
#include <cmath>

#include "core/binary_io.hpp"
#include "core/renumber.hpp"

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

bool NeighbourList::moved_beyond_half_skin(const ParticleStore& p, std::size_t begin, std::size_t end) const {
  if (reference_.size() != p.size()) return true;
  const double limit2 = 0.25 * skin * skin;
  unsigned far = 0;  // an integer reduction: GCC does not vectorise one of bools
  #pragma omp simd reduction(| : far)
  for (std::size_t i = begin; i < end; ++i) far |= norm2(p.position[i] - reference_[i]) > limit2;
  return far != 0;
}

// (Ranges that do not cover the store cannot have been checked: rebuilding is always safe.)
bool NeighbourList::due(const ParticleStore& p, const ParticleRanges& ranges, bool force, bool moved) const {
  return force || moved || reference_.size() != p.size() || !ranges.fits(p.size(), ranges.count());
}

bool NeighbourList::update(ParticleStore& p, const Box& box, Team& team, bool force, bool moved) {
  if (!due(p, team.ranges(), force, moved)) return false;
  build(p, box, team);
  return true;
}

namespace {
// Morton (z-order) key of a cell: cells near in space get near keys, and a
// contiguous range of keys is a compact block of the bed.
std::uint64_t spread_bits(std::uint32_t v) {  // bit b of v to bit 3b (21 bits)
  std::uint64_t x = v & 0x1fffff;
  x = (x | x << 32) & 0x1f00000000ffffULL;
  x = (x | x << 16) & 0x1f0000ff0000ffULL;
  x = (x | x << 8) & 0x100f00f00f00f00fULL;
  x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
  x = (x | x << 2) & 0x1249249249249249ULL;
  return x;
}
}  // namespace

// The particles in the Morton order of their cells (ties by index, so the
// order is unique); empty when they already are.
std::vector<std::uint32_t> NeighbourList::spatial_order(const ParticleStore& p, const Grid& grid) const {
  const std::size_t n = p.size();
  std::vector<std::pair<std::uint64_t, std::uint32_t>> key(n);
  bool sorted = true;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 x = p.position[i];
    // Ghosts (on several ranks) after the owned particles: the top bit.
    const std::uint64_t ghost = i >= p.owned() ? std::uint64_t{1} << 63 : 0;
    key[i] = {ghost | spread_bits(static_cast<std::uint32_t>(grid.cell(x, 0))) |
                  spread_bits(static_cast<std::uint32_t>(grid.cell(x, 1))) << 1 |
                  spread_bits(static_cast<std::uint32_t>(grid.cell(x, 2))) << 2,
              static_cast<std::uint32_t>(i)};
    sorted = sorted && (i == 0 || key[i - 1].first <= key[i].first);
  }
  if (sorted) return {};
  std::sort(key.begin(), key.end());
  std::vector<std::uint32_t> order(n);
  for (std::size_t k = 0; k < n; ++k) order[k] = key[k].second;
  return order;
}

// The history of each pair still listed, found by its two particles: the
// old list's touching pairs in the new local indices (renumbered by `order`,
// if given), sorted, then walked beside the new list, whose partners are in
// ascending order. A pair keeps its owner (the smaller id) through any
// renumbering, so its history keeps its sign; LAMMPS' fix neigh/history
// carries history by tags in the same way.
void NeighbourList::carry_history(const OldList& old, const std::vector<std::uint32_t>& order) {
  const std::size_t old_n = old.first.empty() ? 0 : old.first.size() - 1;
  std::vector<std::uint32_t> now(old_n);  // old index -> new index
  for (std::size_t i = 0; i < old_n; ++i) now[i] = static_cast<std::uint32_t>(i);
  for (std::size_t k = 0; k < order.size(); ++k)
    if (order[k] < old_n) now[order[k]] = static_cast<std::uint32_t>(k);
  struct Kept { std::uint32_t i, j, slot; };
  std::vector<Kept> kept;
  for (std::size_t i = 0; i < old_n; ++i)
    for (std::uint32_t o = old.first[i]; o < old.first[i + 1]; ++o)
      if (old.active[o]) kept.push_back({now[i], now[old.partner[o]], o});
  if (!order.empty())
    std::sort(kept.begin(), kept.end(), [](const Kept& x, const Kept& y) { return x.i != y.i ? x.i < y.i : x.j < y.j; });
  const std::size_t w = static_cast<std::size_t>(width);
  std::uint32_t k = 0;
  for (std::size_t c = 0; c < kept.size(); ++c) {
    const Kept& e = kept[c];
    if (c == 0 || e.i != kept[c - 1].i) k = first[e.i];
    while (k < first[e.i + 1] && partner[k] < e.j) ++k;
    if (k == first[e.i + 1] || partner[k] != e.j) continue;  // the pair left the list
    active[k] = 1;
    lambda[k] = old.lambda[e.slot];
    std::copy_n(old.history.begin() + e.slot * w, w, history.begin() + k * w);
  }
}

void NeighbourList::renumber(const std::vector<std::uint32_t>& order) {
  const std::size_t n = order.size();
  if (n == 0 || first.size() != n + 1) return;
  std::vector<std::uint32_t> now(n);  // old index -> new index
  for (std::size_t k = 0; k < n; ++k) now[order[k]] = static_cast<std::uint32_t>(k);
  // Rows in the new order, each row's partners ascending in the new indices.
  std::vector<std::uint32_t> from = renumber_rows(first, order);
  for (std::size_t k = 0; k < n; ++k)
    std::sort(from.begin() + first[k], from.begin() + first[k + 1],
              [&](std::uint32_t a, std::uint32_t b) { return now[partner[a]] < now[partner[b]]; });
  ovoid::renumber(shift, from); ovoid::renumber(history, from, static_cast<std::size_t>(width));
  ovoid::renumber(lambda, from); ovoid::renumber(active, from); ovoid::renumber(gap, from);
  ovoid::renumber(travel_at_gap, from); ovoid::renumber(partner, from);
  for (auto& j : partner) j = now[j];
  ovoid::renumber(reference_, order);
}

// The rows of the kept particles, each without the pairs whose partner was
// dropped. `kept` ascends, so the partners stay ascending in the new indices.
void NeighbourList::retain(const std::vector<std::uint32_t>& kept) {
  const std::size_t n = first.empty() ? 0 : first.size() - 1;
  if (kept.size() == n && (n == 0 || kept.back() == n - 1)) return;  // nothing dropped
  const std::uint32_t gone = UINT32_MAX;
  std::vector<std::uint32_t> now(n, gone);  // old index -> new index
  for (std::size_t k = 0; k < kept.size(); ++k) now[kept[k]] = static_cast<std::uint32_t>(k);
  std::vector<std::uint32_t> slots, new_first(kept.size() + 1, 0);
  for (std::size_t k = 0; k < kept.size(); ++k) {
    for (std::uint32_t o = first[kept[k]]; o < first[kept[k] + 1]; ++o)
      if (now[partner[o]] != gone) slots.push_back(o);
    new_first[k + 1] = static_cast<std::uint32_t>(slots.size());
  }
  first.swap(new_first);
  auto take = [&](auto& v, std::size_t w = 1) {
    if (v.empty()) return;
    std::remove_reference_t<decltype(v)> out(slots.size() * w);
    for (std::size_t s = 0; s < slots.size(); ++s)
      std::copy_n(v.begin() + static_cast<std::ptrdiff_t>(slots[s] * w), w, out.begin() + static_cast<std::ptrdiff_t>(s * w));
    v.swap(out);
  };
  take(partner); take(shift); take(history, static_cast<std::size_t>(width)); take(lambda); take(active);
  take(gap); take(travel_at_gap);
  for (auto& j : partner) j = now[j];
  if (reference_.size() == n) {
    std::vector<Vec3> reference(kept.size());
    for (std::size_t k = 0; k < kept.size(); ++k) reference[k] = reference_[kept[k]];
    reference_.swap(reference);
  }
  renumbered.clear();
}

NeighbourList::Grid NeighbourList::grid_for(const ParticleStore& p, const Box& box) const {
  Grid g;
  double rmax = 0;
  for (const auto& t : p.types) rmax = std::max(rmax, t.bounding_radius);
  const double cell = 2 * rmax + skin;
  g.lo = box.lo;
  g.len = box.length();
  for (int k = 0; k < 3; ++k) g.nc[k] = std::max(1, static_cast<int>(std::floor(g.len[k] / cell)));
  // A dilute scene in a big box (a freeboard, a falling particle) must not
  // pay for empty bins: keep at most ~4 bins per particle by coarsening.
  const double bins_allowed = 4.0 * static_cast<double>(p.size()) + 64;
  for (double bins = static_cast<double>(g.nc[0]) * g.nc[1] * g.nc[2]; bins > bins_allowed;
       bins = static_cast<double>(g.nc[0]) * g.nc[1] * g.nc[2]) {
    const int k = static_cast<int>(std::max_element(g.nc, g.nc + 3) - g.nc);
    g.nc[k] = std::max(1, g.nc[k] / 2);
  }
  return g;
}

// The partners of particle i (of larger id) within the pair reach, ascending,
// appended to `part` (with their image shifts on periodic axes).
void NeighbourList::find_partners(const ParticleStore& p, const Box& box, const Grid& grid, std::size_t i,
                                  bool periodic, Part& part) const {
  const std::uint32_t none = UINT32_MAX;
  const std::uint64_t* id = p.id.data();
  const Vec3 xi = p.position[i];
  const std::size_t owned = p.owned();
  const double ri = p.types[p.type[i]].bounding_radius;
  const int ci[3] = {grid.cell(xi, 0), grid.cell(xi, 1), grid.cell(xi, 2)};
  std::vector<std::uint32_t>& mine = part.mine;
  mine.clear();
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        int c[3] = {ci[0] + dx, ci[1] + dy, ci[2] + dz};
        bool skip = false;
        for (int k = 0; k < 3; ++k) {
          if (c[k] >= 0 && c[k] < grid.nc[k]) continue;
          if (!box.periodic[k]) { skip = true; break; }
          c[k] = (c[k] + grid.nc[k]) % grid.nc[k];
        }
        if (skip) continue;
        const std::size_t cc = c[0] + static_cast<std::size_t>(grid.nc[0]) * (c[1] + static_cast<std::size_t>(grid.nc[1]) * c[2]);
        // A pair is listed once, under its particle of smaller id; a pair
        // of two ghosts (several ranks) by the ranks that own them.
        for (std::uint32_t j = cell_head_[cc]; j != none; j = cell_next_[j])
          if (id[j] > id[i] && (i < owned || j < owned)) mine.push_back(j);
      }
  // With fewer than 3 cells along a periodic axis the same j can be reached twice.
  std::sort(mine.begin(), mine.end());
  mine.erase(std::unique(mine.begin(), mine.end()), mine.end());
  for (std::uint32_t j : mine) {
    const Vec3 s = box.image_shift(xi, p.position[j]);
    const double rc = ri + p.types[p.type[j]].bounding_radius + skin;
    if (norm2(p.position[j] + s - xi) > rc * rc) continue;
    part.partner.push_back(j);
    if (periodic) part.shift.push_back(s);
  }
}

void NeighbourList::build(ParticleStore& p, const Box& box, Team& team) {
  Building& b = building_;
  team.once([&] {
    for (auto& x : p.position) x = box.wrap(x);
    // The old list, for the history of its touching pairs.
    b.old = OldList{std::move(first), std::move(partner), std::move(history), std::move(lambda), std::move(active)};
    b.grid = grid_for(p, box);
    // Particles near in space near in memory: the pair loops then read
    // neighbours from cache, and each range is a compact block of
    // the bed, whose pairs mostly stay within it.
    b.order = spatial_order(p, b.grid);
    if (!b.order.empty()) p.reorder(b.order);
    const std::size_t n = p.size();
    const std::size_t ncell = static_cast<std::size_t>(b.grid.nc[0]) * b.grid.nc[1] * b.grid.nc[2];
    const std::uint32_t none = UINT32_MAX;
    cell_head_.assign(ncell, none);
    cell_next_.assign(n, none);
    for (std::size_t i = n; i-- > 0;) {  // each cell's chain in ascending index
      const std::size_t c = b.grid.index(p.position[i]);
      cell_next_[i] = cell_head_[c];
      cell_head_[c] = static_cast<std::uint32_t>(i);
    }
    first.assign(n + 1, 0);
    b.parts.assign(static_cast<std::size_t>(team.size()), Part{});
  });
  // Each share of the particles into its own part; the parts are then
  // joined in order, so the list is the same for any team.
  const bool periodic = box.periodic[0] || box.periodic[1] || box.periodic[2];
  team.each_share(p.size(), [&](int share, std::size_t from, std::size_t to) {
    Part& part = b.parts[static_cast<std::size_t>(share)];
    for (std::size_t i = from; i < to; ++i) {
      const std::size_t listed = part.partner.size();
      find_partners(p, box, b.grid, i, periodic, part);
      first[i + 1] = static_cast<std::uint32_t>(part.partner.size() - listed);  // a count for now
    }
  });
  team.once([&] { join_parts(p); });
}

// The parts of a build's pair search into one list, with the old list's
// history carried over.
void NeighbourList::join_parts(const ParticleStore& p) {
  Building& b = building_;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) first[i + 1] += first[i];
  partner.clear();
  shift.clear();
  for (const Part& part : b.parts) {
    partner.insert(partner.end(), part.partner.begin(), part.partner.end());
    shift.insert(shift.end(), part.shift.begin(), part.shift.end());
  }
  std::vector<Part>().swap(b.parts);
  first[n] = static_cast<std::uint32_t>(partner.size());
  partner.shrink_to_fit();
  shift.shrink_to_fit();
  history.assign(partner.size() * width, 0.0);
  lambda.assign(partner.size(), -1.0);  // no warm start yet
  active.assign(partner.size(), 0);
  gap.assign(partner.size(), 0.0f);
  travel_at_gap.assign(partner.size(), 0.0);
  carry_history(b.old, b.order);
  b.old = OldList{};
  reference_ = p.position;
  ++builds;
  renumbered = std::move(b.order);
  b.order.clear();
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
