// Torque-free rotation of ellipsoids (sims/verify/free-rotation-*.ini), run
// through the Simulation API: the kernel's body-frame splitting (seed Eqs.
// 3-5 with quaternions) against the closed-form solutions of Euler's
// equations (Landau & Lifshitz, Mechanics, secs. 33 and 37).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "verify_support.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::verify;

constexpr double pi = 3.14159265358979323846;

Vec3 times(Vec3 inertia, Vec3 w) { return {inertia.x * w.x, inertia.y * w.y, inertia.z * w.z}; }

// Angle (rad) of the rotation taking orientation b to a.
double angle_between(Quat a, Quat b) {
  const Quat d = a * conjugate(b);
  return 2 * std::acos(std::min(1.0, std::fabs(d.w)));
}

// Complete elliptic integral of the first kind K(k), from k'^2 = 1 - k^2 (so
// k near 1 keeps its digits), by the arithmetic-geometric mean.
double elliptic_k(double k_prime2) {
  double a = 1, b = std::sqrt(k_prime2);
  for (int n = 0; n < 40 && std::fabs(a - b) > 1e-16 * a; ++n) {
    const double m = 0.5 * (a + b);
    b = std::sqrt(a * b);
    a = m;
  }
  return pi / (2 * a);
}

// Semi-axes a = 1 mm, b = c = 2 mm: moments m (b^2 + c^2)/5 and m (a^2 + c^2)/5
// (the kernel's inertia, checked to 1e-12 first: a wrong moment would move
// the precession rate). The orientation must follow
// R(t) = Rot(L, Omega t) R(0) Rot(x', omega_r t), Omega = |L|/I_perp,
// omega_r = L.e_1 (1/I_1 - 1/I_perp), over 20 precession periods (66,600 steps
// of 1e-4 s, 3330 per period). Tolerance 5e-5 rad on the whole orientation
// (the splitting's error, second order in dt, is printed; 6.3e-6 rad when
// written); a precession rate off by 0.1 % would be 0.13 rad off.
TEST(FreeRotation, SymmetricTopPrecessesAboutL) {
  auto sim = build_scene(scene("free-rotation-top.ini"));
  sim->initial_forces();
  const ParticleType& t = sim->state().particles.types[0];
  const double m = 1000 * 4.0 / 3.0 * pi * 1e-3 * 2e-3 * 2e-3;
  ASSERT_NEAR(t.inertia.x / (m * 8e-6 / 5), 1, 1e-12);
  ASSERT_NEAR(t.inertia.y / (m * 5e-6 / 5), 1, 1e-12);
  ASSERT_NEAR(t.inertia.z / (m * 5e-6 / 5), 1, 1e-12);

  const Quat q0 = sim->state().particles.orientation[0];
  const Vec3 lb = times(t.inertia, rotate_inverse(q0, sim->state().particles.angular_velocity[0]));
  const Vec3 l = rotate(q0, lb);
  const double omega_p = norm(l) / t.inertia.y, omega_r = lb.x * (1 / t.inertia.x - 1 / t.inertia.y);
  EXPECT_NEAR(omega_p, 18.867962, 1e-5);  // the run file's stated rate
  const double periods = 20, end = periods * 2 * pi / omega_p;
  double worst = 0;
  while (sim->state().time < end) {
    sim->advance();
    if (sim->state().step % 50 != 0) continue;
    const Quat exact = axis_angle(normalized(l), omega_p * sim->state().time) * q0 * axis_angle({1, 0, 0}, omega_r * sim->state().time);
    worst = std::max(worst, angle_between(sim->state().particles.orientation[0], exact));
  }
  std::printf("symmetric top: %llu steps, largest orientation error %.3g rad\n",
              static_cast<unsigned long long>(sim->state().step), worst);
  EXPECT_LT(worst, 5e-5);
}

// Semi-axes 1, 2, 3 mm spun at 20 rad/s about y' (intermediate moment) with
// 0.2 rad/s about x' and z'. Euler's equations give omega_y' = A sn(lambda t, k):
// it changes sign every 2 K(k)/lambda = 1.2775 s (Landau & Lifshitz sec. 37).
// Over 10^5 steps of 1e-4 s: every interval between sign changes within
// 1e-4 relative of it (a 10 % error in one moment of inertia moves it by %),
// |L| conserved to 1e-9 (each sub-step is an exact rotation; what remains is
// round-off of the omega <-> L conversions, ~5e-16 a step) and 2E to 1e-6
// (bounded: the splitting is symplectic). Measured figures are printed.
TEST(FreeRotation, IntermediateAxisFlips) {
  auto sim = build_scene(scene("free-rotation-dzhanibekov.ini"));
  sim->initial_forces();
  const Vec3 in = sim->state().particles.types[0].inertia;
  auto body_spin = [&] { return rotate_inverse(sim->state().particles.orientation[0], sim->state().particles.angular_velocity[0]); };
  auto energy2 = [&](Vec3 w) { return in.x * w.x * w.x + in.y * w.y * w.y + in.z * w.z * w.z; };  // 2E
  const Vec3 w0 = body_spin();
  const double e2 = energy2(w0), l0 = norm(times(in, w0)), l2 = l0 * l0;
  // I_1 < I_2 < I_3 are z', y', x' here; L^2 > 2 E I_2 for this start.
  const double i1 = in.z, i2 = in.y, i3 = in.x;
  ASSERT_TRUE(i1 < i2 && i2 < i3);
  ASSERT_GT(l2, e2 * i2);
  const double lambda = std::sqrt((i3 - i2) * (l2 - e2 * i1) / (i1 * i2 * i3));
  const double k_prime2 = 1 - (i2 - i1) * (e2 * i3 - l2) / ((i3 - i2) * (l2 - e2 * i1));
  const double half_period = 2 * elliptic_k(k_prime2) / lambda;
  EXPECT_NEAR(half_period, 1.2775, 1e-4);  // the run file's stated value

  std::vector<double> crossings;
  double worst_energy = 0, worst_l = 0, before = w0.y;
  while (sim->state().step < sim->scene().max_steps) {
    sim->advance();
    const Vec3 w = body_spin();
    if ((w.y < 0) != (before < 0))  // linear interpolation of the zero within the step
      crossings.push_back(sim->state().time - sim->state().dt * w.y / (w.y - before));
    before = w.y;
    worst_energy = std::max(worst_energy, std::fabs(energy2(w) / e2 - 1));
    const Vec3 l = rotate(sim->state().particles.orientation[0], times(in, w));
    worst_l = std::max(worst_l, std::fabs(norm(l) / l0 - 1));
  }
  std::printf("intermediate axis: %zu sign changes of omega_y' in %llu steps; |L| error %.2g, energy error %.2g\n",
              crossings.size(), static_cast<unsigned long long>(sim->state().step), worst_l, worst_energy);
  ASSERT_GE(crossings.size(), 6u);
  for (std::size_t k = 1; k < crossings.size(); ++k) {
    const double interval = crossings[k] - crossings[k - 1];
    std::printf("  flip %zu: %.6f s, %+.2g relative to the analytic %.6f s\n", k, interval,
                interval / half_period - 1, half_period);
    EXPECT_NEAR(interval / half_period, 1, 1e-4) << "flip " << k;
  }
  EXPECT_LT(worst_l, 1e-9);
  EXPECT_LT(worst_energy, 1e-6);
}

}  // namespace
