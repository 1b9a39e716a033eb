// A Hertz impact for `ovoid study`: a glass sphere hits the floor at v0 with
// no gravity, no friction and no damping (restitution 1). Its quantity of
// interest is the kernel monitor max_overlap (the largest overlap at the last
// step, m); the scene starts the sphere v0 * t_half above the floor and ends
// at 2 t_half, so that the last step is the moment of maximum compression.
// Reference (Johnson 1985, sec. 11.4; sphere on a plane of the same material):
//   delta_max = (15 m* v0^2 / (16 E* sqrt(R*)))^{2/5},  m* = m, R* = r, E* = E / (2 (1 - nu^2)),
//   t_half = I delta_max / v0,  I = int_0^1 dx / sqrt(1 - x^{5/2}) = 1.47164 (computed below).
#pragma once
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace study_test {

struct HertzImpact {
  double r = 0.002, density = 2500, youngs = 1e8, poisson = 0.3, v0 = 1.0;
  double mass() const { return density * 4.0 / 3.0 * M_PI * r * r * r; }
  double e_star() const { return youngs / (2 * (1 - poisson * poisson)); }
  double delta_max() const { return std::pow(15 * mass() * v0 * v0 / (16 * e_star() * std::sqrt(r)), 0.4); }
  // I by Simpson's rule after x = 1 - s^2 (which removes the end singularity).
  static double half_time_integral() {
    auto f = [](double s) {
      if (s == 0) return 2 / std::sqrt(2.5);
      return 2 * s / std::sqrt(1 - std::pow(1 - s * s, 2.5));
    };
    const int n = 2000;
    double sum = f(0) + f(1);
    for (int k = 1; k < n; ++k) sum += (k % 2 ? 4 : 2) * f(static_cast<double>(k) / n);
    return sum / (3.0 * n);
  }
  double t_half() const { return half_time_integral() * delta_max() / v0; }
  double end_time() const { return 2 * t_half(); }
  // dt = end_time / n: the last step lands on end_time and the contact begins on a step.
  double dt(int n) const { return end_time() / n; }
};

inline std::string g17(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", v);
  return b;
}

// The run file; study_section replaces the [study] section ("" for none).
inline std::string impact_scene(const HertzImpact& s, const std::string& study_section) {
  return "[run]\ndt = " + g17(s.dt(40)) + "\nend_time = " + g17(s.end_time()) +
         "\ngravity = 0,0,0\nimpact_speed = " + g17(s.v0) +
         "\n[domain]\nlo = 0,0,0\nhi = 0.01,0.01,0.01\nwalls = z-\n"
         "[type.glass]\nsemi_axes = " + g17(s.r) + "," + g17(s.r) + "," + g17(s.r) +
         "\ndensity = " + g17(s.density) + "\nyoungs_modulus = " + g17(s.youngs) + "\npoisson_ratio = " +
         g17(s.poisson) + "\nrestitution = 1\nfriction = 0\n"
         "[particle.ball]\ntype = glass\nposition = 0.005,0.005," + g17(s.r + s.v0 * s.t_half()) +
         "\nvelocity = 0,0," + g17(-s.v0) + "\n[contact]\nmodel = hertz-mindlin\n" + study_section;
}

inline std::string analytic_study(const HertzImpact& s) {
  return "[study]\nquantities = max_overlap\nreference = " + g17(s.delta_max()) +
         "\nreference_source = Hertz impact, Johnson (1985) sec. 11.4\n";
}

// "--vary run.dt=..." over end_time / n for the given n.
inline std::string dt_sweep(const HertzImpact& s, const std::vector<int>& ns) {
  std::string v = "run.dt=";
  for (std::size_t i = 0; i < ns.size(); ++i) v += (i ? "," : "") + g17(s.dt(ns[i]));
  return v;
}

}  // namespace study_test
