// The step loop's barrier (sim/spin_barrier.hpp). Reference: the definition
// of a barrier: after a thread's k-th wait it sees every value any thread
// wrote before its own k-th wait, and no thread leaves its k-th wait before
// all have entered it. Checked for 1, 2, 3 and 5 threads (5: more threads
// than this machine's CPUs, so the waits must give the CPU away), over many
// rounds in which each thread writes its slot, waits, reads all slots,
// waits again. A barrier that let a thread through early fails at once: with
// two or more threads the next write overtakes the reads.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <vector>

#include "sim/spin_barrier.hpp"

using namespace ovoid;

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
