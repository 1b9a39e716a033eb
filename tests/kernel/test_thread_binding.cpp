// set_threads: each OpenMP thread on its own CPU of the process's set, unless
// the user placed the threads or there are too few CPUs.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <cstdlib>
#include <set>
#include <vector>

#include <omp.h>

#include "parallel/thread_binding.hpp"

namespace {

using ovoid::set_threads;

// The process's CPUs, read before any test binds the main thread.
int allowed_cpus() {
  static const int count = [] {
    cpu_set_t set;
    CPU_ZERO(&set);
    sched_getaffinity(0, sizeof set, &set);
    return CPU_COUNT(&set);
  }();
  return count;
}
const int kCpus = allowed_cpus();

// The user's own placement (the tests need the process to start without one).
bool user_placement() {
  return std::getenv("OMP_PROC_BIND") || std::getenv("OMP_PLACES") || std::getenv("GOMP_CPU_AFFINITY");
}

// The CPUs each thread of a region of `threads` threads may run on.
std::vector<cpu_set_t> masks_of_team(int threads) {
  std::vector<cpu_set_t> masks(static_cast<std::size_t>(threads));
  #pragma omp parallel num_threads(threads)
  pthread_getaffinity_np(pthread_self(), sizeof(cpu_set_t), &masks[static_cast<std::size_t>(omp_get_thread_num())]);
  return masks;
}

TEST(ThreadBinding, TwoThreadsEachOnOneDistinctCpu) {
  // Reference: the affinity masks the threads report afterwards: one CPU each, different.
  if (user_placement()) GTEST_SKIP() << "the environment places the threads";
  if (kCpus < 2) GTEST_SKIP() << "needs two CPUs";
  const ovoid::ThreadBinding b = set_threads(2);
  EXPECT_TRUE(b.bound) << b.summary;
  EXPECT_EQ(omp_get_max_threads(), 2);
  std::set<int> cpus;
  for (cpu_set_t& m : masks_of_team(2)) {
    EXPECT_EQ(CPU_COUNT(&m), 1);
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &m)) cpus.insert(c);
  }
  EXPECT_EQ(cpus.size(), 2u);
}

TEST(ThreadBinding, UserPlacementAndTooManyThreadsLeaveThreadsFree) {
  // Reference: the rule as documented; the summary names the reason.
  if (user_placement()) GTEST_SKIP() << "the environment places the threads";
  setenv("OMP_PLACES", "cores", 1);
  ovoid::ThreadBinding b = set_threads(2);
  EXPECT_FALSE(b.bound);
  EXPECT_NE(b.summary.find("OMP_PLACES"), std::string::npos) << b.summary;
  unsetenv("OMP_PLACES");
  b = set_threads(kCpus + 1);
  EXPECT_FALSE(b.bound);
  EXPECT_NE(b.summary.find("fewer CPUs than threads"), std::string::npos) << b.summary;
  b = set_threads(1);
  EXPECT_FALSE(b.bound);
  EXPECT_EQ(omp_get_max_threads(), 1);
}

// ovoid run's rule (threads_for_scene): one thread per kParticlesPerThread
// (100) particles the scene will hold, at least one, never more than asked;
// a reason whenever fewer are used than asked.
TEST(ThreadBinding, SmallScenesUseFewerThreadsAndSayWhy) {
  using ovoid::threads_for_scene;
  EXPECT_EQ(threads_for_scene(2, 300).used, 2);  // the quick fluidized bed
  EXPECT_TRUE(threads_for_scene(2, 300).why.empty());
  EXPECT_EQ(threads_for_scene(2, 200).used, 2);
  EXPECT_EQ(threads_for_scene(2, 199).used, 1);
  EXPECT_EQ(threads_for_scene(8, 450).used, 4);
  EXPECT_EQ(threads_for_scene(4, 0).used, 1);
  const auto small = threads_for_scene(4, 150);
  EXPECT_EQ(small.asked, 4);
  EXPECT_EQ(small.used, 1);
  EXPECT_NE(small.why.find("150 particles"), std::string::npos) << small.why;
  EXPECT_NE(small.why.find("100"), std::string::npos) << small.why;
  EXPECT_EQ(threads_for_scene(1, 1000000).used, 1);
}

}  // namespace
