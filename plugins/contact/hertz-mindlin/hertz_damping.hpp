// Normal damping coefficient c_n of the seed's Hertz law for a wanted
// coefficient of restitution e.
//
// With F = -K x^{3/2} - c_n sqrt(8 m E* sqrt(R* x)) x', K = 4/3 E* sqrt(R*), and
// x = L X, t = T tau, L/T = impact speed, T^2 = m / (K sqrt(L)), a head-on
// impact becomes
//   X'' = -X^{3/2} - sqrt(6) c_n X^{1/4} X',   X(0) = 0, X'(0) = 1,
// free of speed, mass and stiffness: e depends on c_n alone. The contact ends
// when X returns to 0 (the force is not clamped to be repulsive), and
// e = -X'(end). We integrate it once per distinct e with RK4 and invert by
// bisection. Steps shrink with X near both ends (X^{1/4} is not smooth at 0),
// which keeps the map accurate to ~1e-10 in e. For this unclamped law it
// agrees with the closed form c_n = sqrt(5/6) (-ln e)/sqrt(ln^2 e + pi^2)
// (Antypov & Elliott 2011); a law that clamps the force or ends the contact
// when the force vanishes would not, and would need this integration.
#pragma once
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace ovoid::contact::hertz {

// Rebound ratio of the non-dimensional damped Hertz oscillator, or 0 when the
// bodies do not separate (overdamped: c_n >~ 0.9).
inline double restitution_of_damping(double normal_damping) {
  const double k = std::sqrt(6.0) * normal_damping;
  auto accel = [k](double x, double v) {
    const double r = std::sqrt(std::max(x, 0.0));
    return -x * r - k * std::sqrt(r) * v;
  };
  // Series start X = tau - k tau^{9/4}/(45/16) - tau^{7/2}/(35/4): the ODE is
  // singular at X = 0.
  double t = 1e-9;
  double x = t - k * std::pow(t, 2.25) / 2.8125 - std::pow(t, 3.5) / 8.75;
  double v = 1 - k * std::pow(t, 1.25) / 1.25 - std::pow(t, 2.5) / 2.5;
  const double max_step = 3e-3, relative_step = 1e-2, max_time = 200;
  while (t < max_time) {
    const double h = std::min(max_step, relative_step * x / std::abs(v));
    const double a1 = accel(x, v);
    const double x2 = x + 0.5 * h * v, v2 = v + 0.5 * h * a1, a2 = accel(x2, v2);
    const double x3 = x + 0.5 * h * v2, v3 = v + 0.5 * h * a2, a3 = accel(x3, v3);
    const double x4 = x + h * v3, v4 = v + h * a3, a4 = accel(x4, v4);
    x += h / 6 * (v + 2 * v2 + 2 * v3 + v4);
    v += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
    t += h;
    // Near X = 0 the force vanishes: the speed there is the rebound speed.
    if (x <= 1e-12 && v < 0) return -v;
    if (!(v < 0) && x <= 0) return 0;
  }
  return 0;
}

// The same impact as an acceleration for stepped_impact.hpp (X > 0, X' > 0
// closing), and its undamped contact time 2 X_max integral_0^1 (1 - x^{5/2})^{-1/2} dx
// with X_max = (5/4)^{2/5} (Johnson 1985, eq. 11.24, in these units).
struct ImpactAcceleration {
  double k = 0;  // sqrt(6) c_n
  double operator()(double x, double v) const {
    const double r = std::sqrt(x);
    return -x * r - k * std::sqrt(r) * v;
  }
};
inline ImpactAcceleration impact_acceleration(double normal_damping) { return {std::sqrt(6.0) * normal_damping}; }
inline const double kUnitContactTime =
    2 * std::pow(1.25, 0.4) * 0.4 * std::tgamma(0.4) * std::sqrt(std::acos(-1.0)) / std::tgamma(0.9);

// Smallest restitution the map inverts (c_n ~ 0.84 there).
constexpr double min_restitution = 1e-3;

// c_n giving restitution e in [min_restitution, 1] (bisection to 1e-12).
inline double damping_for_restitution(double e) {
  if (!(e >= min_restitution && e <= 1))
    throw std::invalid_argument("restitution e = " + std::to_string(e) +
                                " is not accepted by hertz-mindlin: it must be in [" +
                                std::to_string(min_restitution) + ", 1]");
  if (e == 1) return 0;
  double lo = 0, hi = 1;  // e(0) = 1, e(1) = 0 (overdamped)
  while (hi - lo > 1e-12) {
    const double mid = 0.5 * (lo + hi);
    (restitution_of_damping(mid) > e ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace ovoid::contact::hertz
