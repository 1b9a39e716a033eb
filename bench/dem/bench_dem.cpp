// DEM throughput benchmark: builds a scene from a run file, runs it until it
// has settled (run.settle_speed), then times `steps` steps `repeats` times and
// prints particle-steps per second (median, min, max) and memory per particle.
//   bench_dem RUNFILE [steps=2000] [repeats=5] [threads=1|scaling] [section.key=value ...]
// The last arguments override run-file keys, as ovoid run --set does.
//
// threads = scaling: each of `repeats` rounds times one block on one thread
// pinned to each CPU of the process in turn, then one block on all of them,
// on the same settled bed. The ratios are taken within a round, so a host
// whose speed drifts over minutes (a shared cloud host) compares like with
// like.
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include <omp.h>

#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "sim/simulation.hpp"
#include "sim/thread_binding.hpp"

using namespace ovoid;

namespace {

std::vector<int> process_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  std::vector<int> cpus;
  if (sched_getaffinity(0, sizeof set, &set) == 0)
    for (int c = 0; c < CPU_SETSIZE; ++c)
      if (CPU_ISSET(c, &set)) cpus.push_back(c);
  return cpus;
}

void pin_this_thread(int cpu) {
  cpu_set_t one;
  CPU_ZERO(&one);
  CPU_SET(cpu, &one);
  pthread_setaffinity_np(pthread_self(), sizeof one, &one);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// particle-steps per second of `steps` steps, run as a run steps between frames
double timed_block(Simulation& sim, int steps) {
  const auto s0 = std::chrono::steady_clock::now();
  sim.advance(static_cast<std::uint64_t>(steps));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
  return static_cast<double>(sim.particles.size()) * steps / wall;
}

void settle(Simulation& sim, const char* runfile) {
  sim.initial_forces();
  const auto t0 = std::chrono::steady_clock::now();
  while (sim.time < sim.end_time) {  // the run's own criterion
    sim.advance(200);
    sim.compute_monitors();
    if (sim.monitors.find("rms_speed")->value < sim.settle_speed) break;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sim.compute_monitors();
  std::printf("scene %s: %zu particles settled at t = %.3f s after %llu steps (%.1f s wall); "
              "%.2f contacts per particle, %zu neighbour pairs\n",
              runfile, sim.particles.size(), sim.time, static_cast<unsigned long long>(sim.step), wall,
              sim.monitors.find("coordination_number")->value, sim.neighbours.pairs());
  for (auto& ph : sim.phases) ph.seconds = 0;  // phase times printed cover the timed steps only
}

void print_footer(const Simulation& sim, std::uint64_t builds_before, long timed_steps) {
  for (const auto& p : sim.phases) std::printf("  phase %-12s %.3f s\n", p.name.c_str(), p.seconds);
  std::printf("  neighbour-list builds %llu in %ld steps; measured recuts %llu in all; work shares",
              static_cast<unsigned long long>(sim.neighbours.builds - builds_before), timed_steps,
              static_cast<unsigned long long>(sim.measured_recuts));
  for (const double share : sim.thread_ranges().work_shares()) std::printf(" %.3f", share);
  std::printf("\n");
}

void fixed_threads(Simulation& sim, int steps, int repeats, int threads) {
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) rates.push_back(timed_block(sim, steps));
  std::sort(rates.begin(), rates.end());
  std::printf("threads %d: particle-steps/s median %.3g (min %.3g, max %.3g) over %d x %d steps; "
              "memory %.0f bytes/particle\n",
              threads, median(rates), rates.front(), rates.back(), repeats, steps,
              static_cast<double>(sim.memory_bytes()) / sim.particles.size());
}

void scaling_rounds(Simulation& sim, int steps, int repeats, const std::vector<int>& cpus) {
  const int all = static_cast<int>(cpus.size());
  std::vector<std::vector<double>> one(cpus.size());
  std::vector<double> many, vs_fastest, vs_mean;
  for (int r = 0; r < repeats; ++r) {
    std::printf("round %d: one thread", r + 1);
    double fastest = 0, sum = 0;
    for (std::size_t c = 0; c < cpus.size(); ++c) {
      omp_set_num_threads(1);
      pin_this_thread(cpus[c]);
      const double rate = timed_block(sim, steps);
      one[c].push_back(rate);
      fastest = std::max(fastest, rate);
      sum += rate;
      std::printf(" cpu%d %.3g", cpus[c], rate);
    }
    set_threads(all);  // pins the team again, the calling thread to the first CPU
    const double rate = timed_block(sim, steps);
    many.push_back(rate);
    vs_fastest.push_back(rate / fastest);
    vs_mean.push_back(rate * all / sum);
    std::printf("; %d threads %.3g: %.2fx the fastest CPU, %.2fx their mean\n", all, rate, vs_fastest.back(),
                vs_mean.back());
  }
  std::printf("medians of %d rounds of %d steps a block:", repeats, steps);
  for (std::size_t c = 0; c < cpus.size(); ++c) std::printf(" one thread on cpu%d %.3g,", cpus[c], median(one[c]));
  std::printf(" %d threads %.3g; %d threads against the fastest CPU of the round %.2fx, against their mean %.2fx; "
              "memory %.0f bytes/particle\n",
              all, median(many), all, median(vs_fastest), median(vs_mean),
              static_cast<double>(sim.memory_bytes()) / sim.particles.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_dem RUNFILE [steps] [repeats] [threads|scaling] [section.key=value ...]\n");
    return 2;
  }
  const std::vector<int> cpus = process_cpus();  // before set_threads pins this thread
  const int steps = argc > 2 ? std::stoi(argv[2]) : 2000;
  const int repeats = argc > 3 ? std::stoi(argv[3]) : 5;
  const bool scaling = argc > 4 && std::string(argv[4]) == "scaling";
  if (scaling && cpus.size() < 2) {
    std::fprintf(stderr, "bench_dem: scaling needs at least 2 CPUs, the process may use %zu\n", cpus.size());
    return 2;
  }
  const int threads = scaling ? static_cast<int>(cpus.size()) : argc > 4 ? std::stoi(argv[4]) : 1;
  std::printf("%s\n", set_threads(threads).summary.c_str());
  try {
    PluginRegistry registry(PluginRegistry::search_path({}));
    const RawRunFile file = read_run_file(argv[1], std::vector<std::string>(argv + std::min(argc, 5), argv + argc));
    auto sim = Simulation::build(file, registry, RunOptions{});
    settle(*sim, argv[1]);
    const std::uint64_t builds_before = sim->neighbours.builds;
    if (scaling)
      scaling_rounds(*sim, steps, repeats, cpus);
    else
      fixed_threads(*sim, steps, repeats, threads);
    const long blocks = scaling ? static_cast<long>(cpus.size() + 1) : 1;
    print_footer(*sim, builds_before, blocks * repeats * steps);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dem: %s\n", e.what());
    return 1;
  }
  return 0;
}
