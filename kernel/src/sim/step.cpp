// The step, defined once (Simulation::step_on), as the stages every thread
// of a team runs (parallel/executor.hpp): the first pass over the particles
// (the first half kick, the drift), the step's books (clock, guards,
// outflow, insertions), the neighbour list when due, the contacts, the gas
// when it couples, and the last pass (the forces into the second half
// kick). advance(n) runs n steps in regions of the executor; one thread
// runs the same stages without one.
#include <algorithm>
#include <cmath>

#include "ovoid/errors.hpp"
#include "sim/guards.hpp"
#include "parallel/ranks/rank_domain.hpp"
#include "sim/integrator.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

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

void Simulation::advance() { advance(1); }

// `steps` steps, in regions of as many steps as the executor's governor
// measures at a time (parallel/team_governor.hpp). A step whose contacts
// overlapped beyond the limit ends them (settle_books then throws for it).
void Simulation::advance(std::uint64_t steps) {
  if (steps == 0) return;
  if (!executor_.ranges().fits(state_.particles.size(), Executor::threads())) balance_ranges();
  try {
    executor_.repeat(steps, [&](Team& team) { return step_on(team); });
  } catch (...) {
    books_pending_ = false;  // the step that failed did not finish
    throw;
  }
  settle_books();
}

// This step's first half kick, the drift and clearing the forces for its
// contacts, for the particles [begin, end) of one range, in one pass. The
// neighbour list's moved check runs in it too.
void Simulation::first_pass(std::size_t begin, std::size_t end, StepFlags& flags) {
  const double h = 0.5 * state_.dt;
  const std::size_t owned = state_.particles.owned();
  // In blocks that stay in the core's first-level cache from the kicks to
  // the screen.
  constexpr std::size_t block = 128;
  bool range_finite = true, range_moved = false;
  for (std::size_t first = begin; first < end; first += block) {
    const std::size_t last = std::min(first + block, end);
    const std::size_t b = std::min(first, owned), e = std::min(last, owned);
    Integrator::kick(state_.particles, b, e, h, scene_.gravity);
    Integrator::drift(state_.particles, b, e, state_.dt);
    state_.particles.clear_forces(first, last);
    range_finite = drifted_finite(state_.particles, b, e) && range_finite;
    if (plugins_.contact && !range_moved) range_moved = state_.neighbours.moved_beyond_half_skin(state_.particles, first, last);
  }
  if (!range_finite) flags.finite.store(false, std::memory_order_relaxed);
  if (range_moved) flags.moved.store(true, std::memory_order_relaxed);
}

// The step's tail for the particles [begin, end) of one range: the spills'
// j sides and the contact forces into the total force, then the second half
// kick (the drag implicit in it). False when the kicked state is not finite.
bool Simulation::last_pass(std::size_t begin, std::size_t end) {
  if (plugins_.contact) {
    contact_phase_.add_spills(state_.particles, begin, end);
    ContactPhase::add_contact_forces(state_.particles, begin, end);
  }
  const std::size_t owned = state_.particles.owned();
  const std::size_t b = std::min(begin, owned), e = std::min(end, owned);
  Integrator::kick(state_.particles, b, e, 0.5 * state_.dt, scene_.gravity);
  return kicked_finite(state_.particles, b, e);
}

// The tail as a stage of the team; a non-finite kick is named (and throws)
// before the step ends.
void Simulation::finish_step(Team& team, StepFlags& flags) {
  team.each_range([&](int, std::size_t begin, std::size_t end) {
    if (!last_pass(begin, end)) flags.tail_finite.store(false, std::memory_order_relaxed);
  });
  lap(team, ph_integrate_);
  if (!flags.tail_finite.load(std::memory_order_relaxed)) team.once([&] { check_finite_state(state_, scene_, record_); });
}

// The phase clock of a region: the leader adds the time since its last lap
// to a phase (waits at the stage's end included: the phase's wall time).
void Simulation::lap(const Team& team, std::size_t phase) {
  if (!team.leader()) return;
  const auto now = std::chrono::steady_clock::now();
  record_.phases[phase].seconds += std::chrono::duration<double>(now - lap_mark_).count();
  lap_mark_ = now;
}

// One step on every thread of the team; false when its contacts overlapped
// beyond the limit (the region then ends, and settle_books throws).
bool Simulation::step_on(Team& team) {
  if (team.leader()) lap_mark_ = std::chrono::steady_clock::now();
  // Two sets of flags, by the step's parity: the books clear the next
  // step's while every thread may still read this one's.
  // Every decision between stages is read from values no stage writes
  // until every thread has read them: the clock moves in the books.
  StepFlags& flags = step_flags_[state_.step % 2];
  const bool couples_now = has_fluid_phase_ && (state_.step + 1) % static_cast<std::uint64_t>(scene_.coupling_interval) == 0;
  team.each_range([&](int, std::size_t begin, std::size_t end) { first_pass(begin, end, flags); });
  lap(team, ph_integrate_);
  if (ranks_)  // several ranks: the ghosts' drift; moved on any rank
    team.once([&] {
      bool any_moved = flags.moved.load(std::memory_order_relaxed);
      ranks_->after_drift(*this, any_moved);
      flags.moved.store(any_moved, std::memory_order_relaxed);
    });
  const bool moved = flags.moved.load(std::memory_order_relaxed);
  team.once([&] { step_books(flags, moved, couples_now); });
  if (ranks_) team.once([&] { ranks_->after_books(*this, list_due_); });  // a build on any rank: migrants, ghosts
  if (plugins_.contact) {
    if (list_due_) {
      state_.neighbours.build(state_.particles, state_.box, team);
      team.once([&] {
        after_list_build();
        prepare_contacts();
      });
    }
    lap(team, ph_neighbour_);
    if (contact_phase_.needs_prepare())
      team.each_range([&](int, std::size_t begin, std::size_t end) {
        contact_phase_.prepare_range(state_.particles, begin, end, state_.dt);
      });
    team.each_range([&](int r, std::size_t begin, std::size_t end) {
      contact_phase_.sweep_range(state_.particles, state_.neighbours, state_.box, r, begin, end, state_.dt);
      if (has_fluid_phase_ && !couples_now) coupling_.apply_fluid_forces(state_.particles, begin, end);
      if (contact_phase_.overlap_ratio(r) > scene_.overlap_stop_ratio) overlapped_.store(true, std::memory_order_relaxed);
    });
    lap(team, ph_contact_);
    if (overlapped_.load(std::memory_order_relaxed)) {
      finish_step(team, flags);
      return false;
    }
  }
  if (has_fluid_phase_ && (couples_now || !plugins_.contact)) {
    if (couples_now) couple_on(team);
    team.each_range([&](int, std::size_t begin, std::size_t end) {
      coupling_.apply_fluid_forces(state_.particles, begin, end);
    });
    lap(team, ph_fluid_forces_);
  }
  finish_step(team, flags);
  return true;
}

// The serial part of a step after its first pass: the last step's books,
// the guards, the clock, escaped particles, insertions, and whether the
// list is due (list_due_, read by every thread after this stage).
void Simulation::step_books(StepFlags& flags, bool moved, bool couples_now) {
  settle_books();
  step_flags_[(state_.step + 1) % 2].clear();
  ++state_.step;
  state_.time += state_.dt;
  if (!flags.finite.load(std::memory_order_relaxed)) check_finite_state(state_, scene_, record_);  // names it and throws
  // An escape is looked for where it matters: before a list build (a
  // particle that leaves moves far) and before the gas sees the particles.
  const bool removed = (moved || couples_now) && remove_escaped();
  const std::size_t before = state_.particles.size();
  insert_due();
  const bool changed = removed || state_.particles.size() != before;
  if (state_.particles.size() != before) state_.particles.clear_forces();
  list_due_ = plugins_.contact && state_.neighbours.due(state_.particles, executor_.ranges(), changed, moved);
  if (!plugins_.contact && changed) balance_ranges();
  if (plugins_.contact && !list_due_) prepare_contacts();
  books_pending_ = true;
}

// The contact phase's tables for this step's store, list and cut, and the
// model's begin_step.
void Simulation::prepare_contacts() {
  contact_phase_.begin_step(state_.particles, state_.dt);
  contact_phase_.prepare_steps(state_.particles, state_.neighbours, state_.box, executor_.ranges());
}

// The end of the last step, kept for the next step's books (no stage of its
// own) or the end of the region: its contact figures and the overlap guard.
void Simulation::settle_books() {
  if (!books_pending_) return;
  books_pending_ = false;
  if (plugins_.contact) {
    contact_phase_.end_step(record_.contact_stats);
    record_.wall_loads = contact_phase_.wall_loads();
  }
  overlapped_.store(false, std::memory_order_relaxed);
  check_overlap(state_, scene_, record_);
}

// The couple phase (porosity, drag sums), the fluid step and the gas back
// at the particles, in stages of the team.
void Simulation::couple_on(Team& team) {
  try {
    coupling_.particles_to_cells(state_.particles, *state_.cells, *plugins_.drag, scene_.gas, record_.coupling_stats, team);
    team.once([&] {
      record_.drag.add(coupling_.drag_tally());
      if (porosity_history_stale_) plugins_.fluid->reset_porosity_history(*state_.cells);
      porosity_history_stale_ = false;
    });
  } catch (const TeamAbandoned&) {
    team.relabel_failure([&](const std::string& message) { return fluid_failure_message(state_, scene_, "couple", message); });
  }
  lap(team, ph_couple_);
  team.once([&] {
    FluidContext fctx{&state_.particles, scene_.gas.density, scene_.gas.viscosity, scene_.gravity, state_.time};
    try {
      plugins_.fluid->advance(fctx, *state_.cells, state_.dt * scene_.coupling_interval);
    } catch (const RunError& e) {
      ++record_.guards.fluid_failures;
      throw RunError(fluid_failure_message(state_, scene_, "fluid", e.what()));
    }
  });
  coupling_.cells_to_particles(state_.particles, *state_.cells, team);
  team.once([&] { after_fluid_step(state_, scene_, *plugins_.fluid, record_); });
  lap(team, ph_fluid_);
}

}  // namespace ovoid
