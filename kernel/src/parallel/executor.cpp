#include "parallel/executor.hpp"

#include <algorithm>
#include <chrono>
#include <optional>

#include "ovoid/errors.hpp"
#include "parallel/thread_binding.hpp"

namespace ovoid {

// A barrier of the whole team, then the failure check: a failure in this
// stage, on any thread, is seen by all after the barrier, and one in a
// later stage by none.
void Team::sync() {
  const std::uint64_t ended = stages_++;
  if (barrier_) {
    if (size_ == barrier_->threads()) {
      barrier_->wait(thread_);
    } else {  // the runtime gave fewer threads than the barrier was made for
      #pragma omp barrier
    }
  }
  if (failure_->stage.load(std::memory_order_relaxed) <= ended) abandon();
}

// A team of its own (outside Executor::run) has no one to rethrow for it.
void Team::abandon() {
  if (failure_ == &own_failure_) std::rethrow_exception(failure_->error);
  throw TeamAbandoned{};
}

void Team::relabel_failure(const std::function<std::string(const std::string&)>& relabel) {
  if (thread_ == 0) {
    const std::lock_guard<std::mutex> lock(failure_->mutex);
    try {
      if (failure_->error) std::rethrow_exception(failure_->error);
    } catch (const RunError& e) {
      failure_->error = std::make_exception_ptr(RunError(relabel(e.what())));
    } catch (...) {
    }
  }
  abandon();
}

thread_local int Executor::narrowed_ = 0;

void Executor::run(const std::function<void(Team&)>& body) const { run_team(governor_.team_size(), body); }

bool Executor::repeat(std::uint64_t count, const std::function<bool(Team&)>& body) {
  if (governor_.ranges() != ranges_.count()) governor_.reset(ranges_.count(), fixed_team_);
  bool more = true;
  while (count > 0 && more) {
    const std::uint64_t chunk = std::min(count, governor_.chunk_steps());
    std::uint64_t ran = 0;
    const auto start = std::chrono::steady_clock::now();
    run_team(governor_.team_size(), [&](Team& team) {
      std::uint64_t k = 0;
      bool going = true;
      while (k < chunk && going) {
        going = body(team);
        ++k;
      }
      if (team.leader()) {
        ran = k;
        more = going;
      }
    });
    governor_.record(ran, std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    count -= ran;
  }
  return more;
}

void Executor::run_team(int size, const std::function<void(Team&)>& body) const {
  const int ranges = ranges_.count() > 0 ? ranges_.count() : 1;
  size = std::clamp(size, 1, ranges);
  Team::Failure failure;
  if (size == 1) {
    // One thread for every range: OpenMP's count is one meanwhile.
    struct Narrowed {
      int asked;
      explicit Narrowed(int ranges) : asked(ranges > 1 ? omp_get_max_threads() : 0) {
        if (asked == 0) return;
        narrowed_ = asked;
        omp_set_num_threads(1);
      }
      ~Narrowed() {
        if (asked == 0) return;
        omp_set_num_threads(asked);
        narrowed_ = 0;
      }
    } narrowed(ranges);
    const std::optional<LeaderUnbound> free_cpu = ranges > 1 ? std::make_optional<LeaderUnbound>() : std::nullopt;
    const SubnormalsFlushed flushed;
    Team team(ranges_, nullptr, &failure, 0, 1);
    try {
      body(team);
    } catch (const TeamAbandoned&) {
    }
  } else {
    SpinBarrier barrier(size);
    #pragma omp parallel num_threads(size)
    {
      const SubnormalsFlushed flushed;
      Team team(ranges_, &barrier, &failure, omp_get_thread_num(), omp_get_num_threads());
      try {
        body(team);
      } catch (const TeamAbandoned&) {
      }
    }
  }
  if (failure.error) std::rethrow_exception(failure.error);
}

}  // namespace ovoid
