#include "sim/simulation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

#include "core/text.hpp"
#include "ovoid/errors.hpp"
#include "sim/integrator.hpp"
#include "sim/monitors.hpp"
#include "parallel/halo.hpp"
#include "parallel/ranks/rank_domain.hpp"
#include "sim/scene_checks.hpp"

namespace ovoid {

Simulation::~Simulation() = default;

namespace {
std::string every(std::uint64_t n) { return n == 1 ? "every step" : "every " + std::to_string(n) + " steps"; }
}  // namespace

std::string Simulation::plan() const {
  std::ostringstream o;
  o << "scene " << scene_.name << ": " << state_.particles.size() << " particles now";
  std::uint64_t inserted = 0;
  for (const auto& ins : scene_.insertions) inserted += ins.count;
  if (inserted) o << ", " << inserted << " to insert";
  o << ", " << state_.particles.types.size() << " particle type(s), " << state_.box.walls.size() << " wall(s)\n";
  o << "time step " << state_.dt << " s (" << scene_.dt_reason << ")";
  if (scene_.end_time > 0) o << ", end time " << scene_.end_time << " s";
  if (scene_.max_steps > 0) o << ", at most " << scene_.max_steps << " steps";
  o << ": " << steps_text() << "\n";
  if (state_.cells) o << "cells " << state_.cells->nx << " x " << state_.cells->ny << " x " << state_.cells->nz << "\n";
  o << "phases of a step:\n";
  for (const auto& p : record_.phases) o << "  " << p.name << "  <- " << p.bound << "  (" << p.when << ")\n";
  if (!scene_.left_out.empty()) {
    o << "left out (not needed by this scene):\n";
    for (const auto& l : scene_.left_out) o << "  " << l << "\n";
  }
  for (const auto& w : record_.warnings) o << "warning: " << w << "\n";
  return o.str();
}

std::string Simulation::steps_text() const {
  std::ostringstream o;
  o.precision(15);
  o << planned_steps(state_, scene_) << " steps";
  return o.str();
}

void Simulation::insert_due() {
  ParticleStore& particles = state_.particles;
  std::mt19937_64& rng = state_.rng;
  const std::string& run_file = scene_.run_file;
  for (std::size_t k = 0; k < scene_.insertions.size(); ++k) {
    const Insertion& ins = scene_.insertions[k];
    if (state_.inserted[k] || state_.time + 0.5 * state_.dt < ins.time) continue;
    state_.inserted[k] = true;
    std::uniform_real_distribution<double> u01(0.0, 1.0);
    std::normal_distribution<double> gauss(0.0, 1.0);
    const ParticleType& t = particles.types[ins.type];
    const double r = t.bounding_radius;
    // Random sequential insertion of non-overlapping bounding spheres.
    const std::uint64_t max_attempts = 200 * ins.count + 10000;
    std::uint64_t placed = 0, attempts = 0;
    particles.reserve(particles.size() + ins.count);
    while (placed < ins.count) {
      if (++attempts > max_attempts)
        throw InputError(run_file + " [insert." + ins.name + "] count: the region holds only " + std::to_string(placed) + " of " +
                         std::to_string(ins.count) + " non-overlapping particles of type " + t.name +
                         "; enlarge region_lo..region_hi (its solid fraction by bounding spheres must stay "
                         "below about 0.3) or insert fewer");
      Vec3 x;
      bool fits = true;
      for (int k = 0; k < 3 && fits; ++k) {
        if (ins.hi[k] - ins.lo[k] < 2 * r) fits = false;
        x[k] = ins.lo[k] + r + u01(rng) * (ins.hi[k] - ins.lo[k] - 2 * r);
      }
      if (!fits)
        throw InputError(run_file + " [insert." + ins.name + "]: the region is thinner than one particle (bounding "
                         "diameter " + num(2 * r) + " m)");
      for (std::size_t j = 0; j < particles.size() && fits; ++j) {
        const double rr = r + particles.types[particles.type[j]].bounding_radius;
        if (norm2(particles.position[j] - x) < rr * rr) fits = false;
      }
      if (!fits) continue;
      Quat q;
      if (ins.random_orientation)
        q = normalized(Quat{gauss(rng), gauss(rng), gauss(rng), gauss(rng)});  // uniform on SO(3)
      const double s = ins.velocity_spread;
      const Vec3 v = ins.velocity + Vec3{s * (2 * u01(rng) - 1), s * (2 * u01(rng) - 1), s * (2 * u01(rng) - 1)};
      particles.add(ins.type, x, q, v);
      ++placed;
    }
    porosity_history_stale_ = porosity_history_stale_ || placed > 0;
  }
}

// One range of particles per thread, cut at equal shares of particles plus
// candidate pairs; recut after each neighbour-list build.
void Simulation::balance_ranges(bool group) {
  const std::size_t n = state_.particles.size();
  const bool listed = plugins_.contact && state_.neighbours.first.size() == n + 1;
  executor_.ranges().balance(
      n, listed ? state_.neighbours.first.data() : nullptr,
      listed && state_.neighbours.active.size() == state_.neighbours.pairs() ? state_.neighbours.active.data() : nullptr,
      Executor::threads());
  if (listed && group) group_borders();
}


void Simulation::setup_phases() {
  record_.phases.clear();
  auto add = [&](const std::string& n, const std::string& b, const std::string& w) {
    record_.phases.push_back({n, b, w, 0});
    return record_.phases.size() - 1;
  };
  ph_integrate_ = add("integrate", "kernel: velocity Verlet + body-frame free rotation", "every step");
  ph_neighbour_ = add("neighbour", "kernel: linked cells + Verlet list (skin " + num(state_.neighbours.skin) + " m)",
                      "every step, rebuilt when a particle moved skin/2");
  ph_contact_ = add("contact", "contact plugin " + scene_.plugin_of("contact"), "every step");
  if (has_fluid_phase_) {
    ph_couple_ = add("couple", "kernel: porosity, drag law " + scene_.plugin_of("drag"), every(scene_.coupling_interval));
    ph_fluid_ = add("fluid", "fluid plugin " + scene_.plugin_of("fluid"), every(scene_.coupling_interval));
    ph_fluid_forces_ = add("fluid_forces", "kernel: drag (implicit) + pressure gradient", "every step");
  }
  if (!plugins_.writers.empty()) {
    std::string names;
    for (const auto& w : plugins_.writers) names += (names.empty() ? "" : ", ") + w.name + " (" + every(w.interval) + ")";
    ph_output_ = add("output", names, "per writer");
  }
}

void Simulation::initial_forces() {
  setup_phases();
  if (has_fluid_phase_) {
    FluidContext fctx{&state_.particles, scene_.gas.density, scene_.gas.viscosity, scene_.gravity, state_.time};
    plugins_.fluid->initialise(fctx, *state_.cells);
  }
  insert_due();
  if (ranks_) ranks_->decompose(*this);  // several ranks: each keeps its brick's particles
  state_.particles.clear_forces();
  balance_ranges();
  executor_.run([&](Team& team) {
    if (team.leader()) lap_mark_ = std::chrono::steady_clock::now();
    if (plugins_.contact) {
      state_.neighbours.build(state_.particles, state_.box, team);
      team.once([&] { after_list_build(); });
      contact_phase_.run(state_.particles, state_.neighbours, state_.box, state_.dt, record_.contact_stats, team);
      team.each_range([&](int, std::size_t begin, std::size_t end) {
        contact_phase_.add_spills(state_.particles, begin, end);
        ContactPhase::add_contact_forces(state_.particles, begin, end);
      });
    }
    if (has_fluid_phase_) couple_on(team);
  });
  if (has_fluid_phase_) coupling_.apply_fluid_forces(state_.particles);
}

// The list build renumbered the particles (near in space, near in memory):
// the other per-particle state follows, and the thread ranges are recut.
// A list that the fastest particle will outlive by only a few steps (a pour,
// a bubbling bed) is not worth grouping: the grouping costs about as much as
// some tens of steps gain from it. The guess is from the state alone, so a
// restarted run decides as the uninterrupted one did.
void Simulation::after_list_build() {
  renumber_others(state_.neighbours.renumbered);
  constexpr double kGroupingPaysAfter = 100;  // steps the list is expected to last
  balance_ranges(list_outlasts(kGroupingPaysAfter));
}

// True when no particle moves half the skin, at its present speed, in
// `steps` steps: the list is expected to last that long.
bool Simulation::list_outlasts(double steps) const {
  double fastest2 = 0;
  const ParticleStore& particles = state_.particles;
  for (std::size_t i = 0; i < particles.owned(); ++i) fastest2 = std::max(fastest2, norm2(particles.velocity[i]));
  return std::sqrt(fastest2) * state_.dt * steps < 0.5 * state_.neighbours.skin;
}

// After a new cut, each range's border particles are grouped at its ends
// (range_borders.hpp), whether the cut came with a list build or not (a
// new thread count, a measured recut).
void Simulation::group_borders() {
  if (ranks_) return;  // several ranks: the ghosts stay after the owned particles
  const NeighbourList& list = state_.neighbours;
  const std::vector<std::uint32_t> grouped =
      border_order(PairLists{list.first, list.partner}, executor_.ranges(), state_.particles.size());
  if (grouped.empty()) return;
  state_.particles.reorder(grouped);
  state_.neighbours.renumber(grouped);
  renumber_others(grouped);
}

// The per-particle state outside the store and the list follows a renumbering.
void Simulation::renumber_others(const std::vector<std::uint32_t>& order) {
  if (order.empty()) return;
  if (ranks_) ranks_->renumbered(order);
  contact_phase_.renumber_particles(order);
  coupling_.renumber_particles(order);
}

bool Simulation::all_inserted() const {
  return std::all_of(state_.inserted.begin(), state_.inserted.end(), [](std::uint8_t done) { return done != 0; });
}

std::size_t Simulation::memory_bytes() const {
  return state_.particles.bytes() + state_.neighbours.bytes() + contact_phase_.bytes() + coupling_.bytes();
}


void Simulation::compute_monitors() {
  if (plugins_.contact) contact_phase_.count_contacts(state_.particles, state_.neighbours);
  // a monitor that no longer applies must not linger: made anew each time
  record_.monitors = run_monitors(state_, scene_, record_, plugins_.fluid.get(), !ranks_);
  if (ranks_) ranks_->reduce_monitors(*this, record_.monitors);  // totals over the ranks
}

void Simulation::reset_phase_times() {
  for (auto& p : record_.phases) p.seconds = 0;
}

}  // namespace ovoid
