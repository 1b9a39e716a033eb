// for_each_range: the one parallel loop of the kernel's per-particle phases
// (for files built with OpenMP; the library is).
#pragma once
#include <omp.h>

#include "sim/float_mode.hpp"
#include "sim/spin_barrier.hpp"
#include "sim/thread_ranges.hpp"

namespace ovoid {

// A barrier of the current team: `barrier` when the runtime gave the team
// it was made for (the usual case), else omp barrier. Every thread of the
// team passes the same `team`.
inline void team_barrier(SpinBarrier& barrier, int team, int thread) {
  if (team == barrier.threads()) {
    barrier.wait(thread);
  } else {
    #pragma omp barrier
  }
}

// Runs each stage over every range, all in one parallel region, with a
// barrier between stages (a SpinBarrier: sim/spin_barrier.hpp says why):
// stage(range, begin, end). Thread t takes range t
// (and t + threads, ... if the runtime gave fewer threads than ranges). One
// region instead of one per loop: on two cores a region's start and end cost
// as much as a short loop over a few thousand particles. Call it from outside
// any parallel region. Inside, subnormal numbers are zero (sim/float_mode.hpp).
template <class... Stages>
void for_each_range(const ThreadRanges& ranges, Stages&&... stages) {
  const int count = ranges.count();
  SpinBarrier barrier(count);
  #pragma omp parallel num_threads(count)
  {
    const SubnormalsFlushed flushed;
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    int done = 0;
    const auto run = [&](auto& stage) {
      if (done++ > 0) team_barrier(barrier, nt, t);
      for (int r = t; r < count; r += nt) stage(r, ranges.begin(r), ranges.end(r));
    };
    (run(stages), ...);
  }
}

}  // namespace ovoid
