#include "parallel/ranks/bricks.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ovoid {

std::array<int, 3> BrickGrid::index_of(int rank) const {
  return {rank % n[0], (rank / n[0]) % n[1], rank / (n[0] * n[1])};
}

std::array<int, 3> BrickGrid::brick_at(Vec3 x) const {
  std::array<int, 3> b{};
  for (int k = 0; k < 3; ++k) {
    const auto& c = cut[static_cast<std::size_t>(k)];
    // the first plane above x, less one: brick [c[b], c[b+1])
    const auto it = std::upper_bound(c.begin() + 1, c.end() - 1, x[k]);
    b[static_cast<std::size_t>(k)] = static_cast<int>(it - c.begin()) - 1;
  }
  return b;
}

double BrickGrid::distance2(Vec3 x, int rank) const {
  const std::array<int, 3> b = index_of(rank);
  double d2 = 0;
  for (int k = 0; k < 3; ++k) {
    const auto& c = cut[static_cast<std::size_t>(k)];
    const auto i = static_cast<std::size_t>(b[static_cast<std::size_t>(k)]);
    // the outer planes are the box's faces: beyond them is this brick too
    const double lo = i == 0 ? -std::numeric_limits<double>::infinity() : c[i];
    const double hi = i + 1 == c.size() - 1 ? std::numeric_limits<double>::infinity() : c[i + 1];
    const double d = x[k] < lo ? lo - x[k] : (x[k] > hi ? x[k] - hi : 0.0);
    d2 += d * d;
  }
  return d2;
}

std::vector<int> BrickGrid::neighbours(int rank, double cutoff) const {
  const std::array<int, 3> me = index_of(rank);
  std::vector<int> out;
  for (int r = 0; r < count(); ++r) {
    if (r == rank) continue;
    const std::array<int, 3> o = index_of(r);
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
      const auto& c = cut[static_cast<std::size_t>(k)];
      const auto a = static_cast<std::size_t>(me[static_cast<std::size_t>(k)]);
      const auto b = static_cast<std::size_t>(o[static_cast<std::size_t>(k)]);
      const double gap = a < b ? c[b] - c[a + 1] : (b < a ? c[a] - c[b + 1] : 0.0);
      d2 += gap * gap;
    }
    if (d2 <= cutoff * cutoff) out.push_back(r);
  }
  return out;
}

void PlaneCounts::add(double x) {
  const auto bins = static_cast<double>(count.size());
  const double f = std::clamp((x - lo) / (hi - lo), 0.0, 1.0);
  count[std::min(count.size() - 1, static_cast<std::size_t>(f * bins))] += 1;
}

std::vector<double> load_cuts(const PlaneCounts& counts, int n, double min_width) {
  std::vector<double> c{counts.lo};
  const std::size_t bins = counts.count.size();
  const double width = (counts.hi - counts.lo) / static_cast<double>(bins);
  double total = 0;
  for (double v : counts.count) total += v;
  double below = 0;  // particles below the last bin edge walked
  std::size_t edge = 0;
  for (int s = 1; s < n; ++s) {
    const double target = total * s / n;
    const double earliest = c.back() + min_width, latest = counts.hi - (n - s) * min_width;
    // the bin edge where the count below first reaches the target
    while (edge < bins && below + counts.count[edge] <= target) below += counts.count[edge++];
    double x = counts.lo + static_cast<double>(edge) * width;
    // within the bin, as if its particles were spread evenly
    if (edge < bins && counts.count[edge] > 0) x += width * (target - below) / counts.count[edge];
    c.push_back(std::clamp(x, earliest, latest));
  }
  c.push_back(counts.hi);
  return c;
}

std::array<int, 3> bricks_that_fit(Vec3 lo, Vec3 hi, const std::array<bool, 3>& periodic, double cutoff) {
  std::array<int, 3> fit{};
  for (int k = 0; k < 3; ++k)
    fit[static_cast<std::size_t>(k)] =
        periodic[static_cast<std::size_t>(k)] ? 1 : std::max(1, static_cast<int>(std::floor((hi[k] - lo[k]) / cutoff)));
  return fit;
}

std::array<PlaneCounts, 3> empty_counts(Vec3 lo, Vec3 hi, double cutoff) {
  std::array<PlaneCounts, 3> c;
  for (int k = 0; k < 3; ++k) {
    auto& p = c[static_cast<std::size_t>(k)];
    p.lo = lo[k];
    p.hi = hi[k];
    // bins a quarter of a cutoff wide (at most 4096): cuts to within that
    const double bins = std::clamp(std::ceil(4 * (hi[k] - lo[k]) / cutoff), 1.0, 4096.0);
    p.count.assign(static_cast<std::size_t>(bins), 0.0);
  }
  return c;
}

void recut(BrickGrid& grid, const std::array<PlaneCounts, 3>& counts, double cutoff) {
  for (int k = 0; k < 3; ++k)
    if (grid.n[static_cast<std::size_t>(k)] > 1)
      grid.cut[static_cast<std::size_t>(k)] =
          load_cuts(counts[static_cast<std::size_t>(k)], grid.n[static_cast<std::size_t>(k)], cutoff);
}

namespace {
// The work of the busiest brick: its particles and its ghosts.
double busiest(const BrickGrid& g, const std::vector<Vec3>& centres, double cutoff) {
  std::vector<double> work(static_cast<std::size_t>(g.count()), 0.0);
  const double c2 = cutoff * cutoff;
  for (const Vec3& x : centres) {
    const int own = g.rank_at(x);
    work[static_cast<std::size_t>(own)] += 1;
    for (int r : g.neighbours(own, cutoff))
      if (g.distance2(x, r) <= c2) work[static_cast<std::size_t>(r)] += 1;  // a ghost there
  }
  return *std::max_element(work.begin(), work.end());
}
}  // namespace

BrickGrid choose_bricks(const std::vector<Vec3>& centres, Vec3 lo, Vec3 hi, const std::array<bool, 3>& periodic,
                        double cutoff, int ranks) {
  const std::array<int, 3> fit = bricks_that_fit(lo, hi, periodic, cutoff);
  std::array<PlaneCounts, 3> counts = empty_counts(lo, hi, cutoff);
  for (const Vec3& x : centres)
    for (int k = 0; k < 3; ++k) counts[static_cast<std::size_t>(k)].add(x[k]);
  BrickGrid best;
  best.n = {0, 0, 0};
  double best_work = std::numeric_limits<double>::infinity();
  for (int nx = 1; nx <= ranks; ++nx)
    for (int ny = 1; nx * ny <= ranks; ++ny) {
      if (ranks % (nx * ny) != 0) continue;
      const int nz = ranks / (nx * ny);
      if (nx > fit[0] || ny > fit[1] || nz > fit[2]) continue;
      BrickGrid g;
      g.n = {nx, ny, nz};
      for (int k = 0; k < 3; ++k) g.cut[static_cast<std::size_t>(k)] = {lo[k], hi[k]};
      recut(g, counts, cutoff);
      // ties: the first found, fewest cuts along x first (x, then y, then z)
      const double w = busiest(g, centres, cutoff);
      if (w < best_work) {
        best_work = w;
        best = g;
      }
    }
  return best;
}

}  // namespace ovoid
