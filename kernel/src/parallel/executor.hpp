// The kernel's one parallel executor. Physics code states its work over
// ranges of particles (or equal shares of any count); the executor decides
// which thread runs which range, and owns the threads' region, the barriers
// between stages and the ranges themselves.
//
// A region is written once, as ordinary code that every thread of the team
// runs (single program, many threads), calling the Team for its stages:
//   team.each_range(work)   work(range, begin, end) for every range; then all wait
//   team.each_share(n, w)   w(share, from, to) over [0, n) cut evenly; then all wait
//   team.once(work)         work on one thread; then all wait
// Every decision between stages must be taken from values that every
// thread reads after the same stage and that no later stage writes before
// every thread has read them (a thread may start the next stage while
// another still reads), so all threads take the same path. A stage
// that throws on any thread ends the region on all of them at the stage's
// end; Executor::run then rethrows the stage's exception.
//
// Ranks will plug in here: a rank is a team of its own over its own
// particles; the halo exchange with other ranks is one more stage
// (ARCHITECTURE.md, "How ranks will fit").
#pragma once
#include <omp.h>

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <string>

#include "parallel/float_mode.hpp"
#include "parallel/spin_barrier.hpp"
#include "parallel/particle_ranges.hpp"
#include "parallel/team_governor.hpp"

namespace ovoid {

// Thrown on every thread of a team when a stage failed on one of them, so
// that all leave the region at the same point.
struct TeamAbandoned {};

class Team {
 public:
  template <class Work>
  void each_range(Work&& work) {
    guarded([&] {
      for (int r = thread_; r < ranges_->count(); r += size_) work(r, ranges_->begin(r), ranges_->end(r));
    });
    sync();
  }
  template <class Work>
  void each_share(std::size_t n, Work&& work) {
    guarded([&] {
      const auto share = static_cast<std::size_t>(thread_), shares = static_cast<std::size_t>(size_);
      work(thread_, n * share / shares, n * (share + 1) / shares);
    });
    sync();
  }
  template <class Work>
  void once(Work&& work) {
    if (thread_ == 0) guarded(work);
    sync();
  }
  // Stages run on `ranges` (they are the executor's unless a caller gave
  // its own; a once stage may recut them, with as many ranges).
  const ParticleRanges& ranges() const { return *ranges_; }
  // The threads of the team (shares of each_share), and this one's place.
  int size() const { return size_; }
  bool leader() const { return thread_ == 0; }
  // After TeamAbandoned: the failed stage's RunError message is replaced by
  // relabel(message) (on the leader; the others only rethrow). For a caller
  // that puts what it was doing in front of a plugin's message.
  [[noreturn]] void relabel_failure(const std::function<std::string(const std::string&)>& relabel);

  // One thread alone over `ranges`, outside any region.
  explicit Team(const ParticleRanges& ranges) : Team(ranges, nullptr, nullptr, 0, 1) {}
  Team(const Team&) = delete;
  Team& operator=(const Team&) = delete;

 private:
  friend class Executor;
  // The first exception of the region, and the count of stages every
  // thread has ended when it was thrown: the threads leave at the end of
  // that stage. (A flag alone would not do: a thread late out of one
  // barrier could see a failure of the next stage and leave one barrier
  // early.)
  struct Failure {
    std::atomic<std::uint64_t> stage{UINT64_MAX};
    std::mutex mutex;
    std::exception_ptr error;
  };
  Team(const ParticleRanges& ranges, SpinBarrier* barrier, Failure* failure, int thread, int size)
      : ranges_(&ranges), barrier_(barrier), failure_(failure ? failure : &own_failure_), thread_(thread), size_(size) {}
  template <class Work>
  void guarded(Work&& work) {
    try {
      work();
    } catch (...) {
      const std::lock_guard<std::mutex> lock(failure_->mutex);
      if (!failure_->error) failure_->error = std::current_exception();
      if (stages_ < failure_->stage.load(std::memory_order_relaxed))
        failure_->stage.store(stages_, std::memory_order_relaxed);
    }
  }
  void sync();
  [[noreturn]] void abandon();
  const ParticleRanges* ranges_;
  SpinBarrier* barrier_;  // null: one thread
  Failure own_failure_;
  Failure* failure_;
  int thread_, size_;
  std::uint64_t stages_ = 0;  // stages this thread has ended
};

class Executor {
 public:
  // The threads asked for, one range each (OpenMP's count; set_threads
  // sets it). Inside a region of fewer threads (TeamGovernor) still the
  // count asked: the ranges are cut for it.
  static int threads() { return narrowed_ > 0 ? narrowed_ : omp_get_max_threads(); }
  ParticleRanges& ranges() { return ranges_; }
  const ParticleRanges& ranges() const { return ranges_; }
  // body(team) on every thread of one region (one thread: no region), with
  // subnormal numbers flushed (parallel/float_mode.hpp). Call it from
  // outside any region; rethrows what a stage threw. The team has one
  // thread per range, or one thread for all (the governor's choice).
  void run(const std::function<void(Team&)>& body) const;
  // body(team) `count` times, in regions whose team size the governor
  // chooses chunk by chunk (parallel/team_governor.hpp); false from body
  // (the same on every thread) ends it early, and repeat returns false.
  bool repeat(std::uint64_t count, const std::function<bool(Team&)>& body);
  // 0: the governor chooses; n > 0: every region has n threads (tests).
  void fix_team_size(int threads) {
    fixed_team_ = threads;
    governor_.reset(ranges_.count(), fixed_team_);
  }
  const TeamGovernor& governor() const { return governor_; }
  // One region of range stages, each over every range.
  template <class... Stages>
  void each_range(Stages&&... stages) const {
    run([&](Team& team) { (team.each_range(stages), ...); });
  }

 private:
  void run_team(int size, const std::function<void(Team&)>& body) const;
  ParticleRanges ranges_;
  TeamGovernor governor_;
  int fixed_team_ = 0;
  // The count asked while a region of one thread runs all ranges (its
  // OpenMP count is then one, so that a plugin's own loops stay on it).
  static thread_local int narrowed_;
};

}  // namespace ovoid
