#include "ovoid/fluidization.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace ovoid {

double buoyant_weight_per_area(const ParticleStore& p, double gas_density, double gravity, double floor_area) {
  if (!(floor_area > 0) || !(gravity > 0)) return 0;
  double weight = 0;
  for (std::size_t i = 0; i < p.owned(); ++i) {
    const ParticleType& t = p.type_of(i);
    weight += (t.mass - gas_density * t.volume) * gravity;
  }
  return weight / floor_area;
}

std::vector<VelocityBranch> velocity_branches(const std::vector<double>& u) {
  std::vector<VelocityBranch> b(u.size(), VelocityBranch::held);
  for (std::size_t i = 1; i < u.size(); ++i) {
    if (!std::isfinite(u[i]) || !std::isfinite(u[i - 1])) continue;
    // equal within rounding: a held inlet (the schedules give the same value)
    const double tol = 1e-12 * std::max(std::fabs(u[i]), std::fabs(u[i - 1]));
    if (u[i] > u[i - 1] + tol) b[i] = VelocityBranch::rising;
    else if (u[i] < u[i - 1] - tol) b[i] = VelocityBranch::falling;
  }
  return b;
}

const char* branch_name(VelocityBranch b) {
  switch (b) {
    case VelocityBranch::rising: return "rising";
    case VelocityBranch::falling: return "falling";
    default: return "held";
  }
}

BranchSamples branch_samples(const std::vector<double>& u, const std::vector<double>& dpw,
                             const std::vector<double>& h, VelocityBranch which) {
  BranchSamples s;
  const std::vector<VelocityBranch> b = velocity_branches(u);
  const std::size_t n = std::min({u.size(), dpw.size(), h.size()});
  for (std::size_t i = 0; i < n; ++i) {
    if (b[i] != which || !std::isfinite(u[i]) || !std::isfinite(dpw[i])) continue;
    s.velocity.push_back(u[i]);
    s.pressure_drop_per_weight.push_back(dpw[i]);
    s.bed_height.push_back(h[i]);
  }
  return s;
}

namespace {
struct Moments {
  double n = 0, sum = 0, sum2 = 0;
  void add(double v) { n += 1; sum += v; sum2 += v * v; }
  double mean() const { return n > 0 ? sum / n : NAN; }
  double std() const { return n > 0 ? std::sqrt(std::max(0.0, sum2 / n - mean() * mean())) : NAN; }
};
}  // namespace

std::vector<VelocityBin> bin_by_velocity(const BranchSamples& s, double w) {
  std::vector<VelocityBin> out;
  if (!(w > 0)) return out;
  struct Acc { Moments u, y, h; };
  std::map<long, Acc> bins;
  const std::size_t n = std::min(s.velocity.size(), s.pressure_drop_per_weight.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double u = s.velocity[i], y = s.pressure_drop_per_weight[i];
    if (!std::isfinite(u) || !std::isfinite(y)) continue;
    Acc& a = bins[static_cast<long>(std::floor(u / w))];
    a.u.add(u);
    a.y.add(y);
    if (i < s.bed_height.size() && std::isfinite(s.bed_height[i])) a.h.add(s.bed_height[i]);
  }
  for (const auto& [k, a] : bins) {
    VelocityBin b;
    b.velocity = a.u.mean();
    b.pressure_drop_per_weight = a.y.mean();
    b.pressure_drop_per_weight_std = a.y.std();
    b.bed_height = a.h.mean();
    b.bed_height_std = a.h.std();
    b.samples = static_cast<std::size_t>(a.y.n);
    out.push_back(b);
  }
  return out;
}

double velocity_bin_width(const std::vector<double>& u, int bins) {
  double top = 0;
  for (double v : u)
    if (std::isfinite(v)) top = std::max(top, v);
  return top > 0 && bins > 0 ? top / bins : 0;
}

namespace {
// Least squares of y = a u + b u^2 (through the origin) from the sums of
// u^2, u^3, u^4, u y, u^2 y and y^2: a, b and the squared residual.
struct Curve {
  double a = 0, b = 0, sse = INFINITY;
};
Curve fixed_bed_curve(double s2, double s3, double s4, double sy1, double sy2, double syy) {
  Curve c;
  const double det = s2 * s4 - s3 * s3;
  if (!(det > 1e-12 * s2 * s4)) {  // one velocity only (or all zero): a line
    if (!(s2 > 0)) return c;
    c.a = sy1 / s2;
    c.sse = syy - c.a * sy1;
  } else {
    c.a = (sy1 * s4 - sy2 * s3) / det;
    c.b = (s2 * sy2 - s3 * sy1) / det;
    c.sse = syy - c.a * sy1 - c.b * sy2;
  }
  c.sse = std::max(0.0, c.sse);
  return c;
}

// The smallest positive u with a u + b u^2 = p; NaN when there is none.
double reach(double a, double b, double p) {
  if (std::fabs(b) <= 1e-12 * std::fabs(a)) return a > 0 ? p / a : NAN;
  const double disc = a * a + 4 * b * p;
  if (disc < 0) return NAN;
  const double r1 = (-a + std::sqrt(disc)) / (2 * b), r2 = (-a - std::sqrt(disc)) / (2 * b);
  const double lo = std::min(r1, r2), hi = std::max(r1, r2);
  return lo > 0 ? lo : hi > 0 ? hi : NAN;
}
}  // namespace

MinimumFluidization fit_minimum_fluidization(const std::vector<double>& velocity, const std::vector<double>& dpw,
                                             std::size_t min_points, double min_plateau) {
  MinimumFluidization r;
  std::vector<std::pair<double, double>> pts;
  for (std::size_t i = 0; i < std::min(velocity.size(), dpw.size()); ++i)
    if (std::isfinite(velocity[i]) && std::isfinite(dpw[i])) pts.emplace_back(velocity[i], dpw[i]);
  min_points = std::max<std::size_t>(min_points, 3);
  if (pts.size() < 2 * min_points) {
    r.reason = "too few samples on the branch (" + std::to_string(pts.size()) + ", need " +
               std::to_string(2 * min_points) + ")";
    return r;
  }
  std::sort(pts.begin(), pts.end());
  const std::size_t n = pts.size();
  // Prefix sums: the fixed-bed fit of the first k points, the plateau of the rest.
  std::vector<double> s2(n + 1, 0), s3(n + 1, 0), s4(n + 1, 0), sy1(n + 1, 0), sy2(n + 1, 0), syy(n + 1, 0),
      sy(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const auto [u, y] = pts[i];
    s2[i + 1] = s2[i] + u * u;
    s3[i + 1] = s3[i] + u * u * u;
    s4[i + 1] = s4[i] + u * u * u * u;
    sy1[i + 1] = sy1[i] + u * y;
    sy2[i + 1] = sy2[i] + u * u * y;
    syy[i + 1] = syy[i] + y * y;
    sy[i + 1] = sy[i] + y;
  }
  double best = INFINITY;
  std::size_t split = 0;
  Curve fixed;
  for (std::size_t k = min_points; k + min_points <= n; ++k) {
    if (pts[k].first == pts[k - 1].first) continue;  // a split between equal velocities is none
    const Curve c = fixed_bed_curve(s2[k], s3[k], s4[k], sy1[k], sy2[k], syy[k]);
    const double m = static_cast<double>(n - k), up = sy[n] - sy[k];
    const double plateau_sse = (syy[n] - syy[k]) - up * up / m;
    if (c.sse + plateau_sse < best) { best = c.sse + plateau_sse; split = k; fixed = c; }
  }
  if (split == 0) {
    r.reason = "no split with " + std::to_string(min_points) + " samples on either side at distinct velocities";
    return r;
  }
  const double m = static_cast<double>(n - split);
  r.fixed_bed_linear = fixed.a;
  r.fixed_bed_quadratic = fixed.b;
  r.plateau = (sy[n] - sy[split]) / m;
  r.plateau_std = std::sqrt(std::max(0.0, (syy[n] - syy[split]) / m - r.plateau * r.plateau));
  r.fixed_bed_from = pts.front().first;
  r.fixed_bed_to = pts[split - 1].first;
  r.plateau_from = pts[split].first;
  r.plateau_to = pts.back().first;
  r.fixed_bed_samples = split;
  r.plateau_samples = n - split;
  // The fixed-bed form over all samples: a branch that never levels off is
  // fitted about as well by it as by the two pieces.
  const double one_curve_sse = fixed_bed_curve(s2[n], s3[n], s4[n], sy1[n], sy2[n], syy[n]).sse;
  const double u_mf = reach(r.fixed_bed_linear, r.fixed_bed_quadratic, r.plateau);
  if (r.plateau < min_plateau) {
    r.reason = "the plateau dP/W " + std::to_string(r.plateau) + " is below " + std::to_string(min_plateau) +
               ": the bed did not fluidize on this branch";
  } else if (!(best < 0.9 * one_curve_sse)) {
    r.reason = "no plateau: the fixed-bed form alone fits the branch about as well as with a plateau";
  } else if (!std::isfinite(u_mf)) {
    r.reason = "the fixed-bed curve does not reach the plateau";
  } else if (u_mf < pts.front().first || u_mf > pts.back().first) {
    r.reason = "the intersection lies outside the sampled velocities";
  } else {
    r.u_mf = u_mf;
    r.found = true;
  }
  return r;
}

}  // namespace ovoid
