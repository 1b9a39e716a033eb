// Subnormal numbers are zero inside the kernel's parallel stages and the
// caller's floating-point mode is kept outside (parallel/float_mode.hpp).
// Reference: IEEE 754 binary64, where 1e-310 is subnormal and 1e-310 / 2 is
// 5e-311 unless flushed; 1e-300 is normal and must stay exact.
#include <gtest/gtest.h>

#include <cmath>

#include "parallel/executor.hpp"

using namespace ovoid;

namespace {
// Through a volatile object: read and computed at run time (a volatile
// parameter alone does not stop GCC from folding the call).
volatile double operand;
double halve(double x) {
  operand = x;
  const double read = operand;
  return read / 2;
}
}  // namespace

TEST(FloatMode, SubnormalsAreZeroInsideTheStagesOnly) {
  ASSERT_EQ(std::fpclassify(1e-310), FP_SUBNORMAL);
  EXPECT_EQ(halve(1e-310), 5e-311);  // the caller's mode: gradual underflow
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    Executor executor;
    executor.ranges().balance(100, nullptr, nullptr, threads);
    double inside[2] = {-1, -1}, normal[2] = {-1, -1};
    executor.each_range([&](int r, std::size_t, std::size_t) {
      inside[r] = halve(1e-310);
      normal[r] = halve(1e-300);
    });
    for (int r = 0; r < threads; ++r) {
      EXPECT_EQ(inside[r], 0.0) << threads << " threads, range " << r;
      EXPECT_EQ(normal[r], 5e-301) << threads << " threads, range " << r;
    }
  }
  omp_set_num_threads(1);
  EXPECT_EQ(halve(1e-310), 5e-311);  // restored
}
