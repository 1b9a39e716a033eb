// The kernel's OpenMP threads, each kept on one CPU. A thread sweeps the same
// range of particles every step (ParticleRanges), so its particles stay in its
// core's cache, unless the scheduler moves it to another core, which then
// reloads the range from memory (docs/performance.md).
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace ovoid {

struct ThreadBinding {
  int threads = 1;       // OpenMP threads from now on
  bool bound = false;    // each pinned to one CPU of the process's set
  std::string summary;   // what was done and why, for the run's log
};

// The threads a scene can gain from. Every thread count pays a fixed cost a
// step (the barriers between the stages, the serial work between regions)
// that only enough particles per thread outweigh: below
// kParticlesPerThread per thread a scene runs on fewer threads than asked
// (at least one). The scene of 300 ellipsoids with gas
// (sims/quick/fluidize-plastic.ini) still gains on two threads, a few dozen
// particles do not. `particles`: the most the scene will hold (those
// already placed plus the insertions to come).
struct ThreadChoice {
  int asked = 1, used = 1;
  std::string why;  // empty when used == asked
};
constexpr std::size_t kParticlesPerThread = 100;
ThreadChoice threads_for_scene(int asked, std::size_t particles);

// omp_set_num_threads(threads), then pins thread t to the t-th CPU the
// process may run on (sched_getaffinity: taskset and cgroup limits are
// kept). Leaves the threads free when the user chose a placement
// (OMP_PROC_BIND, OMP_PLACES or GOMP_CPU_AFFINITY set), with one thread, or
// when there are fewer CPUs than threads.
ThreadBinding set_threads(int threads);

// Thread counts a run accepts: 1 to kThreadsPerCpu per CPU the process may
// run on. More only slow a run down, and far more end in libgomp's own abort
// when it cannot create them (no summary). Returns "" when `threads` is
// accepted, else what is accepted and why, for the `--threads` message.
constexpr int kThreadsPerCpu = 4;
int max_threads();
std::string thread_count_problem(int threads);

// The CPUs the process may run on, as they were at the first call (once a
// thread is bound, its own mask is a single CPU).
const std::vector<int>& process_cpus();

// Binds the calling thread to one CPU; false when the system refuses.
bool pin_this_thread(int cpu);

// While it lives, the thread that made it (the one that calls set_threads)
// may run on any CPU of the process, and on its own CPU again afterwards:
// for a region on one thread alone, which is there because another process
// busies a CPU — perhaps its own. Nothing when set_threads did not bind.
class LeaderUnbound {
 public:
  LeaderUnbound();
  ~LeaderUnbound();
  LeaderUnbound(const LeaderUnbound&) = delete;
  LeaderUnbound& operator=(const LeaderUnbound&) = delete;

 private:
  int cpu_;  // -1: not bound
};

}  // namespace ovoid
