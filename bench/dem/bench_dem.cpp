// DEM throughput benchmark: builds a scene from a run file, runs it until it
// has settled (run.settle_speed), then times `steps` steps `repeats` times and
// prints particle-steps per second (median, min, max) and memory per particle.
//   bench_dem RUNFILE [steps=2000] [repeats=5] [threads=1] [section.key=value ...]
// The last arguments override run-file keys, as ovoid run --set does.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "sim/simulation.hpp"
#include "sim/thread_binding.hpp"

using namespace ovoid;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_dem RUNFILE [steps] [repeats] [threads] [section.key=value ...]\n");
    return 2;
  }
  const int steps = argc > 2 ? std::stoi(argv[2]) : 2000;
  const int repeats = argc > 3 ? std::stoi(argv[3]) : 5;
  const int threads = argc > 4 ? std::stoi(argv[4]) : 1;
  std::printf("%s\n", set_threads(threads).summary.c_str());
  try {
    PluginRegistry registry(PluginRegistry::search_path({}));
    const RawRunFile file = read_run_file(argv[1], std::vector<std::string>(argv + std::min(argc, 5), argv + argc));
    auto sim = Simulation::build(file, registry, RunOptions{});
    sim->initial_forces();
    const auto t0 = std::chrono::steady_clock::now();
    // settle: the run's own criterion
    while (sim->time < sim->end_time) {
      sim->advance(200);
      sim->compute_monitors();
      if (sim->monitors.find("rms_speed")->value < sim->settle_speed) break;
    }
    const double settle_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    sim->compute_monitors();
    std::printf("scene %s: %zu particles settled at t = %.3f s after %llu steps (%.1f s wall); "
                "%.2f contacts per particle, %zu neighbour pairs\n",
                argv[1], sim->particles.size(), sim->time, static_cast<unsigned long long>(sim->step), settle_wall,
                sim->monitors.find("coordination_number")->value, sim->neighbours.pairs());
    for (auto& ph : sim->phases) ph.seconds = 0;  // phase times below cover the timed steps only
    std::vector<double> rates;
    const std::uint64_t builds_before = sim->neighbours.builds;
    for (int r = 0; r < repeats; ++r) {
      const auto s0 = std::chrono::steady_clock::now();
      sim->advance(static_cast<std::uint64_t>(steps));  // as a run steps between frames
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
      rates.push_back(static_cast<double>(sim->particles.size()) * steps / wall);
    }
    std::sort(rates.begin(), rates.end());
    std::printf("threads %d: particle-steps/s median %.3g (min %.3g, max %.3g) over %d x %d steps; "
                "memory %.0f bytes/particle\n",
                threads, rates[rates.size() / 2], rates.front(), rates.back(), repeats, steps,
                static_cast<double>(sim->memory_bytes()) / sim->particles.size());
    for (const auto& p : sim->phases) std::printf("  phase %-12s %.3f s\n", p.name.c_str(), p.seconds);
    std::printf("  neighbour-list builds %llu in %d steps; measured recuts %llu in all; work shares",
                static_cast<unsigned long long>(sim->neighbours.builds - builds_before), repeats * steps,
                static_cast<unsigned long long>(sim->measured_recuts));
    for (const double share : sim->thread_ranges().work_shares()) std::printf(" %.3f", share);
    std::printf("\n");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dem: %s\n", e.what());
    return 1;
  }
  return 0;
}
