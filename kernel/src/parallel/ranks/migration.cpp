// A list build on several ranks: the particles that left their brick go to
// the rank that owns it now, with every per-particle array and the history
// of their touching pairs and wall contacts keyed by id; then the ghosts
// are listed anew (ghost_exchange.cpp) and the history of every contact
// this rank computes goes back into the list's and the walls' carry-over.
#include <algorithm>
#include <numeric>

#include "parallel/ranks/history_records.hpp"
#include "parallel/ranks/particle_pack.hpp"
#include "parallel/ranks/rank_domain.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

void RankDomain::rebuild_decomposition(Simulation& sim, bool recut_now) {
  ParticleStore& p = sim.state_.particles;
  for (auto& x : p.position) x = sim.state_.box.wrap(x);  // as the build does: bricks hold wrapped centres
  WallCandidates& walls = sim.contact_phase_.wall_candidates();
  HistoryRecords records = HistoryRecords::of(p, sim.state_.neighbours, walls, walls.current(p.size()));
  // The ghosts go (they are listed anew below).
  std::vector<std::uint32_t> owned(p.owned());
  std::iota(owned.begin(), owned.end(), 0u);
  if (owned.size() != p.size()) {
    p.retain(owned);
    sim.renumber_others(owned);
  }
  // A particle crosses at most one brick between builds (it moves less
  // than half the skin); after a recut, one brick along each axis a round.
  int rounds = 1;
  if (recut_now) rounds = std::max({grid_.n[0], grid_.n[1], grid_.n[2]}) - 1;
  for (int r = 0; r < rounds; ++r) migrate(sim, records);
  send_ghosts(sim);
  records.into_list(p, sim.state_.neighbours);
  records.into_walls(p, sim.state_.box.walls.size(), walls);
  ++exchanges_;
}

namespace {
// The next brick towards `to` from `from`: one step along each axis.
std::array<int, 3> hop(const std::array<int, 3>& from, const std::array<int, 3>& to) {
  std::array<int, 3> next{};
  for (std::size_t k = 0; k < 3; ++k) next[k] = from[k] + (to[k] > from[k]) - (to[k] < from[k]);
  return next;
}
}  // namespace

// One round: each owned particle outside this brick to the neighbour on
// its way; those that come in are owned here. Returns the particles sent.
int RankDomain::migrate(Simulation& sim, HistoryRecords& records) {
  ParticleStore& p = sim.state_.particles;
  const std::array<int, 3> me = grid_.index_of(rank());
  const auto pair_ix = records.pair_index();
  const auto wall_ix = records.wall_index();
  std::vector<std::uint64_t> count(peers_.size(), 0);
  for (auto& b : out_) b.assign(sizeof(std::uint64_t), 0);  // the count, filled in below
  std::vector<std::uint32_t> kept;
  kept.reserve(p.size());
  int sent = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const std::array<int, 3> to = grid_.brick_at(p.position[i]);
    if (to == me) {
      kept.push_back(static_cast<std::uint32_t>(i));
      continue;
    }
    const int peer = grid_.rank_of(hop(me, to));
    const auto k = static_cast<std::size_t>(std::lower_bound(peers_.begin(), peers_.end(), peer) - peers_.begin());
    pack::put_particle(out_[k], p, i);
    records.put_for(out_[k], p.id[i], pair_ix, wall_ix);
    ++count[k];
    ++sent;
  }
  for (std::size_t k = 0; k < peers_.size(); ++k) std::memcpy(out_[k].data(), &count[k], sizeof(std::uint64_t));
  if (kept.size() != p.size()) {
    p.retain(kept);
    sim.renumber_others(kept);
  }
  comm_.exchange(peers_, out_, in_, false);
  for (const auto& b : in_) {
    const char* at = b.data();
    const auto n = pack::get<std::uint64_t>(at);
    for (std::uint64_t c = 0; c < n; ++c) {
      pack::append_particle(at, p);
      records.append_from(at, p.id.back());
    }
  }
  p.set_owned(p.size());
  migrated_ += static_cast<std::uint64_t>(sent);
  return sent;
}

}  // namespace ovoid
