// A step of the simulation: the first pass over the particles (the last
// step's tail, this step's first half kick, the drift), then the neighbour
// list, the contacts and the gas. step_once runs one step with a parallel
// region per phase; run_plain_steps runs the steps that need nothing serial
// between their phases in one region for many steps.
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <chrono>
#include <exception>

#include "sim/float_mode.hpp"
#include "sim/guards.hpp"
#include "sim/integrator.hpp"
#include "sim/range_loop.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

namespace {
using Clock = std::chrono::steady_clock;
// Plain steps timed per thread between two recuts (thread_balance = measured):
// a few tens of milliseconds, long against the clock's reading, short
// against a run.
constexpr std::uint64_t kBalanceWindow = 200;
double seconds_between(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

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

void Simulation::advance(std::uint64_t steps) {
  advance_deferred(steps);
  complete_step();
}

void Simulation::advance_deferred(std::uint64_t steps) {
  while (steps > 0) {
    // A window of measured steps ends a region, so advance(n) can recut too.
    const std::uint64_t plain =
        balance_by_time ? std::min(steps, kBalanceWindow - std::min(busy_steps_, kBalanceWindow - 1)) : steps;
    const std::uint64_t ahead = plain_steps_allowed() ? plain_steps_ahead(plain) : 0;
    const std::uint64_t done = ahead > 0 ? run_plain_steps(ahead) : 0;
    if (done > 0 && balance_by_time) rebalance_by_time();
    if (done > 0) {
      steps -= done;
    } else {
      step_once();
      --steps;
    }
  }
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

// The last step's tail (its contact forces into the total force, its last
// half kick), this step's first half kick, the drift and clearing the forces
// for this step's contacts, for the particles [begin, end) of one range, in
// one pass. The neighbour list's moved check runs in it too.
void Simulation::first_pass(std::size_t begin, std::size_t end, bool deferred, StepFlags& flags) {
  const double h = 0.5 * dt;
  const std::size_t owned = particles.owned();
  if (deferred && contact) contact_phase_.add_spills(particles, begin, end);
  // In blocks that stay in the core's first-level cache from the kicks to
  // the screen.
  constexpr std::size_t block = 128;
  bool range_finite = true, range_moved = false;
  for (std::size_t first = begin; first < end; first += block) {
    const std::size_t last = std::min(first + block, end);
    const std::size_t b = std::min(first, owned), e = std::min(last, owned);
    // A non-finite tail stops the range before the clearing below wipes the
    // forces that check_finite_state names it by.
    if (deferred && !finish_tail(first, last)) {
      flags.tail_finite.store(false, std::memory_order_relaxed);
      break;
    }
    Integrator::kick(particles, b, e, h, gravity);
    Integrator::drift(particles, b, e, dt);
    particles.clear_forces(first, last);
    range_finite = drifted_finite(particles, b, e) && range_finite;
    if (contact && !range_moved) range_moved = neighbours.moved_beyond_half_skin(particles, first, last);
  }
  if (!range_finite) flags.finite.store(false, std::memory_order_relaxed);
  if (range_moved) flags.moved.store(true, std::memory_order_relaxed);
}

void Simulation::step_once() {
  if (!ranges_.fits(particles.size(), omp_get_max_threads())) {
    complete_step();  // its spills are the old cut's
    balance_ranges();
  }
  StepFlags flags;
  const bool deferred = tail_deferred_;
  tail_deferred_ = false;
  timed(ph_integrate_, [&] {
    for_each_range(ranges_, [&](int, std::size_t begin, std::size_t end) { first_pass(begin, end, deferred, flags); });
  });
  rest_of_step(flags);
}

// All of a step after its first pass.
void Simulation::rest_of_step(const StepFlags& flags) {
  if (!flags.tail_finite.load(std::memory_order_relaxed)) check_finite_state(*this);  // the last step's; throws
  ++step;
  time += dt;
  if (!flags.finite.load(std::memory_order_relaxed)) check_finite_state(*this);  // names it and throws
  // An escape is looked for where it matters: before a list build (a
  // particle that leaves moves far) and before the gas sees the particles.
  const bool couples_now = has_fluid_phase_ && step % static_cast<std::uint64_t>(coupling_interval) == 0;
  const bool removed = (flags.moved.load(std::memory_order_relaxed) || couples_now) && remove_escaped();
  const std::size_t before = particles.size();
  insert_due();
  if (particles.size() != before) particles.clear_forces();
  if (contact) {
    timed(ph_neighbour_, [&] {
      if (neighbours.update(particles, box, ranges_, removed || particles.size() != before,
                            flags.moved.load(std::memory_order_relaxed)))
        after_list_build();
    });
    timed(ph_contact_, [&] { contact_phase_.run(particles, neighbours, box, ranges_, dt, contact_stats); });
  } else if (removed || particles.size() != before) {
    balance_ranges();
  }
  if (has_fluid_phase_) {
    if (couples_now) couple_and_solve();
    timed(ph_fluid_forces_, [&] {
      for_each_range(ranges_, [&](int, std::size_t begin, std::size_t end) {
        coupling_.apply_fluid_forces(particles, begin, end);
      });
    });
  }
  // This step's tail waits for the next step's first pass, or for
  // complete_step().
  tail_deferred_ = true;
  check_overlap(*this);
}

// Steps with contacts and the thread ranges current: between their phases
// there is nothing serial unless the list must be rebuilt (the first pass
// tells), an insertion is due or the gas is coupled (plain_steps_ahead).
bool Simulation::plain_steps_allowed() const {
  return contact && ranges_.fits(particles.size(), omp_get_max_threads());
}

// How many of the next `steps` steps come before the first that couples the
// gas or inserts particles: those need serial work between their phases
// (step_once). The clock advances here as the steps will advance it, so the
// step an insertion falls on is the same.
std::uint64_t Simulation::plain_steps_ahead(std::uint64_t steps) const {
  const auto interval = static_cast<std::uint64_t>(coupling_interval);
  double t = time;
  for (std::uint64_t k = 0; k < steps; ++k) {
    t += dt;
    if (has_fluid_phase_ && (step + k + 1) % interval == 0) return k;
    for (const auto& ins : insertions)
      if (!ins.done && !(t + 0.5 * dt < ins.time)) return k;
  }
  return steps;
}

// Up to `steps` plain steps in one parallel region: each a first pass, a
// barrier, the model's begin_step (one thread), a barrier, the contact sweep
// (after the ellipsoids' shape matrices and a barrier), a barrier. On two
// cores the start and end of a region cost more than a barrier, and the
// thread between two regions waits for the serial work between them. The
// arithmetic is step_once's, operation for operation. A step whose first
// pass finds a particle beyond half the skin, or a value not finite, ends
// the region and goes on serially (rest_of_step). Returns the steps done.
std::uint64_t Simulation::run_plain_steps(std::uint64_t steps) {
  if (steps == 0) return 0;
  contact_phase_.prepare_steps(particles, neighbours, box, ranges_);
  StepFlags flags;
  std::atomic<bool> model_failed{false}, overlapped{false};
  std::exception_ptr error;
  const bool deferred_at_start = tail_deferred_;
  tail_deferred_ = false;
  const bool prepare = contact_phase_.needs_prepare();
  const int count = ranges_.count();
  std::uint64_t done = 0;         // by the thread that keeps the books (0)
  bool first_pass_only = false;   // the last step stopped after its first pass
  double first_pass_seconds = 0, contact_seconds = 0;
  double worst = 0;               // largest overlap ratio of the steps
  bool measured = false;          // each thread timed its own range (thread_balance = measured)
  const auto stopped = [&flags] {
    return !flags.finite.load(std::memory_order_relaxed) || !flags.tail_finite.load(std::memory_order_relaxed) ||
           flags.moved.load(std::memory_order_relaxed);
  };
  SpinBarrier barrier(count);
  #pragma omp parallel num_threads(count) reduction(max : worst)
  {
    const SubnormalsFlushed flushed;
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    const bool books = t == 0;
    // The thread's time in its work, not at the barriers, of the whole steps.
    const bool measure = balance_by_time && nt == count && busy_seconds_.size() == static_cast<std::size_t>(count);
    double busy = 0, step_busy = 0;
    const auto work = [&](auto&& run) {
      if (!measure) return run();
      const auto a = Clock::now();
      run();
      step_busy += seconds_between(a, Clock::now());
    };
    for (std::uint64_t s = 0; s < steps; ++s) {
      const auto t0 = Clock::now();
      step_busy = 0;
      work([&] {
        for (int r = t; r < count; r += nt) first_pass(ranges_.begin(r), ranges_.end(r), s > 0 || deferred_at_start, flags);
      });
      team_barrier(barrier, nt, t);
      // Every thread reads the same flags: none is written again before the
      // next step's first pass, which no thread starts before all are here.
      if (stopped()) {
        if (books) first_pass_only = true;
        break;
      }
      const auto t1 = Clock::now();
      if (books) {
        ++step;
        time += dt;
        try {
          contact_phase_.begin_step(particles, dt);
        } catch (...) {
          error = std::current_exception();
          model_failed.store(true, std::memory_order_relaxed);
        }
      }
      team_barrier(barrier, nt, t);
      if (model_failed.load(std::memory_order_relaxed)) break;
      if (prepare) {
        work([&] {
          for (int r = t; r < count; r += nt) contact_phase_.prepare_range(particles, ranges_.begin(r), ranges_.end(r), dt);
        });
        team_barrier(barrier, nt, t);
      }
      work([&] {
        for (int r = t; r < count; r += nt) {
          contact_phase_.sweep_range(particles, neighbours, box, r, ranges_.begin(r), ranges_.end(r), dt);
          if (has_fluid_phase_) coupling_.apply_fluid_forces(particles, ranges_.begin(r), ranges_.end(r));
          const double ratio = contact_phase_.overlap_ratio(r);
          worst = std::max(worst, ratio);
          if (ratio > overlap_stop_ratio) overlapped.store(true, std::memory_order_relaxed);
        }
      });
      busy += step_busy;
      team_barrier(barrier, nt, t);
      if (books) {
        ++done;
        const auto t2 = Clock::now();
        first_pass_seconds += seconds_between(t0, t1);
        contact_seconds += seconds_between(t1, t2);
      }
      if (overlapped.load(std::memory_order_relaxed)) break;
    }
    if (measure) busy_seconds_[static_cast<std::size_t>(t)] += busy;
    if (books) measured = measure;
  }
  if (measured) {
    busy_steps_ += done;
    for (int r = 0; r < count; ++r)
      busy_work_[static_cast<std::size_t>(r)] += static_cast<double>(ranges_.work()[static_cast<std::size_t>(r)] * done);
  }
  phases[ph_integrate_].seconds += first_pass_seconds;
  phases[ph_contact_].seconds += contact_seconds;
  guards.worst_overlap_ratio = std::max(guards.worst_overlap_ratio, worst);
  if (error) std::rethrow_exception(error);  // as from step_once: the step's sweep has not run
  plain_steps += done;
  if (done > 0) contact_phase_.end_step(contact_stats);
  if (first_pass_only) {  // its first pass ran the last step's tail
    rest_of_step(flags);
    return done + 1;
  }
  tail_deferred_ = true;
  check_overlap(*this);  // throws when the last step overlapped too far
  return done;
}

// thread_balance = measured: after a window of plain steps, the ranges are
// recut so that each thread's share of the work is in proportion to the
// speed it showed, when that promises a step at least 1 % shorter. This
// evens out cores of unequal speed (a shared or throttled host, big and
// little cores) and the cost model's errors; the cut then depends on
// timings, so runs do not repeat bit for bit.
void Simulation::rebalance_by_time() {
  if (busy_steps_ < kBalanceWindow) return;
  auto speeds = speeds_for_even_time(ranges_.work(), busy_work_, busy_seconds_, 0.01);
  std::fill(busy_seconds_.begin(), busy_seconds_.end(), 0.0);
  std::fill(busy_work_.begin(), busy_work_.end(), 0.0);
  busy_steps_ = 0;
  if (!speeds) return;
  set_thread_speeds(std::move(*speeds));
  ++measured_recuts;
}

void Simulation::set_thread_speeds(std::vector<double> speeds) {
  complete_step();  // the deferred tail's spills are keyed by the old cut
  ranges_.set_speeds(std::move(speeds));
  balance_ranges();
}

}  // namespace ovoid
