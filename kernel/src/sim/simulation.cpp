#include "sim/simulation.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <sstream>

#include "ovoid/errors.hpp"
#include "sim/integrator.hpp"
#include "sim/range_loop.hpp"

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
  o << "\n";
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
        throw InputError("[insert." + ins.name + "]: the region holds only " + std::to_string(placed) + " of " +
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
        throw InputError("[insert." + ins.name + "]: the region is thinner than one particle (bounding "
                         "diameter " + std::to_string(2 * r) + " m)");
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

namespace {
double component_sum(Vec3 v) { return v.x + v.y + v.z; }
double component_sum(const Quat& q) { return q.w + q.x + q.y + q.z; }
// True when the sum of all components of a[i] and b[i] is finite for every
// i in [begin, end): inf - inf is NaN too, so one sum screens them all.
template <class A, class B>
bool sums_finite(const A* a, const B* b, std::size_t begin, std::size_t end) {
  unsigned bad = 0;  // an integer reduction: GCC does not vectorise one of bools
  #pragma omp simd reduction(| : bad)
  for (std::size_t i = begin; i < end; ++i) bad |= !std::isfinite(component_sum(a[i]) + component_sum(b[i]));
  return bad == 0;
}
// Every force, torque and gas quantity of the step ends in the kick's
// velocities, so screening those finds any non-finite state;
// check_finite_state then names where it began.
bool kicked_finite(const ParticleStore& p, std::size_t begin, std::size_t end) {
  return sums_finite(p.velocity.data(), p.angular_velocity.data(), begin, end);
}
// After the drift, before the neighbour and couple phases bin the positions.
bool drifted_finite(const ParticleStore& p, std::size_t begin, std::size_t end) {
  return sums_finite(p.position.data(), p.orientation.data(), begin, end);
}
}  // namespace

// One range of particles per thread, cut at equal shares of particles plus
// candidate pairs; recut after each neighbour-list build.
void Simulation::balance_ranges() {
  const std::size_t n = particles.size();
  const bool listed = contact && neighbours.first.size() == n + 1;
  ranges_.balance(n, listed ? neighbours.first.data() : nullptr,
                  listed && neighbours.active.size() == neighbours.pairs() ? neighbours.active.data() : nullptr,
                  omp_get_max_threads());
}

void Simulation::couple_and_solve() {
  FluidContext fctx{&particles, gas.density, gas.viscosity, gravity, time};
  timed(ph_couple_, [&] {
    try {
      coupling_.particles_to_cells(particles, *cells, *drag, gas, coupling_stats);
      if (porosity_history_stale_) fluid->reset_porosity_history(*cells);
      porosity_history_stale_ = false;
    } catch (const RunError& e) {
      throw RunError(fluid_failure_message(*this, "couple", e.what()));
    }
  });
  timed(ph_fluid_, [&] {
    try {
      fluid->advance(fctx, *cells, dt * coupling_interval);
    } catch (const RunError& e) {
      ++guards.fluid_failures;
      throw RunError(fluid_failure_message(*this, "fluid", e.what()));
    }
    coupling_.cells_to_particles(particles, *cells);
  });
  after_fluid_step(*this);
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
  ph_neighbour_ = add("neighbour", "kernel: linked cells + Verlet list (skin " + std::to_string(neighbours.skin) + " m)",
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
  particles.clear_forces();
  if (contact) {
    neighbours.update(particles, box, ranges_, true, false);
    after_list_build();
    contact_phase_.run(particles, neighbours, box, ranges_, dt, contact_stats);
    for_each_range(ranges_, [&](int, std::size_t begin, std::size_t end) {
      contact_phase_.add_spills(particles, begin, end);
      ContactPhase::add_contact_forces(particles, begin, end);
    });
  } else {
    balance_ranges();
  }
  if (has_fluid_phase_) {
    couple_and_solve();
    coupling_.apply_fluid_forces(particles);
  }
}

// The list build renumbered the particles (near in space, near in memory):
// the other per-particle state follows, and the thread ranges are recut.
void Simulation::after_list_build() {
  if (!neighbours.renumbered.empty()) {
    contact_phase_.renumber_particles(neighbours.renumbered);
    coupling_.renumber_particles(neighbours.renumbered);
  }
  balance_ranges();
}

void Simulation::advance() { advance(1); }

void Simulation::advance(std::uint64_t steps) {
  for (std::uint64_t k = 0; k < steps; ++k) step_once();
  complete_step();
}

// The last step's tail for the particles [first, last) of a range whose
// spills are added (ContactPhase::add_spills): its contact forces into the
// total force, its last half kick. False when the kicked state is not finite.
bool Simulation::finish_tail(std::size_t first, std::size_t last) {
  if (contact) ContactPhase::add_contact_forces(particles, first, last);
  const std::size_t owned = particles.owned();
  const std::size_t b = std::min(first, owned), e = std::min(last, owned);
  Integrator::kick(particles, b, e, 0.5 * dt, gravity);
  return kicked_finite(particles, b, e);
}

// The tail of the last step, when a reader needs the state whole.
void Simulation::complete_step() {
  if (!tail_deferred_) return;
  tail_deferred_ = false;
  std::atomic<bool> finite{true};
  timed(ph_integrate_, [&] {
    for_each_range(ranges_, [&](int, std::size_t begin, std::size_t end) {
      if (contact) contact_phase_.add_spills(particles, begin, end);
      if (!finish_tail(begin, end)) finite.store(false, std::memory_order_relaxed);
    });
  });
  if (!finite.load(std::memory_order_relaxed)) check_finite_state(*this);
}

void Simulation::step_once() {
  const double h = 0.5 * dt;
  if (!ranges_.fits(particles.size(), omp_get_max_threads())) {
    complete_step();  // its spills are the old cut's
    balance_ranges();
  }
  // The last step's tail (its contact forces into the total force, its last
  // half kick), this step's first half kick, the drift and clearing the
  // forces for this step's contacts, in one pass over each thread's
  // particles. The neighbour list's moved check runs in it too (one
  // parallel region fewer per step).
  std::atomic<bool> finite{true}, tail_finite{true}, moved{false};
  const std::size_t owned = particles.owned();
  const bool deferred = tail_deferred_;
  tail_deferred_ = false;
  timed(ph_integrate_, [&] {
    for_each_range(ranges_, [&](int, std::size_t begin, std::size_t end) {
      if (deferred && contact) contact_phase_.add_spills(particles, begin, end);
      // In blocks that stay in the core's first-level cache from the kicks
      // to the screen.
      constexpr std::size_t block = 128;
      bool range_finite = true, range_moved = false;
      for (std::size_t first = begin; first < end; first += block) {
        const std::size_t last = std::min(first + block, end);
        const std::size_t b = std::min(first, owned), e = std::min(last, owned);
        // A non-finite tail stops the range before the clearing below wipes
        // the forces that check_finite_state names it by.
        if (deferred && !finish_tail(first, last)) {
          tail_finite.store(false, std::memory_order_relaxed);
          break;
        }
        Integrator::kick(particles, b, e, h, gravity);
        Integrator::drift(particles, b, e, dt);
        particles.clear_forces(first, last);
        range_finite = drifted_finite(particles, b, e) && range_finite;
        if (contact && !range_moved) range_moved = neighbours.moved_beyond_half_skin(particles, first, last);
      }
      if (!range_finite) finite.store(false, std::memory_order_relaxed);
      if (range_moved) moved.store(true, std::memory_order_relaxed);
    });
  });
  if (!tail_finite.load(std::memory_order_relaxed)) check_finite_state(*this);  // the last step's; throws
  ++step;
  time += dt;
  if (!finite.load(std::memory_order_relaxed)) check_finite_state(*this);  // names it and throws
  const std::size_t before = particles.size();
  insert_due();
  if (particles.size() != before) particles.clear_forces();
  if (contact) {
    timed(ph_neighbour_, [&] {
      if (neighbours.update(particles, box, ranges_, particles.size() != before, moved.load(std::memory_order_relaxed)))
        after_list_build();
    });
    timed(ph_contact_, [&] { contact_phase_.run(particles, neighbours, box, ranges_, dt, contact_stats); });
  } else if (particles.size() != before) {
    balance_ranges();
  }
  if (has_fluid_phase_) {
    if (step % static_cast<std::uint64_t>(coupling_interval) == 0) couple_and_solve();
    timed(ph_fluid_forces_, [&] { coupling_.apply_fluid_forces(particles); });
  }
  // This step's tail waits for the next step's first pass, or for
  // complete_step().
  tail_deferred_ = true;
  check_overlap(*this);
}

Frame Simulation::frame(bool final) const {
  return Frame{step, time, &particles, cells ? &*cells : nullptr, &monitors, final, this};
}

void Simulation::write_frame(bool final) {
  if (writers.empty()) return;
  timed(ph_output_, [&] {
    compute_monitors();
    const Frame f = frame(final);
    for (auto& w : writers)
      if (w.writer && (final || step % w.interval == 0)) {
        keep_state_before_frame(w);
        w.writer->write(f);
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
    // After a restart this is the checkpoint's own step once more: the
    // writers' restored states are from before its frame (writer.hpp), and a
    // writer whose files already hold it skips it.
    write_frame(false);
    auto done = [&] {
      return (max_steps > 0 && step >= max_steps) || (end_time > 0 && time >= end_time - 0.5 * dt);
    };
    const std::uint64_t total = max_steps > 0 ? max_steps : static_cast<std::uint64_t>(std::ceil(end_time / dt));
    // Every reader of the state between steps (frames, means, the settle
    // check) goes through compute_monitors(), which completes the step.
    while (!done()) {
      step_once();
      const bool stopping = stop_requested && stop_requested();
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
        if (settle_speed > 0) {
          bool all_in = true;
          for (const auto& ins : insertions) all_in = all_in && ins.done;
          compute_monitors();
          const Figure* rms = monitors.find("rms_speed");
          if (all_in && rms && rms->value < settle_speed) { status = "settled"; break; }
        }
      }
    }
  } catch (const std::exception& e) {
    wall_seconds = seconds_since(t0);
    try {
      complete_step();  // as a step that failed after its last kick left it
    } catch (const std::exception&) {
      // non-finite already: the run's own error is the one to report
    }
    finish_writers(e.what(), true);
    throw;
  }
  write_frame(true);
  finish_writers(status, false);
  wall_seconds = seconds_since(t0);
  progress(1.0);
  return status;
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
