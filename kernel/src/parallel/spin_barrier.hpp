// The kernel's barrier between the stages of a parallel region (Team,
// parallel/executor.hpp): four or five a step.
//
// Why not `#pragma omp barrier`: libgomp's barrier wakes the waiting threads
// through a futex system call every time, even when none sleeps, which on a
// virtual machine costs several times this barrier's handful of cache-line
// transfers (bench_dem ... scaling prints both).
//
// A dissemination barrier: in round r, thread t raises the flag of thread
// (t + 2^r) mod n and waits for its own, so after ceil(log2 n) rounds every
// thread has heard from every other, through one cache line per round; each
// flag has a line of its own. A flag holds the count of barriers its
// thread has passed (it only grows, so it never needs a reset).
//
// A wait spins for a bounded time (kSpinTime, or a few pauses with more
// threads than CPUs), then sleeps until the partner raises the flag: on a
// shared machine a waiting thread gives its CPU back rather than burn it,
// and a thread that sleeps while it waits is the one the OS schedules first
// when it wakes, so a core shared with another busy process still gets
// through its share of a step. Raising a flag costs a system call only when
// its owner sleeps.
#pragma once
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <vector>

#include "parallel/thread_binding.hpp"

namespace ovoid {

class SpinBarrier {
 public:
  // Long enough for the imbalance between two threads' shares of a stage
  // when each has a CPU of its own; short against an OS time slice.
  static constexpr std::chrono::microseconds kSpinTime{50};

  explicit SpinBarrier(int threads)
      : threads_(threads < 1 ? 1 : threads),
        oversubscribed_(static_cast<std::size_t>(threads_) > process_cpus().size()) {
    while ((1 << rounds_) < threads_) ++rounds_;
    flags_ = std::vector<Flag>(static_cast<std::size_t>(threads_) * static_cast<std::size_t>(rounds_ > 0 ? rounds_ : 1));
    passed_ = std::vector<Passed>(static_cast<std::size_t>(threads_));
  }
  int threads() const { return threads_; }
  SpinBarrier(const SpinBarrier&) = delete;
  SpinBarrier& operator=(const SpinBarrier&) = delete;

  // Every thread 0 .. threads - 1 of the region calls it, each the same
  // number of times. What a thread wrote before its call is seen by every
  // thread after theirs (release and acquire through the flags).
  void wait(int thread) {
    const std::uint64_t epoch = ++passed_[static_cast<std::size_t>(thread)].count;
    for (int r = 0; r < rounds_; ++r) {
      raise(flag(partner(thread, r), r), epoch);
      await(flag(thread, r), epoch);
    }
  }

 private:
  struct alignas(64) Flag {
    std::atomic<std::uint64_t> value{0};
    std::atomic<int> sleeping{0};  // the owner is (about to be) asleep on `wake`
    std::mutex mutex;
    std::condition_variable wake;
  };
  struct alignas(64) Passed {
    std::uint64_t count = 0;  // barriers this thread has entered
  };
  int partner(int thread, int round) const { return (thread + (1 << round)) % threads_; }
  Flag& flag(int thread, int round) {
    return flags_[static_cast<std::size_t>(thread) * static_cast<std::size_t>(rounds_) + static_cast<std::size_t>(round)];
  }
  // The store and the load of `sleeping` are sequentially consistent, as are
  // the owner's increment and its load of the value in await(): one of the
  // two sees the other, so a sleeping owner is always woken.
  static void raise(Flag& f, std::uint64_t epoch) {
    f.value.store(epoch, std::memory_order_seq_cst);
    if (f.sleeping.load(std::memory_order_seq_cst) > 0) {
      const std::lock_guard<std::mutex> lock(f.mutex);
      f.wake.notify_one();
    }
  }
  // >=: a partner already one barrier further has raised it once more
  void await(Flag& f, std::uint64_t epoch) const {
    if (f.value.load(std::memory_order_acquire) >= epoch) return;
    const int quick = oversubscribed_ ? 16 : 1 << 30;
    const auto until = std::chrono::steady_clock::now() + kSpinTime;
    for (int spins = 1; spins < quick; ++spins) {
      relax();
      if (f.value.load(std::memory_order_acquire) >= epoch) return;
      if (spins % 64 == 0 && std::chrono::steady_clock::now() > until) break;
    }
    std::unique_lock<std::mutex> lock(f.mutex);
    f.sleeping.fetch_add(1, std::memory_order_seq_cst);
    while (f.value.load(std::memory_order_seq_cst) < epoch) f.wake.wait(lock);
    f.sleeping.fetch_sub(1, std::memory_order_relaxed);
  }
  static void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    __asm__ volatile("yield");
#endif
  }
  int threads_ = 1;
  bool oversubscribed_;  // more threads than CPUs: a spinning thread would hold the CPU the one it waits for needs
  int rounds_ = 0;
  std::vector<Flag> flags_;
  std::vector<Passed> passed_;
};

}  // namespace ovoid
