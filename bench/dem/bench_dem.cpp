// DEM throughput benchmark: builds a scene from a run file, runs it until it
// has settled (run.settle_speed), then times `steps` steps `repeats` times and
// prints particle-steps per second (median, min, max) and memory per particle.
//   bench_dem RUNFILE [steps=2000] [repeats=5] [threads=1|scaling] [section.key=value ...]
// The last arguments override run-file keys, as ovoid run --set does.
//
// threads = scaling: rounds on the same settled bed, each timing one block on
// one thread pinned to each CPU of the process in turn, one block of as many
// independent beds side by side (one thread each, one per CPU: what the host
// gives that many busy cores), then one block on all the CPUs, after timing
// a cache line's round trip between the first two CPUs and a barrier of all
// the threads (libgomp's and the step loop's). The ratios
// are taken within a round, so a host whose speed drifts over minutes (a
// shared cloud host) compares like with like.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <cstdio>
#include <exception>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <omp.h>

#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "sim/simulation.hpp"
#include "parallel/spin_barrier.hpp"
#include "parallel/thread_binding.hpp"

using namespace ovoid;

namespace {

// A positive whole number, or 0 when `text` is not one.
int positive(const char* text) {
  char* end = nullptr;
  const long v = std::strtol(text, &end, 10);
  return end != text && *end == '\0' && v > 0 && v <= 1000000000L ? static_cast<int>(v) : 0;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The time a cache line takes to go from `a` to `b` and back (ns), as two
// threads pinned there hand a counter to each other: what each line of state
// that one core writes and the other reads costs. A shared host may place
// the two vCPUs on near or far cores, and this changes by minutes.
double core_round_trip_ns(int a, int b) {
  constexpr long kTrips = 20000;  // timed, after as many to warm up
  alignas(64) std::atomic<long> turn{0};
  std::thread other([&] {
    pin_this_thread(b);
    for (long k = 0; k < 2 * kTrips; ++k) {
      while (turn.load(std::memory_order_acquire) != 2 * k + 1) {
      }
      turn.store(2 * k + 2, std::memory_order_release);
    }
  });
  pin_this_thread(a);
  auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < 2 * kTrips; ++k) {
    if (k == kTrips) t0 = std::chrono::steady_clock::now();
    turn.store(2 * k + 1, std::memory_order_release);
    while (turn.load(std::memory_order_acquire) != 2 * k + 2) {
    }
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  other.join();
  return 1e9 * wall / kTrips;
}

// What one barrier of a team of `threads` costs (ns): libgomp's `omp
// barrier` and the step loop's SpinBarrier, each over the same count of
// meetings, the team pinned as set_threads left it.
struct BarrierCost {
  double omp_ns = 0, spin_ns = 0;
};
BarrierCost barrier_cost(int threads) {
  constexpr int kMeetings = 20000;
  BarrierCost cost;
  SpinBarrier spin(threads);
  #pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num();
    for (int k = 0; k < kMeetings / 10; ++k) spin.wait(t);  // warm up
    #pragma omp barrier
    const auto t0 = std::chrono::steady_clock::now();
    for (int k = 0; k < kMeetings; ++k) {
      #pragma omp barrier
    }
    const auto t1 = std::chrono::steady_clock::now();
    for (int k = 0; k < kMeetings; ++k) spin.wait(t);
    const auto t2 = std::chrono::steady_clock::now();
    if (t == 0) {
      cost.omp_ns = 1e9 * std::chrono::duration<double>(t1 - t0).count() / kMeetings;
      cost.spin_ns = 1e9 * std::chrono::duration<double>(t2 - t1).count() / kMeetings;
    }
  }
  return cost;
}

// particle-steps per second of `steps` steps, run as a run steps between frames
double timed_block(Simulation& sim, int steps) {
  const auto s0 = std::chrono::steady_clock::now();
  sim.advance(static_cast<std::uint64_t>(steps));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
  return static_cast<double>(sim.state().particles.size()) * steps / wall;
}

void settle(Simulation& sim, const char* runfile) {
  sim.initial_forces();
  const auto t0 = std::chrono::steady_clock::now();
  while (sim.state().time < sim.scene().end_time) {  // the run's own criterion
    sim.advance(200);
    sim.compute_monitors();
    if (sim.record().monitors.find("rms_speed")->value < sim.scene().settle_speed) break;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  sim.compute_monitors();
  std::printf("scene %s: %zu particles settled at t = %.3f s after %llu steps (%.1f s wall); "
              "%.2f contacts per particle, %zu neighbour pairs\n",
              runfile, sim.state().particles.size(), sim.state().time,
              static_cast<unsigned long long>(sim.state().step), wall,
              sim.record().monitors.find("coordination_number")->value, sim.state().neighbours.pairs());
  sim.reset_phase_times();  // phase times printed cover the timed steps only
}

void print_footer(const Simulation& sim, std::uint64_t builds_before, long timed_steps) {
  for (const auto& p : sim.record().phases) std::printf("  phase %-12s %.3f s\n", p.name.c_str(), p.seconds);
  std::printf("  neighbour-list builds %llu in %ld steps; work shares",
              static_cast<unsigned long long>(sim.state().neighbours.builds - builds_before), timed_steps);
  for (const double share : sim.particle_ranges().work_shares()) std::printf(" %.3f", share);
  std::printf("\n");
}

void fixed_threads(Simulation& sim, int steps, int repeats, int threads) {
  std::vector<double> rates;
  for (int r = 0; r < repeats; ++r) rates.push_back(timed_block(sim, steps));
  const auto [slowest, fastest] = std::minmax_element(rates.begin(), rates.end());
  std::printf("threads %d: particle-steps/s median %.3g (min %.3g, max %.3g) over %d x %d steps; "
              "memory %.0f bytes/particle\n",
              threads, median(rates), *slowest, *fastest, repeats, steps,
              static_cast<double>(sim.memory_bytes()) / sim.state().particles.size());
}

// One thread on each CPU, each stepping its own bed at once: what the host
// gives that many busy cores, with nothing shared between them but the host.
double side_by_side(const std::vector<Simulation*>& beds, const std::vector<int>& cpus, int steps) {
  std::vector<double> rates(cpus.size(), 0.0);
  std::vector<std::exception_ptr> errors(cpus.size());
  std::vector<std::thread> runners;
  for (std::size_t c = 0; c < cpus.size(); ++c)
    runners.emplace_back([&, c] {
      try {
        pin_this_thread(cpus[c]);
        omp_set_num_threads(1);  // this thread's own setting
        rates[c] = timed_block(*beds[c], steps);
      } catch (...) {
        errors[c] = std::current_exception();
      }
    });
  for (auto& r : runners) r.join();
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  double sum = 0;
  for (const double r : rates) sum += r;
  return sum;
}

void scaling_rounds(Simulation& sim, const std::vector<Simulation*>& beds, int steps, int repeats,
                    const std::vector<int>& cpus) {
  const int all = static_cast<int>(cpus.size());
  std::vector<std::vector<double>> one(cpus.size());
  std::vector<double> many, vs_fastest, vs_mean, host_share, vs_beds, trip, omp_barrier, spin_barrier;
  for (int r = 0; r < repeats; ++r) {
    trip.push_back(core_round_trip_ns(cpus[0], cpus[1]));
    std::printf("round %d: cpu%d-cpu%d round trip %.0f ns; one thread", r + 1, cpus[0], cpus[1], trip.back());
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
    const double beds_rate = side_by_side(beds, cpus, steps);
    set_threads(all);  // pins the team again, the calling thread to the first CPU
    const BarrierCost barrier = barrier_cost(all);
    omp_barrier.push_back(barrier.omp_ns);
    spin_barrier.push_back(barrier.spin_ns);
    const double rate = timed_block(sim, steps);
    many.push_back(rate);
    vs_fastest.push_back(rate / fastest);
    vs_mean.push_back(rate * all / sum);
    host_share.push_back(beds_rate / sum);
    vs_beds.push_back(rate / beds_rate);
    std::printf("; %d threads %.3g: %.2fx the fastest CPU, %.2fx their mean; %d beds side by side %.3g in all "
                "(%.2f of the one-thread runs), %d threads on one bed %.2f of that; a barrier: omp %.0f ns, "
                "spin %.0f ns\n",
                all, rate, vs_fastest.back(), vs_mean.back(), all, beds_rate, host_share.back(), all, vs_beds.back(),
                barrier.omp_ns, barrier.spin_ns);
  }
  std::printf("medians of %d rounds of %d steps a block:", repeats, steps);
  for (std::size_t c = 0; c < cpus.size(); ++c) std::printf(" one thread on cpu%d %.3g,", cpus[c], median(one[c]));
  std::printf(" %d threads %.3g; %d threads against the fastest CPU of the round %.2fx, against their mean %.2fx; "
              "%d beds side by side %.2f of the one-thread runs, %d threads on one bed %.2f of the beds side by side; "
              "cpu%d-cpu%d round trip %.0f ns; a barrier of %d threads: omp %.0f ns, spin %.0f ns; "
              "memory %.0f bytes/particle\n",
              all, median(many), all, median(vs_fastest), median(vs_mean), all, median(host_share), all,
              median(vs_beds), cpus[0], cpus[1], median(trip), all, median(omp_barrier), median(spin_barrier),
              static_cast<double>(sim.memory_bytes()) / sim.state().particles.size());
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_dem RUNFILE [steps] [repeats] [threads|scaling] [section.key=value ...]\n");
    return 2;
  }
  const std::vector<int>& cpus = process_cpus();  // before set_threads pins this thread
  const int steps = argc > 2 ? positive(argv[2]) : 2000;
  const int repeats = argc > 3 ? positive(argv[3]) : 5;
  const bool scaling = argc > 4 && std::string(argv[4]) == "scaling";
  const int asked = argc > 4 && !scaling ? positive(argv[4]) : 1;
  if (steps == 0 || repeats == 0 || asked == 0) {
    std::fprintf(stderr, "bench_dem: steps, repeats and threads must be positive whole numbers (threads may be "
                         "'scaling'); got %s %s %s\n", argc > 2 ? argv[2] : "-", argc > 3 ? argv[3] : "-",
                 argc > 4 ? argv[4] : "-");
    return 2;
  }
  if (scaling && cpus.size() < 2) {
    std::fprintf(stderr, "bench_dem: scaling needs at least 2 CPUs, the process may use %zu\n", cpus.size());
    return 2;
  }
  const int threads = scaling ? static_cast<int>(cpus.size()) : asked;
  std::printf("%s\n", set_threads(threads).summary.c_str());
  std::unique_ptr<PluginRegistry> registry;  // outlives the scenes: it holds their plugins loaded
  std::unique_ptr<Simulation> sim;
  std::vector<std::unique_ptr<Simulation>> others;  // the side-by-side beds after the first
  try {
    registry = std::make_unique<PluginRegistry>(PluginRegistry::search_path({}));
    const RawRunFile file = read_run_file(argv[1], std::vector<std::string>(argv + std::min(argc, 5), argv + argc));
    sim = Simulation::build(file, *registry, RunOptions{});
    for (std::size_t c = 1; scaling && c < cpus.size(); ++c)
      others.push_back(Simulation::build(file, *registry, RunOptions{}));
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dem: %s\n", e.what());
    return 2;  // as ovoid run: a run file or plugin it cannot use
  }
  try {
    settle(*sim, argv[1]);
    std::vector<Simulation*> beds{sim.get()};
    for (auto& other : others) {
      settle(*other, argv[1]);
      beds.push_back(other.get());
    }
    const std::uint64_t builds_before = sim->state().neighbours.builds;
    if (scaling)
      scaling_rounds(*sim, beds, steps, repeats, cpus);
    else
      fixed_threads(*sim, steps, repeats, threads);
    const long blocks = scaling ? static_cast<long>(cpus.size() + 2) : 1;  // one thread on each CPU, side by side, all
    print_footer(*sim, builds_before, blocks * repeats * steps);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench_dem: the run failed: %s\n", e.what());
    return 1;  // as ovoid run: a failure during the run
  }
  return 0;
}
