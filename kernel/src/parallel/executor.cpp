#include "parallel/executor.hpp"

#include "ovoid/errors.hpp"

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

void Executor::run(const std::function<void(Team&)>& body) const {
  const int count = ranges_.count() > 0 ? ranges_.count() : 1;
  Team::Failure failure;
  if (count == 1) {
    const SubnormalsFlushed flushed;
    Team team(ranges_, nullptr, &failure, 0, 1);
    try {
      body(team);
    } catch (const TeamAbandoned&) {
    }
  } else {
    SpinBarrier barrier(count);
    #pragma omp parallel num_threads(count)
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
