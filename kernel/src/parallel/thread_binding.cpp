#include "parallel/thread_binding.hpp"

#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cstdlib>
#include <string>
#include <vector>

#include <omp.h>

namespace ovoid {

namespace {
int leader_cpu = -1;  // the CPU set_threads bound its calling thread to; -1: none
const char* user_placement() {
  for (const char* name : {"OMP_PROC_BIND", "OMP_PLACES", "GOMP_CPU_AFFINITY"})
    if (std::getenv(name)) return name;
  return nullptr;
}
}  // namespace

const std::vector<int>& process_cpus() {
  static const std::vector<int> cpus = [] {
    cpu_set_t set;
    CPU_ZERO(&set);
    std::vector<int> found;
    if (sched_getaffinity(0, sizeof set, &set) != 0) return found;
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set)) found.push_back(c);
    return found;
  }();
  return cpus;
}

int max_threads() {
  const std::size_t cpus = std::max<std::size_t>(process_cpus().size(), 1);
  return static_cast<int>(kThreadsPerCpu * cpus);
}

std::string thread_count_problem(int threads) {
  if (threads >= 1 && threads <= max_threads()) return "";
  const std::size_t cpus = std::max<std::size_t>(process_cpus().size(), 1);
  return std::to_string(threads) + " threads: accepted are 1 to " + std::to_string(max_threads()) + " (" +
         std::to_string(kThreadsPerCpu) + " per CPU this process may use, of which there " +
         (cpus == 1 ? "is 1" : "are " + std::to_string(cpus)) + ")";
}

bool pin_this_thread(int cpu) {
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  return pthread_setaffinity_np(pthread_self(), sizeof one, &one) == 0;
}

ThreadChoice threads_for_scene(int asked, std::size_t particles) {
  ThreadChoice c;
  c.asked = c.used = asked < 1 ? 1 : asked;
  const std::size_t useful = std::max<std::size_t>(1, particles / kParticlesPerThread);
  if (static_cast<std::size_t>(c.used) <= useful) return c;
  c.used = static_cast<int>(useful);
  c.why = "the scene holds at most " + std::to_string(particles) + " particles, and a thread gains only with " +
          std::to_string(kParticlesPerThread) + " or more of its own";
  return c;
}

LeaderUnbound::LeaderUnbound() : cpu_(leader_cpu) {
  if (cpu_ < 0) return;
  cpu_set_t all;
  CPU_ZERO(&all);
  for (const int c : process_cpus()) CPU_SET(c, &all);
  pthread_setaffinity_np(pthread_self(), sizeof all, &all);
}

LeaderUnbound::~LeaderUnbound() {
  if (cpu_ >= 0) pin_this_thread(cpu_);
}

ThreadBinding set_threads(int threads) {
  ThreadBinding b;
  leader_cpu = -1;
  b.threads = threads;
  omp_set_num_threads(threads);
  if (threads < 2) {
    b.summary = "1 thread";
    return b;
  }
  if (const char* name = user_placement()) {
    b.summary = std::to_string(threads) + " threads placed by " + name;
    return b;
  }
  const std::vector<int>& cpus = process_cpus();
  if (cpus.size() < static_cast<std::size_t>(threads)) {
    b.summary = std::to_string(threads) + " threads on " + std::to_string(cpus.size()) +
                " CPUs: not bound (fewer CPUs than threads)";
    return b;
  }
  int failed = 0;
  // libgomp keeps this team's threads for the later regions of the same size.
  #pragma omp parallel num_threads(threads) reduction(+ : failed)
  failed += !pin_this_thread(cpus[static_cast<std::size_t>(omp_get_thread_num())]);
  b.bound = failed == 0;
  if (b.bound) leader_cpu = cpus[0];  // the calling thread is thread 0 of the team
  std::string list;
  for (int t = 0; t < threads; ++t) list += (t ? "," : "") + std::to_string(cpus[static_cast<std::size_t>(t)]);
  b.summary = std::to_string(threads) + " threads" +
              (b.bound ? " bound to CPUs " + list
                       : ": binding to CPUs " + list + " failed for " + std::to_string(failed) + " of them");
  return b;
}

}  // namespace ovoid
