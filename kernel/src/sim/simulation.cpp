#include "sim/simulation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

#include "core/text.hpp"
#include "ovoid/errors.hpp"
#include "sim/integrator.hpp"
#include "parallel/halo.hpp"
#include "parallel/ranks/rank_domain.hpp"
#include "sim/scene_checks.hpp"

namespace ovoid {

Simulation::~Simulation() = default;

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
std::string every(std::uint64_t n) { return n == 1 ? "every step" : "every " + std::to_string(n) + " steps"; }
}  // namespace

void Simulation::timed(std::size_t phase, const std::function<void()>& work) {
  const auto t0 = Clock::now();
  work();
  phases[phase].seconds += seconds_since(t0);
}

std::string Simulation::plan() const {
  std::ostringstream o;
  o << "scene " << name << ": " << particles.size() << " particles now";
  std::uint64_t inserted = 0;
  for (const auto& ins : insertions) inserted += ins.count;
  if (inserted) o << ", " << inserted << " to insert";
  o << ", " << particles.types.size() << " particle type(s), " << box.walls.size() << " wall(s)\n";
  o << "time step " << dt << " s (" << dt_reason << ")";
  if (end_time > 0) o << ", end time " << end_time << " s";
  if (max_steps > 0) o << ", at most " << max_steps << " steps";
  o << ": " << steps_text() << "\n";
  if (cells) o << "cells " << cells->nx << " x " << cells->ny << " x " << cells->nz << "\n";
  o << "phases of a step:\n";
  for (const auto& p : phases) o << "  " << p.name << "  <- " << p.bound << "  (" << p.when << ")\n";
  if (!left_out.empty()) {
    o << "left out (not needed by this scene):\n";
    for (const auto& l : left_out) o << "  " << l << "\n";
  }
  for (const auto& w : warnings) o << "warning: " << w << "\n";
  return o.str();
}

std::string Simulation::steps_text() const {
  std::ostringstream o;
  o.precision(15);
  o << planned_steps(*this) << " steps";
  return o.str();
}

void Simulation::insert_due() {
  for (auto& ins : insertions) {
    if (ins.done || time + 0.5 * dt < ins.time) continue;
    ins.done = true;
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
  const std::size_t n = particles.size();
  const bool listed = contact && neighbours.first.size() == n + 1;
  executor_.ranges().balance(
      n, listed ? neighbours.first.data() : nullptr,
      listed && neighbours.active.size() == neighbours.pairs() ? neighbours.active.data() : nullptr,
      Executor::threads());
  if (listed && group) group_borders();
}

std::string Simulation::plugin_of(const std::string& kind) const {
  for (const auto& [k, n] : plugin_names)
    if (k == kind) return n;
  return "-";
}

void Simulation::setup_phases() {
  phases.clear();
  auto add = [&](const std::string& n, const std::string& b, const std::string& w) {
    phases.push_back({n, b, w, 0});
    return phases.size() - 1;
  };
  ph_integrate_ = add("integrate", "kernel: velocity Verlet + body-frame free rotation", "every step");
  ph_neighbour_ = add("neighbour", "kernel: linked cells + Verlet list (skin " + num(neighbours.skin) + " m)",
                      "every step, rebuilt when a particle moved skin/2");
  ph_contact_ = add("contact", "contact plugin " + plugin_of("contact"), "every step");
  if (has_fluid_phase_) {
    ph_couple_ = add("couple", "kernel: porosity, drag law " + plugin_of("drag"), every(coupling_interval));
    ph_fluid_ = add("fluid", "fluid plugin " + plugin_of("fluid"), every(coupling_interval));
    ph_fluid_forces_ = add("fluid_forces", "kernel: drag (implicit) + pressure gradient", "every step");
  }
  if (!writers.empty()) {
    std::string names;
    for (const auto& w : writers) names += (names.empty() ? "" : ", ") + w.name + " (" + every(w.interval) + ")";
    ph_output_ = add("output", names, "per writer");
  }
}

void Simulation::initial_forces() {
  setup_phases();
  if (has_fluid_phase_) {
    FluidContext fctx{&particles, gas.density, gas.viscosity, gravity, time};
    fluid->initialise(fctx, *cells);
  }
  insert_due();
  if (ranks_) ranks_->decompose(*this);  // several ranks: each keeps its brick's particles
  particles.clear_forces();
  balance_ranges();
  executor_.run([&](Team& team) {
    if (team.leader()) lap_mark_ = std::chrono::steady_clock::now();
    if (contact) {
      neighbours.build(particles, box, team);
      team.once([&] { after_list_build(); });
      contact_phase_.run(particles, neighbours, box, dt, contact_stats, team);
      team.each_range([&](int, std::size_t begin, std::size_t end) {
        contact_phase_.add_spills(particles, begin, end);
        ContactPhase::add_contact_forces(particles, begin, end);
      });
    }
    if (has_fluid_phase_) couple_on(team);
  });
  if (has_fluid_phase_) coupling_.apply_fluid_forces(particles);
}

// The list build renumbered the particles (near in space, near in memory):
// the other per-particle state follows, and the thread ranges are recut.
// A list that the fastest particle will outlive by only a few steps (a pour,
// a bubbling bed) is not worth grouping: the grouping costs about as much as
// some tens of steps gain from it. The guess is from the state alone, so a
// restarted run decides as the uninterrupted one did.
void Simulation::after_list_build() {
  renumber_others(neighbours.renumbered);
  constexpr double kGroupingPaysAfter = 100;  // steps the list is expected to last
  balance_ranges(list_outlasts(kGroupingPaysAfter));
}

// True when no particle moves half the skin, at its present speed, in
// `steps` steps: the list is expected to last that long.
bool Simulation::list_outlasts(double steps) const {
  double fastest2 = 0;
  for (std::size_t i = 0; i < particles.owned(); ++i) fastest2 = std::max(fastest2, norm2(particles.velocity[i]));
  return std::sqrt(fastest2) * dt * steps < 0.5 * neighbours.skin;
}

// After a new cut, each range's border particles are grouped at its ends
// (range_borders.hpp), whether the cut came with a list build or not (a
// new thread count, a measured recut).
void Simulation::group_borders() {
  if (ranks_) return;  // several ranks: the ghosts stay after the owned particles
  const std::vector<std::uint32_t> grouped = border_order(PairLists{neighbours.first, neighbours.partner}, executor_.ranges(), particles.size());
  if (grouped.empty()) return;
  particles.reorder(grouped);
  neighbours.renumber(grouped);
  renumber_others(grouped);
}

// The per-particle state outside the store and the list follows a renumbering.
void Simulation::renumber_others(const std::vector<std::uint32_t>& order) {
  if (order.empty()) return;
  if (ranks_) ranks_->renumbered(order);
  contact_phase_.renumber_particles(order);
  coupling_.renumber_particles(order);
}

Frame Simulation::frame(bool final) const {
  return Frame{step, time, &particles, cells ? &*cells : nullptr, &monitors, final, this};
}

void Simulation::write_frame(bool final) {
  if (writers.empty()) return;
  timed(ph_output_, [&] {
    compute_monitors();
    const Frame f = frame(final);
    for (auto& w : writers) {
      if (final && skip_final_output && skip_final_output()) break;
      if (w.writer && (final || step % w.interval == 0)) {
        keep_state_before_frame(w);
        w.writer->write(f);
      }
    }
  });
}

void Simulation::resume_writers() {
  compute_monitors();
  const Frame at = frame(false);
  for (auto& w : writers)
    if (w.writer) w.writer->resume(at);
}

// After a failure (failed) a writer's own error must not hide the run's, nor
// keep the other writers from saving what they hold.
void Simulation::finish_writers(const std::string& status, bool failed) {
  compute_monitors();
  const Frame last = frame(true);
  for (auto& w : writers) {
    if (!w.writer) continue;
    if (skip_final_output && skip_final_output()) break;
    try {
      keep_state_before_frame(w);
      w.writer->finish(last, status);
    } catch (...) {
      if (!failed) throw;
    }
  }
}

std::string Simulation::run(const std::function<void(double)>& progress) {
  const auto t0 = Clock::now();
  std::string status = "completed";
  try {
    if (restored_) resume_writers();
    else initial_forces();
    // A checkpoint of a sampling step was written before that step's sample
    // (the frames come first): the continued run takes it, as the
    // uninterrupted one did.
    if (restored_ && cells && fluidization.due(step)) sample_fluidization();
    // After a restart this is the checkpoint's own step once more: the
    // writers' restored states are from before its frame (writer.hpp), and a
    // writer whose files already hold it skips it.
    write_frame(false);
    auto done = [&] {
      return (max_steps > 0 && step >= max_steps) || (end_time > 0 && time >= end_time - 0.5 * dt);
    };
    const auto total = static_cast<std::uint64_t>(planned_steps(*this));
    while (!done()) {
      advance(steps_to_next_event());
      bool stopping = stop_requested && stop_requested();
      if (ranks_) stopping = ranks_->any(stopping);  // a signal reaches the ranks at different steps
      if (stopping) status = "interrupted";  // the final frame below is this step's
      if (!writers.empty() && !stopping) {
        bool due = false;
        for (const auto& w : writers) due = due || step % w.interval == 0;
        if (due) write_frame(false);
      }
      if (average_from >= 0 && time >= average_from - 0.5 * dt && step % average_interval == 0) accumulate_means();
      if (stopping) break;
      if (step % 200 == 0) {
        progress(total ? static_cast<double>(step) / total : 0);
        static_assert(FluidizationRecord::interval_steps == 200, "sampled with the progress check");
        if (cells) sample_fluidization();
        if (settle_speed > 0) {
          if (!cells) compute_monitors();  // else just computed for the sample
          const Figure* rms = monitors.find("rms_speed");
          if (all_inserted() && rms && rms->value < settle_speed) { status = "settled"; break; }
        }
      }
    }
  } catch (const std::exception& e) {
    wall_seconds = seconds_since(t0);
    if (ranks_) ranks_->fail(e);  // the other ranks end at their next exchange
    finish_writers(e.what(), true);
    throw;
  }
  write_frame(true);
  finish_writers(status, false);
  if (ranks_) ranks_->gather_figures(*this);
  wall_seconds = seconds_since(t0);
  progress(1.0);
  return status;
}

// Steps until the run loop has work between steps: a frame, a sample of the
// means, the progress and settle check, the end of the run; at most
// kBatch, so that a stop request is seen within that many steps.
std::uint64_t Simulation::steps_to_next_event() const {
  constexpr std::uint64_t kBatch = 25, kCheck = 200;
  const auto to_multiple = [this](std::uint64_t m) { return m - step % m; };
  std::uint64_t k = std::min(kBatch, to_multiple(kCheck));
  for (const auto& w : writers) k = std::min(k, to_multiple(w.interval));
  if (average_from >= 0) k = std::min(k, to_multiple(average_interval));
  if (max_steps > 0) k = std::min(k, max_steps > step ? max_steps - step : 1);
  if (end_time > 0) {
    // done() at time >= end_time - dt/2; stop two steps short of it (time
    // sums dt step by step) and go on one step at a time
    const double left = (end_time - 0.5 * dt - time) / dt;
    k = std::min(k, left > 3 ? static_cast<std::uint64_t>(left) - 2 : 1);
  }
  return std::max<std::uint64_t>(k, 1);
}

bool Simulation::all_inserted() const {
  for (const auto& ins : insertions)
    if (!ins.done) return false;
  return true;
}

void Simulation::sample_fluidization() {
  compute_monitors();
  fluidization.sample(step, time, monitors, all_inserted());
}

void Simulation::accumulate_means() {
  compute_monitors();
  for (const auto& f : monitors.all()) {
    auto it = std::find_if(means.begin(), means.end(), [&](const Mean& m) { return m.name == f.name; });
    if (it == means.end()) it = means.insert(means.end(), Mean{f.name, f.unit, 0, 0});
    it->sum += f.value;
    ++it->samples;
  }
}

std::size_t Simulation::memory_bytes() const {
  return particles.bytes() + neighbours.bytes() + contact_phase_.bytes() + coupling_.bytes();
}

}  // namespace ovoid
