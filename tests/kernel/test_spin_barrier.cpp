// The step loop's barrier (parallel/spin_barrier.hpp). Reference: the definition
// of a barrier: after a thread's k-th wait it sees every value any thread
// wrote before its own k-th wait, and no thread leaves its k-th wait before
// all have entered it. Checked for 1, 2, 3 and 5 threads (5: more threads
// than this machine's CPUs, so the waits must give the CPU away), over many
// rounds in which each thread writes its slot, waits, reads all slots,
// waits again. A barrier that let a thread through early fails at once: with
// two or more threads the next write overtakes the reads. And a long wait
// sleeps instead of spinning.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <fstream>
#include <thread>
#include <vector>

#include "parallel/spin_barrier.hpp"

using namespace ovoid;

namespace {
// Seconds the calling thread has run plus waited runnable on a run queue;
// -1 without scheduler statistics.
double runnable_seconds() {
  std::ifstream in("/proc/thread-self/schedstat");
  double run_ns = 0, wait_ns = 0;
  if (!(in >> run_ns >> wait_ns)) return -1;
  return 1e-9 * (run_ns + wait_ns);
}
}  // namespace

TEST(SpinBarrier, EveryThreadSeesEveryWriteBeforeTheBarrier) {
  for (const int threads : {1, 2, 3, 5}) {
    constexpr int kRounds = 3000;
    SpinBarrier barrier(threads);
    std::vector<long> slot(static_cast<std::size_t>(threads), -1);  // plain memory: ordered by the barrier only
    std::atomic<long> wrong{0};
    std::atomic<int> team{0};
    #pragma omp parallel num_threads(threads)
    {
      const int t = omp_get_thread_num();
      if (t == 0) team = omp_get_num_threads();
      if (omp_get_num_threads() == threads) {
        for (long round = 0; round < kRounds; ++round) {
          slot[static_cast<std::size_t>(t)] = round;
          barrier.wait(t);
          for (int u = 0; u < threads; ++u)
            if (slot[static_cast<std::size_t>(u)] != round) wrong.fetch_add(1, std::memory_order_relaxed);
          barrier.wait(t);
        }
      }
    }
    ASSERT_EQ(team.load(), threads) << "OpenMP gave fewer threads than asked for";
    EXPECT_EQ(wrong.load(), 0) << threads << " threads: a value written before the barrier was not seen after it";
  }
}

// A thread that waits long at the barrier sleeps rather than spin or yield:
// while its partner is away 300 ms before arriving, the waiting thread is
// neither on a CPU nor waiting for one (/proc/thread-self/schedstat: time run
// plus time runnable on a run queue) for more than a tenth of that. A
// spinning or yielding wait stays runnable the whole 300 ms, however loaded
// the machine. Reference: the partner's 300 ms away.
TEST(SpinBarrier, AWaitingThreadGivesItsCpuBack) {
  SpinBarrier barrier(2);
  double waiter_runnable_s = -1;
  std::atomic<int> team{0};
  #pragma omp parallel num_threads(2)
  {
    const int t = omp_get_thread_num();
    if (t == 0) team = omp_get_num_threads();
    if (omp_get_num_threads() == 2) {
      if (t == 0) {
        std::this_thread::sleep_for(std::chrono::milliseconds(300));
        barrier.wait(t);
      } else {
        const double before = runnable_seconds();
        barrier.wait(t);
        waiter_runnable_s = runnable_seconds() - before;
      }
    }
  }
  ASSERT_EQ(team.load(), 2) << "OpenMP gave fewer threads than asked for";
  if (waiter_runnable_s < 0) GTEST_SKIP() << "no /proc/thread-self/schedstat";
  EXPECT_LT(waiter_runnable_s, 0.03) << "the waiting thread held or queued for a CPU while it waited";
}
