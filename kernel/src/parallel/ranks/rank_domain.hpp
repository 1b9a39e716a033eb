// A run on several ranks (mpirun): each rank owns the particles of its
// brick (bricks.hpp) and holds ghost copies of its neighbours' particles
// within the neighbour cutoff of its brick. The step calls in at the points
// where its stages already meet, as `once` stages on the team's leader:
//   after the drift:  the ghosts' new state; whether any rank moved skin/2
//   after the books:  at a list build (due on every rank alike),
//                     the migrants that left their brick (every per-particle
//                     array and their pair and wall history) and the ghosts
//                     listed anew (migration.cpp, ghost_exchange.cpp)
// Each pair with a ghost is computed on both ranks that hold it (its
// history kept on both), so no force goes back: ARCHITECTURE.md says why.
#pragma once
#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "ovoid/plugin.hpp"
#include "parallel/ranks/bricks.hpp"
#include "parallel/ranks/rank_comm.hpp"

namespace ovoid {

class Simulation;
class ParticleStore;
struct HistoryRecords;

class RankDomain {
 public:
  // Null on one rank. Throws InputError for what several ranks cannot run
  // yet (every rank parses the same file, so every rank throws alike).
  static std::unique_ptr<RankDomain> for_scene(Simulation& sim);
  explicit RankDomain(double cutoff);

  // The whole scene's particles are on every rank (the same insertion on
  // each): the bricks are chosen from them and each rank keeps its own.
  void decompose(Simulation& sim);
  // Each first agrees with the other ranks (a gather carrying the failure
  // flag), then exchanges with the neighbours.
  void after_drift(Simulation& sim, bool& moved);
  void after_books(Simulation& sim, bool& list_due);
  // The particles were renumbered (new index k was old index order[k];
  // an order that leaves some out drops them).
  void renumbered(const std::vector<std::uint32_t>& order);
  // The monitors as totals over the ranks (particles, energy, contacts...).
  void reduce_monitors(const Simulation& sim, Figures& monitors);
  // True on every rank when any rank asks.
  bool any(bool mine);
  // A failure on this rank: the other ranks learn of it at their next
  // gather. Nothing more is gathered after it.
  void fail(const std::exception& e);
  // Per-rank figures for summary.json (gathers: every rank calls it).
  void gather_figures(const Simulation& sim);
  void summarise(const ParticleStore& particles, nlohmann::ordered_json& j) const;
  int rank() const { return comm_.rank(); }
  int size() const { return comm_.size(); }
  double cutoff() const { return cutoff_; }

 private:
  RankComm comm_;
  BrickGrid grid_;
  double cutoff_;
  std::vector<int> peers_;  // neighbouring ranks, ascending
  // Per peer: the local indices of the owned particles sent to it as
  // ghosts, and of the ghosts it sent here, in message order.
  std::vector<std::vector<std::uint32_t>> send_, recv_;
  std::vector<std::vector<char>> out_, in_;  // message buffers, kept
  bool moved_anywhere_ = false;  // this step's after_drift: some rank moved half the skin
  std::uint64_t migrated_ = 0, recuts_ = 0, exchanges_ = 0, refreshes_ = 0;
  double imbalance_ = 1, worst_imbalance_ = 1;
  // gathered at the end
  std::vector<RankComm::Row> figures_;

  void set_grid(const BrickGrid& grid);
  void check_balance(Simulation& sim, const std::vector<RankComm::Row>& rows, bool& recut_now);
  void rebuild_decomposition(Simulation& sim, bool recut_now);
  void send_ghosts(Simulation& sim);
  void refresh_ghosts(Simulation& sim);
  int migrate(Simulation& sim, HistoryRecords& records);
};

}  // namespace ovoid
