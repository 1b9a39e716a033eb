// for_each_range: the one parallel loop of the kernel's per-particle phases
// (for files built with OpenMP; the library is).
#pragma once
#include <omp.h>

#include "sim/float_mode.hpp"
#include "sim/thread_ranges.hpp"

namespace ovoid {

// Runs each stage over every range, all in one parallel region, with a
// barrier between stages: stage(range, begin, end). Thread t takes range t
// (and t + threads, ... if the runtime gave fewer threads than ranges). One
// region instead of one per loop: on two cores a region's start and end cost
// as much as a short loop over a few thousand particles. Call it from outside
// any parallel region. Inside, subnormal numbers are zero (sim/float_mode.hpp).
template <class... Stages>
void for_each_range(const ThreadRanges& ranges, Stages&&... stages) {
  const int count = ranges.count();
  #pragma omp parallel num_threads(count)
  {
    const SubnormalsFlushed flushed;
    const int nt = omp_get_num_threads(), t = omp_get_thread_num();
    int done = 0;
    const auto run = [&](auto& stage) {
      if (done++ > 0) {
        #pragma omp barrier
      }
      for (int r = t; r < count; r += nt) stage(r, ranges.begin(r), ranges.end(r));
    };
    (run(stages), ...);
  }
}

}  // namespace ovoid
