// The parallel executor (parallel/executor.hpp): each stage runs every
// range exactly once, a once stage on one thread, and a stage that throws
// ends the region on every thread at that stage's end, with the exception
// rethrown by Executor::run. References: counts by hand.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <vector>

#include "parallel/executor.hpp"

using namespace ovoid;

namespace {
void busy_wait(std::chrono::microseconds d) {
  const auto until = std::chrono::steady_clock::now() + d;
  while (std::chrono::steady_clock::now() < until) {
  }
}
}  // namespace

TEST(Executor, EveryRangeOnceAndOnceStagesOnOneThread) {
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Executor executor;
    executor.ranges().balance(1000, nullptr, nullptr, threads);
    std::vector<int> visits(1000, 0);
    std::atomic<int> onces{0}, shares{0};
    executor.run([&](Team& team) {
      for (int stage = 0; stage < 3; ++stage) {
        team.each_range([&](int, std::size_t begin, std::size_t end) {
          for (std::size_t i = begin; i < end; ++i) ++visits[i];
        });
        team.once([&] { ++onces; });
        team.each_share(10, [&](int, std::size_t from, std::size_t to) { shares += static_cast<int>(to - from); });
      }
    });
    for (int v : visits) ASSERT_EQ(v, 3) << threads << " threads";
    EXPECT_EQ(onces.load(), 3) << threads << " threads";
    EXPECT_EQ(shares.load(), 30) << threads << " threads";
  }
  omp_set_num_threads(1);
}

// The leader fails right after a stage at whose end the other thread slept
// (it waited 200 us, past the barrier's spin): the other thread wakes late
// and must still pass the failed stage's barrier before it leaves. Leaving
// at the earlier barrier would leave the leader waiting for ever (the
// test's timeout). No stage after the failed one runs.
TEST(Executor, AFailureEndsTheRegionAtItsStageOnEveryThread) {
  omp_set_num_threads(2);
  Executor executor;
  executor.ranges().balance(100, nullptr, nullptr, 2);
  for (int round = 0; round < 300; ++round) {
    std::atomic<int> after{0};
    try {
      executor.run([&](Team& team) {
        team.each_range([&](int r, std::size_t, std::size_t) {
          if (r == 0) busy_wait(std::chrono::microseconds(200));
        });
        team.once([] { throw std::runtime_error("stage failed"); });
        team.each_range([&](int, std::size_t, std::size_t) { ++after; });
      });
      ADD_FAILURE() << "no exception in round " << round;
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "stage failed");
    }
    ASSERT_EQ(after.load(), 0) << "round " << round;
  }
  omp_set_num_threads(1);
}

// A failure on the other thread, in a range stage, reaches the caller too.
TEST(Executor, AFailureOnAnyThreadIsRethrown) {
  omp_set_num_threads(2);
  Executor executor;
  executor.ranges().balance(100, nullptr, nullptr, 2);
  EXPECT_THROW(executor.each_range([](int r, std::size_t, std::size_t) {
                 if (r == 1) throw std::invalid_argument("range 1");
               }),
               std::invalid_argument);
  omp_set_num_threads(1);
}
