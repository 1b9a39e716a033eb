// The kernel's barrier between the stages of a parallel region: the plain
// steps' loop (Simulation::run_plain_steps, three or four a step) and
// for_each_range (sim/range_loop.hpp, through team_barrier).
//
// Why not `#pragma omp barrier`: libgomp's barrier wakes the waiting threads
// through a futex system call every time, even when none sleeps. On the
// virtual machine this code is measured on that costs 1.4-1.6 us a barrier,
// with one thread or two, against 0.15-0.22 us for the barrier below with
// two threads on distant cores (bench_dem ... scaling prints both): 4-6 us
// of a sphere bed's ~120 us step.
//
// A dissemination barrier: in round r, thread t raises the flag of thread
// (t + 2^r) mod n and waits for its own, so after ceil(log2 n) rounds every
// thread has heard from every other, through one cache line per round; each
// flag has a line of its own. A flag holds the count of barriers its
// thread has passed (it only grows, so it never needs a reset). The waits
// spin, then yield the CPU; with more threads than CPUs they yield almost at
// once (a spinning thread would hold the CPU the one it waits for needs).
#pragma once
#include <atomic>
#include <cstdint>
#include <thread>
#include <vector>

#include "sim/thread_binding.hpp"

namespace ovoid {

class SpinBarrier {
 public:
  explicit SpinBarrier(int threads)
      : threads_(threads < 1 ? 1 : threads),
        spins_before_yield_(static_cast<std::size_t>(threads_) <= process_cpus().size() ? 4096 : 16) {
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
      const int partner = (thread + (1 << r)) % threads_;
      flag(partner, r).store(epoch, std::memory_order_release);
      std::atomic<std::uint64_t>& mine = flag(thread, r);
      // >=: a partner already one barrier further has raised it once more
      for (int spins = 0; mine.load(std::memory_order_acquire) < epoch; ++spins) {
        if (spins < spins_before_yield_) relax();
        else std::this_thread::yield();
      }
    }
  }

 private:
  struct alignas(64) Flag {
    std::atomic<std::uint64_t> value{0};
  };
  struct alignas(64) Passed {
    std::uint64_t count = 0;  // barriers this thread has entered
  };
  std::atomic<std::uint64_t>& flag(int thread, int round) {
    return flags_[static_cast<std::size_t>(thread) * static_cast<std::size_t>(rounds_) + static_cast<std::size_t>(round)].value;
  }
  static void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#elif defined(__aarch64__)
    __asm__ volatile("yield");
#endif
  }
  int threads_ = 1;
  int spins_before_yield_;  // tens of us (a stage of a step) with a CPU per thread
  int rounds_ = 0;
  std::vector<Flag> flags_;
  std::vector<Passed> passed_;
};

}  // namespace ovoid
