#include "parallel/ranks/history_records.hpp"

#include <algorithm>
#include <numeric>

#include "parallel/ranks/particle_pack.hpp"

namespace ovoid {

void HistoryRecords::add_pair(std::uint64_t a, std::uint64_t b, double lambda, const double* h) {
  pair_id.push_back(a);
  pair_id.push_back(b);
  pair_lambda.push_back(lambda);
  pair_history.insert(pair_history.end(), h, h + width);
}

void HistoryRecords::add_wall(std::uint64_t id, std::uint32_t w, const double* h) {
  wall_id.push_back(id);
  wall.push_back(w);
  wall_history.insert(wall_history.end(), h, h + width);
}

HistoryRecords HistoryRecords::of(const ParticleStore& p, const NeighbourList& nl, const WallCandidates& walls,
                                  bool walls_current) {
  HistoryRecords r;
  r.width = static_cast<std::size_t>(nl.width);
  const std::size_t n = p.size();
  if (nl.first.size() == n + 1 && nl.active.size() == nl.partner.size())
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = nl.first[i]; k < nl.first[i + 1]; ++k)
        if (nl.active[k]) r.add_pair(p.id[i], p.id[nl.partner[k]], nl.lambda[k], &nl.history[k * r.width]);
  if (walls_current && walls.first.size() == n + 1)
    for (std::size_t i = 0; i < p.owned(); ++i)
      for (std::uint32_t k = walls.first[i]; k < walls.first[i + 1]; ++k)
        if (walls.active[k]) r.add_wall(p.id[i], walls.wall[k], &walls.history[k * r.width]);
  return r;
}

std::unordered_multimap<std::uint64_t, std::size_t> HistoryRecords::pair_index() const {
  std::unordered_multimap<std::uint64_t, std::size_t> m;
  m.reserve(2 * pairs());
  for (std::size_t k = 0; k < pairs(); ++k) {
    m.emplace(pair_id[2 * k], k);
    m.emplace(pair_id[2 * k + 1], k);
  }
  return m;
}

std::unordered_multimap<std::uint64_t, std::size_t> HistoryRecords::wall_index() const {
  std::unordered_multimap<std::uint64_t, std::size_t> m;
  m.reserve(walls());
  for (std::size_t k = 0; k < walls(); ++k) m.emplace(wall_id[k], k);
  return m;
}

void HistoryRecords::put_for(std::vector<char>& b, std::uint64_t id,
                             const std::unordered_multimap<std::uint64_t, std::size_t>& pair_ix,
                             const std::unordered_multimap<std::uint64_t, std::size_t>& wall_ix) const {
  const auto pr = pair_ix.equal_range(id);
  pack::put(b, static_cast<std::uint32_t>(std::distance(pr.first, pr.second)));
  for (auto it = pr.first; it != pr.second; ++it) {
    const std::size_t k = it->second;
    pack::put(b, pair_id[2 * k]);
    pack::put(b, pair_id[2 * k + 1]);
    pack::put(b, pair_lambda[k]);
    for (std::size_t w = 0; w < width; ++w) pack::put(b, pair_history[k * width + w]);
  }
  const auto wr = wall_ix.equal_range(id);
  pack::put(b, static_cast<std::uint32_t>(std::distance(wr.first, wr.second)));
  for (auto it = wr.first; it != wr.second; ++it) {
    const std::size_t k = it->second;
    pack::put(b, wall[k]);
    for (std::size_t w = 0; w < width; ++w) pack::put(b, wall_history[k * width + w]);
  }
}

void HistoryRecords::append_from(const char*& at, std::uint64_t id) {
  std::vector<double> h(width);
  const auto np = pack::get<std::uint32_t>(at);
  for (std::uint32_t c = 0; c < np; ++c) {
    const auto a = pack::get<std::uint64_t>(at), b = pack::get<std::uint64_t>(at);
    const auto lambda = pack::get<double>(at);
    for (auto& x : h) x = pack::get<double>(at);
    add_pair(a, b, lambda, h.data());
  }
  const auto nw = pack::get<std::uint32_t>(at);
  for (std::uint32_t c = 0; c < nw; ++c) {
    const auto w = pack::get<std::uint32_t>(at);
    for (auto& x : h) x = pack::get<double>(at);
    add_wall(id, w, h.data());
  }
}

namespace {
std::unordered_map<std::uint64_t, std::uint32_t> local_index(const ParticleStore& p) {
  std::unordered_map<std::uint64_t, std::uint32_t> m;
  m.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) m.emplace(p.id[i], static_cast<std::uint32_t>(i));
  return m;
}
}  // namespace

void HistoryRecords::into_list(const ParticleStore& p, NeighbourList& nl) const {
  const auto at = local_index(p);
  struct Entry { std::uint32_t i, j; std::size_t k; };
  std::vector<Entry> e;
  e.reserve(pairs());
  for (std::size_t k = 0; k < pairs(); ++k) {
    const auto a = at.find(pair_id[2 * k]), b = at.find(pair_id[2 * k + 1]);
    if (a == at.end() || b == at.end()) continue;
    if (a->second >= p.owned() && b->second >= p.owned()) continue;  // two ghosts: listed by their owners
    e.push_back({a->second, b->second, k});
  }
  // the same pair may come twice (kept here and brought by a migrant)
  std::stable_sort(e.begin(), e.end(), [](const Entry& x, const Entry& y) { return x.i != y.i ? x.i < y.i : x.j < y.j; });
  e.erase(std::unique(e.begin(), e.end(), [](const Entry& x, const Entry& y) { return x.i == y.i && x.j == y.j; }),
          e.end());
  const std::size_t n = p.size();
  nl.first.assign(n + 1, 0);
  nl.partner.resize(e.size());
  nl.lambda.resize(e.size());
  nl.active.assign(e.size(), 1);
  nl.history.resize(e.size() * width);
  for (std::size_t c = 0; c < e.size(); ++c) {
    ++nl.first[e[c].i + 1];
    nl.partner[c] = e[c].j;
    nl.lambda[c] = pair_lambda[e[c].k];
    std::copy_n(&pair_history[e[c].k * width], width, &nl.history[c * width]);
  }
  std::partial_sum(nl.first.begin(), nl.first.end(), nl.first.begin());
}

void HistoryRecords::into_walls(const ParticleStore& p, std::size_t nwalls, WallCandidates& candidates) const {
  const auto at = local_index(p);
  std::vector<double> dense(p.size() * nwalls * width, 0.0);
  std::vector<std::uint8_t> touching(p.size() * nwalls, 0);
  for (std::size_t k = 0; k < walls(); ++k) {
    const auto i = at.find(wall_id[k]);
    if (i == at.end() || i->second >= p.owned() || wall[k] >= nwalls) continue;
    const std::size_t slot = i->second * nwalls + wall[k];
    touching[slot] = 1;
    std::copy_n(&wall_history[k * width], width, &dense[slot * width]);
  }
  candidates.carry(std::move(dense), std::move(touching));
}

}  // namespace ovoid
