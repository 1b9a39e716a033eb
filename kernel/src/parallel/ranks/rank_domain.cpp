#include "parallel/ranks/rank_domain.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include <nlohmann/json.hpp>

#include "core/text.hpp"
#include "parallel/ranks/mpi_session.hpp"
#include "sim/bed_porosity.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

namespace {
// Recut when the busiest rank holds this many times the mean: checked at
// every list build (the bed's load moves as it settles or slumps).
constexpr double kRecutAbove = 1.25;

double max_bounding_radius(const ParticleStore& p) {
  double r = 0;
  for (const auto& t : p.types) r = std::max(r, t.bounding_radius);
  return r;
}

// What several ranks cannot run yet: refused before anything runs.
void refuse_unsupported(const Simulation& sim, bool has_gas, int ranks) {
  const std::string on = " (mpirun asks for " + std::to_string(ranks) + " ranks)";
  if (has_gas)
    throw InputError(sim.scene().run_file + " [fluid]: a scene with gas runs on one rank only so far" + on +
                     "; run it without mpirun (with --threads), or leave out [fluid]");
  if (!sim.plugins().contact)
    throw InputError(sim.scene().run_file + " [contact] model: several ranks need a contact model" + on);
  for (const auto& ins : sim.scene().insertions)
    if (ins.time > 0)
      throw InputError(sim.scene().run_file + " [insert." + ins.name + "] time: on several ranks every insertion is at "
                       "t = 0 so far" + on + "; set time = 0 or run without mpirun");
  for (const auto& w : sim.plugins().writers)
    if (w.name != "series")
      throw InputError(sim.scene().run_file + " [output." + w.label + "] writer " + w.name +
                       ": on several ranks only the series writer (and summary.json) is written so far" + on +
                       "; leave out this section or run without mpirun");
  if (!sim.scene().load_walls.empty())
    throw InputError(sim.scene().run_file + " [run] wall_loads: the loads on walls are not summed over ranks yet" + on +
                     "; leave out wall_loads or run without mpirun");
  if (!sim.scene().restart_from.empty())
    throw InputError(sim.scene().run_file + " [run] restart: checkpoints are not read on several ranks yet" + on);
}
}  // namespace

RankDomain::RankDomain(double cutoff) : cutoff_(cutoff) {}

std::unique_ptr<RankDomain> RankDomain::for_scene(Simulation& sim) {
  const int ranks = MpiSession::size();
  if (ranks <= 1) return nullptr;
  refuse_unsupported(sim, sim.state_.cells || sim.has_fluid_phase_, ranks);
  // The list's reach: two bounding radii and the skin.
  const double cutoff = 2 * max_bounding_radius(sim.state_.particles) + sim.state_.neighbours.skin;
  const std::array<bool, 3> periodic{sim.state_.box.periodic[0], sim.state_.box.periodic[1], sim.state_.box.periodic[2]};
  const std::array<int, 3> fit = bricks_that_fit(sim.state_.box.lo, sim.state_.box.hi, periodic, cutoff);
  bool factors = false;
  for (int nx = 1; nx <= fit[0]; ++nx)
    for (int ny = 1; ny <= fit[1]; ++ny)
      factors = factors || (ranks % (nx * ny) == 0 && ranks / (nx * ny) <= fit[2]);
  if (!factors)
    throw InputError(sim.scene().run_file + " [domain] lo, hi: " + std::to_string(ranks) + " ranks (mpirun -np) do not "
                     "fit: the box holds at most " + std::to_string(fit[0]) + " x " + std::to_string(fit[1]) +
                     " x " + std::to_string(fit[2]) + " bricks no thinner than the neighbour cutoff " +
                     num(cutoff) + " m (two bounding radii and the skin; periodic axes are not cut); run on "
                     "a number of ranks that is a product of bricks along x, y, z within those counts");
  auto d = std::make_unique<RankDomain>(cutoff);
  // Only rank 0 writes: the others keep the slots (the same frames, the
  // same reductions) without a writer.
  if (d->rank() != 0)
    for (auto& w : sim.plugins_.writers) w.writer.reset();
  return d;
}

void RankDomain::set_grid(const BrickGrid& grid) {
  grid_ = grid;
  peers_ = grid_.neighbours(rank(), cutoff_);
  send_.assign(peers_.size(), {});
  recv_.assign(peers_.size(), {});
  out_.assign(peers_.size(), {});
  in_.assign(peers_.size(), {});
}

void RankDomain::decompose(Simulation& sim) {
  comm_.gather({});  // every rank got here: the exchanges below cannot wait for a rank that failed
  ParticleStore& p = sim.state_.particles;
  for (auto& x : p.position) x = sim.state_.box.wrap(x);
  const std::array<bool, 3> periodic{sim.state_.box.periodic[0], sim.state_.box.periodic[1], sim.state_.box.periodic[2]};
  const BrickGrid g = choose_bricks(p.position, sim.state_.box.lo, sim.state_.box.hi, periodic, cutoff_, size());
  if (g.count() != size())
    throw InputError(sim.scene().run_file + " [domain]: no brick grid of " + std::to_string(size()) +
                     " bricks fits this scene's particles");
  set_grid(g);
  std::vector<std::uint32_t> kept;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (grid_.rank_at(p.position[i]) == rank()) kept.push_back(static_cast<std::uint32_t>(i));
  p.retain(kept);
  sim.renumber_others(kept);
  send_ghosts(sim);
}

void RankDomain::after_drift(Simulation& sim, bool& moved) {
  RankComm::Row row{};
  row[1] = moved ? 1 : 0;
  const auto rows = comm_.gather(row);
  moved = std::any_of(rows.begin(), rows.end(), [](const RankComm::Row& r) { return r[1] != 0; });
  moved_anywhere_ = moved;
  refresh_ghosts(sim);
}

// Without gas or later insertions a list is due exactly when a particle
// moved half the skin on some rank (the books then remove escaped
// particles too), so a step without a build needs no second gather. One
// with a build gathers once more before its exchanges: a rank whose books
// failed must not leave the others waiting for its messages.
void RankDomain::after_books(Simulation& sim, bool& list_due) {
  if (!moved_anywhere_) {
    if (list_due)
      throw RunError("the neighbour list is due on rank " + std::to_string(rank()) +
                     " though no particle moved half the skin on any rank: the ranks would part ways");
    return;
  }
  RankComm::Row row{};
  row[1] = list_due ? 1 : 0;
  row[2] = static_cast<double>(sim.state_.particles.owned());
  const auto rows = comm_.gather(row);
  list_due = true;
  bool recut_now = false;
  check_balance(sim, rows, recut_now);
  rebuild_decomposition(sim, recut_now);
}

// The imbalance (busiest rank over the mean) at a list build; above
// kRecutAbove the cuts are made anew from the summed counts per plane.
void RankDomain::check_balance(Simulation& sim, const std::vector<RankComm::Row>& rows, bool& recut_now) {
  double total = 0, most = 0;
  for (const auto& r : rows) {
    total += r[2];
    most = std::max(most, r[2]);
  }
  const double mean = total / static_cast<double>(rows.size());
  imbalance_ = mean > 0 ? most / mean : 1;
  worst_imbalance_ = std::max(worst_imbalance_, imbalance_);
  if (imbalance_ <= kRecutAbove) return;
  std::array<PlaneCounts, 3> counts = empty_counts(sim.state_.box.lo, sim.state_.box.hi, cutoff_);
  const ParticleStore& p = sim.state_.particles;
  for (std::size_t i = 0; i < p.owned(); ++i)
    for (int k = 0; k < 3; ++k) counts[static_cast<std::size_t>(k)].add(sim.state_.box.wrap(p.position[i])[k]);
  std::vector<double> flat;
  for (const auto& c : counts) flat.insert(flat.end(), c.count.begin(), c.count.end());
  comm_.sum(flat);
  std::size_t at = 0;
  for (auto& c : counts)
    for (auto& v : c.count) v = flat[at++];
  BrickGrid g = grid_;
  recut(g, counts, cutoff_);
  set_grid(g);
  ++recuts_;
  recut_now = true;
}

void RankDomain::renumbered(const std::vector<std::uint32_t>& order) {
  if (order.empty()) return;
  const std::uint32_t gone = UINT32_MAX;
  std::uint32_t top = 0;
  for (auto o : order) top = std::max(top, o);
  std::vector<std::uint32_t> now(static_cast<std::size_t>(top) + 1, gone);
  for (std::size_t k = 0; k < order.size(); ++k) now[order[k]] = static_cast<std::uint32_t>(k);
  auto follow = [&](std::vector<std::uint32_t>& list) {
    std::size_t w = 0;
    for (std::uint32_t i : list)
      if (i < now.size() && now[i] != gone) list[w++] = now[i];
    list.resize(w);
  };
  for (auto& l : send_) follow(l);
  for (auto& l : recv_) follow(l);
}

void RankDomain::reduce_monitors(const Simulation& sim, Figures& monitors) {
  if (comm_.failed()) return;  // the run is ending: this rank's own figures
  const ParticleStore& p = sim.state_.particles;
  const std::size_t n = p.owned();
  const MotionSums s = motion_sums(p, n, sim.state_.box.lo.z);
  const NeighbourList& nl = sim.state_.neighbours;
  double pairs = 0, contacts = 0;  // a pair counts on the rank owning its listing particle
  if (nl.first.size() == p.size() + 1 && nl.active.size() == nl.partner.size())
    for (std::size_t i = 0; i < n; ++i)
      for (std::uint32_t k = nl.first[i]; k < nl.first[i + 1]; ++k) pairs += nl.active[k];
  for (std::size_t i = 0; i < n; ++i) contacts += p.contacts[i];
  RankComm::Row row{};
  row[1] = static_cast<double>(n);
  row[2] = s.kinetic_energy;
  row[3] = s.speed2;
  row[4] = s.height;
  row[5] = pairs;
  row[6] = contacts;
  row[7] = sim.record_.contact_stats.max_overlap_ratio;
  row[8] = sim.record_.contact_stats.max_overlap;
  const Vec3 extents = half_extent_sums(p, n);
  for (int k = 0; k < 3; ++k) row[static_cast<std::size_t>(9 + k)] = extents[k];
  RankComm::Row sum{}, most{};
  for (const auto& r : comm_.gather(row))
    for (std::size_t k = 0; k < sum.size(); ++k) {
      sum[k] += r[k];
      most[k] = std::max(most[k], r[k]);
    }
  const double count = sum[1], per = std::max(1.0, count);
  monitors.set("particles", count, "-");
  monitors.set("kinetic_energy", sum[2], "J");
  monitors.set("rms_speed", std::sqrt(sum[3] / per), "m/s");
  // each particle's contacts: 2 per pair, 1 per wall
  monitors.set("contacts", sum[5], "-");
  monitors.set("wall_contacts", sum[6] - 2 * sum[5], "-");
  monitors.set("coordination_number", 2.0 * sum[5] / per, "-");
  monitors.set("max_overlap_ratio", most[7], "-");
  monitors.set("max_overlap", most[8], "m");
  const double height = count > 0 ? 2 * sum[4] / count : 0.0;  // as bed_height()
  monitors.set("bed_height", height, "m");
  // the bed's porosity as bed_porosity(): the region from the totals, then
  // the solid in it summed over the ranks
  BedRegion region = bed_porosity_region(p, sim.state_.box, height);
  for (int k = 0; k < 3; ++k) region.ramp[k] = count > 0 ? sum[static_cast<std::size_t>(9 + k)] / count : 0.0;
  RankComm::Row solid{};
  solid[1] = solid_in_region(p, region, n);
  double total_solid = 0;
  for (const auto& r : comm_.gather(solid)) total_solid += r[1];
  // as bed_porosity() and run_monitors on one rank: none for an empty
  // region, nor for one so thin (round-off) that the solid overfills it
  const double eps = region.volume() > 0 ? 1 - total_solid / region.volume() : -1;
  if (eps >= 0) monitors.set("porosity", eps, "-");
}

bool RankDomain::any(bool mine) {
  RankComm::Row row{};
  row[1] = mine ? 1 : 0;
  const auto rows = comm_.gather(row);
  return std::any_of(rows.begin(), rows.end(), [](const RankComm::Row& r) { return r[1] != 0; });
}

void RankDomain::fail(const std::exception& e) {
  if (dynamic_cast<const RankFailure*>(&e)) return;  // learnt from the others: they know
  comm_.announce_failure();
}

void RankDomain::gather_figures(const Simulation& sim) {
  if (comm_.failed()) return;
  RankComm::Row row{};
  row[1] = static_cast<double>(sim.state_.particles.owned());
  row[2] = static_cast<double>(sim.state_.particles.size() - sim.state_.particles.owned());
  row[3] = comm_.seconds;
  row[4] = static_cast<double>(comm_.bytes_sent);
  row[5] = static_cast<double>(migrated_);
  row[6] = static_cast<double>(exchanges_);
  row[7] = static_cast<double>(refreshes_);
  figures_ = comm_.gather(row);
}

void RankDomain::summarise(const ParticleStore& particles, nlohmann::ordered_json& j) const {
  nlohmann::ordered_json r;
  r["count"] = size();
  r["bricks"] = grid_.n;
  r["cuts"] = {{"x", grid_.cut[0]}, {"y", grid_.cut[1]}, {"z", grid_.cut[2]}};
  r["neighbour_cutoff"] = cutoff_;
  r["recut_above_imbalance"] = kRecutAbove;
  r["recuts"] = recuts_;
  r["imbalance_at_last_build"] = imbalance_;
  r["worst_imbalance_at_builds"] = worst_imbalance_;
  if (figures_.empty()) {
    r["per_rank"] = "not gathered: the run ended by a failure";
    j["ranks"] = r;
    return;
  }
  std::vector<double> owned, ghosts, seconds, bytes_per_step, migrated;
  double total = 0, most = 0;
  for (const auto& f : figures_) {
    owned.push_back(f[1]);
    ghosts.push_back(f[2]);
    seconds.push_back(f[3]);
    bytes_per_step.push_back(f[7] > 0 ? f[4] / f[7] : 0.0);
    migrated.push_back(f[5]);
    total += f[1];
    most = std::max(most, f[1]);
  }
  const double mean = total / static_cast<double>(figures_.size());
  r["particles"] = owned;
  r["ghosts"] = ghosts;
  r["imbalance"] = mean > 0 ? most / mean : 1.0;
  r["communication_seconds"] = seconds;
  r["communication_bytes_per_step"] = bytes_per_step;
  r["migrated"] = migrated;
  r["exchanges_at_builds"] = figures_[0][6];
  j["ranks"] = r;
  const double steps = j.value("steps", 0.0), wall = j.value("wall_seconds", 0.0);
  j["particles"] = total;
  j["particles_removed"] = static_cast<double>(particles.added()) - total;  // ids are global
  j["particle_steps_per_second"] = wall > 0 ? total * steps / wall : 0.0;
}

}  // namespace ovoid
