// bench_contact_geometry: nanoseconds per pair of the contact geometry, for
// spheroids of aspect ratio 1 (through the general routine), 0.3, 3, 0.1, 10.
// Pair kinds: touching (overlap 0-5 % of the smallest semi-axis; cold start
// lambda = 0.5 and warm start from the previous step's lambda after a 1e-3 rad
// turn), rejected by the bounding spheres (centres 1-1.3 reach apart), and
// separated but inside the bounding reach (gap 1-20 % of the smallest
// semi-axis: the separating-axis test or the lambda search decides).
// Each figure is the median of 5 repeats over 256 pairs (kept in cache: this
// measures the geometry, not memory), timed in thread CPU time so that other
// processes on a shared machine disturb it less.
#include <algorithm>
#include <ctime>
#include <cstdio>
#include <random>
#include <vector>

#include "ovoid/contact_geometry.hpp"
#include "random_pairs.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::geometry;

constexpr int kPairs = 256, kRepeats = 5, kSweeps = 200;

struct Pair {
  Ellipsoid A, B;
  PreparedEllipsoid PA, PB;  // the same bodies, prepared once (as a caller would per step)
  double guess = 0.5;       // lambda one 1e-3 rad turn earlier
  double step_guess = 0.5;  // lambda one 1e-5 rad turn earlier (about one DEM step)
};

Ellipsoid spheroid(double aspect, std::mt19937_64& rng) {
  const double b = 1e-3 / std::cbrt(aspect);  // volume-equivalent radius 1 mm
  return {{}, brute::random_rotation(rng), aspect * b, b, b};
}

std::vector<Pair> make_pairs(double aspect, double lo, double hi, bool in_reach,
                             std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(lo, hi);
  std::vector<Pair> pairs(kPairs);
  for (Pair& p : pairs) {
    p.A = spheroid(aspect, rng);
    p.B = spheroid(aspect, rng);
    const Vec3 dir = testing::random_direction(rng);
    if (in_reach) {
      testing::place(p.A, p.B, dir, u(rng) * testing::smallest_semi_axis(p.A));
    } else {
      p.B.centre = u(rng) * 2 * std::max({p.A.a, p.A.b, p.A.c}) * dir;
    }
    // Warm start: lambda of the same pair one small turn earlier.
    Ellipsoid earlier = p.B;
    earlier.orientation = normalized(axis_angle(dir, 1e-3) * p.B.orientation);
    p.guess = ellipsoid_ellipsoid(p.A, earlier).lambda;
    earlier.orientation = normalized(axis_angle(dir, 1e-5) * p.B.orientation);
    p.step_guess = ellipsoid_ellipsoid(p.A, earlier).lambda;
    p.PA = prepare(p.A);
    p.PB = prepare(p.B);
  }
  return pairs;
}

struct Figures {
  double ns = 0, iterations = 0;
  int touching = 0;
};

double cpu_ns() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return 1e9 * static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec);
}

// warm: 0 cold start (lambda = 0.5), 1 after a 1e-3 rad turn, 2 after 1e-5 rad.
Figures time_pairs(const std::vector<Pair>& pairs, int warm, bool prepared = false) {
  std::vector<double> runs;
  Figures f;
  volatile double sink = 0;
  for (int r = 0; r < kRepeats; ++r) {
    double sum = 0;
    long iterations = 0;
    int touching = 0;
    const double t0 = cpu_ns();
    for (int s = 0; s < kSweeps; ++s) {
      for (const Pair& p : pairs) {
        const double guess = warm == 0 ? 0.5 : (warm == 1 ? p.guess : p.step_guess);
        const ContactGeometry g =
            prepared ? ellipsoid_ellipsoid(p.PA, p.PB, guess) : ellipsoid_ellipsoid(p.A, p.B, guess);
        sum += g.overlap + g.r_star;
        iterations += g.iterations;
        touching += g.touching;
      }
    }
    const double t1 = cpu_ns();
    sink = sink + sum;
    runs.push_back((t1 - t0) / (kSweeps * pairs.size()));
    f.iterations = static_cast<double>(iterations) / (kSweeps * pairs.size());
    f.touching = touching / kSweeps;
  }
  std::nth_element(runs.begin(), runs.begin() + kRepeats / 2, runs.end());
  f.ns = runs[kRepeats / 2];
  return f;
}

double time_spheres(const std::vector<Pair>& pairs) {
  std::vector<double> runs;
  volatile double sink = 0;
  for (int r = 0; r < kRepeats; ++r) {
    double sum = 0;
    const double t0 = cpu_ns();
    for (int s = 0; s < kSweeps; ++s)
      for (const Pair& p : pairs) sum += sphere_sphere(p.A.centre, p.A.a, p.B.centre, p.B.a).overlap;
    const double t1 = cpu_ns();
    sink = sink + sum;
    runs.push_back((t1 - t0) / (kSweeps * pairs.size()));
  }
  std::nth_element(runs.begin(), runs.begin() + kRepeats / 2, runs.end());
  return runs[kRepeats / 2];
}

}  // namespace

int main() {
  std::mt19937_64 rng(2024);
  std::printf("contact geometry cost, ns per pair (median of %d repeats x %d pairs)\n", kRepeats,
              kPairs);
  std::printf("%7s %10s %7s %10s %7s %10s %10s %7s | prepared: %10s %7s %10s %7s %10s\n", "aspect",
              "touch_cold", "iters", "touch_warm", "iters", "rej_sphere", "rej_reach", "iters",
              "touch_warm", "iters", "touch_step", "iters", "rej_reach");
  for (double aspect : {1.0, 0.3, 3.0, 0.1, 10.0}) {
    const auto touching = make_pairs(aspect, 0.0, 0.05, true, rng);
    const auto far = make_pairs(aspect, 1.0, 1.3, false, rng);
    const auto near = make_pairs(aspect, -0.2, -0.01, true, rng);
    const Figures cold = time_pairs(touching, 0), warm = time_pairs(touching, 1);
    const Figures rf = time_pairs(far, 0), rn = time_pairs(near, 0);
    const Figures pw = time_pairs(touching, 1, true), ps = time_pairs(touching, 2, true);
    const Figures pn = time_pairs(near, 0, true);
    if (cold.touching != kPairs || rf.touching != 0 || rn.touching != 0 || ps.touching != kPairs)
      std::printf("unexpected classification: %d %d %d\n", cold.touching, rf.touching, rn.touching);
    std::printf("%7.1f %10.1f %7.2f %10.1f %7.2f %10.1f %10.1f %7.2f | prepared: %10.1f %7.2f %10.1f %7.2f %10.1f\n",
                aspect, cold.ns, cold.iterations, warm.ns, warm.iterations, rf.ns, rn.ns,
                rn.iterations, pw.ns, pw.iterations, ps.ns, ps.iterations, pn.ns);
    if (aspect == 1.0) std::printf("%7s sphere_sphere closed form: %.1f ns\n", "", time_spheres(touching));
  }
  return 0;
}
