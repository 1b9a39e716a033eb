// The drift turns ellipsoids eight at a time (vector lanes). Reference: the
// one-body free_rotation() applied to each particle on its own (alone in its
// block), whose physics the torque-free verification tests check against
// analytic solutions. So the drift must not mix, lose or misplace lanes: a
// count that is not a multiple of the lane width, spheres and bodies at rest
// between the ellipsoids, spins fast enough for the exact cos/sin branch in
// some lanes only, and one and two threads.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <random>

#include "sim/integrator.hpp"

using namespace ovoid;

namespace {
ParticleStore mixed_store(std::mt19937_64& rng) {
  ParticleStore p;
  p.types.push_back(ParticleType::make("disc", 0.0008, 0.0027, 0.0027, 950));
  p.types.push_back(ParticleType::make("rod", 0.004, 0.001, 0.0015, 1400));
  p.types.push_back(ParticleType::make("ball", 0.002, 0.002, 0.002, 2500));
  std::normal_distribution<double> gauss(0.0, 1.0);
  for (int i = 0; i < 29; ++i) {
    const std::uint32_t type = static_cast<std::uint32_t>(i % 3);
    const Quat q = normalized(Quat{gauss(rng), gauss(rng), gauss(rng), gauss(rng)});
    p.add(type, {0.01 * i, 0, 0}, q, {gauss(rng), gauss(rng), gauss(rng)});
    // rad/s: most like a DEM bed (tens), every seventh fast (turns of > 0.02 rad per step at dt 1e-4)
    const double scale = i % 7 == 3 ? 2000.0 : 30.0;
    p.angular_velocity[i] = i % 11 == 5 ? Vec3{} : scale * Vec3{gauss(rng), gauss(rng), gauss(rng)};
  }
  return p;
}
}  // namespace

TEST(Integrator, DriftTurnsEachEllipsoidAsTheOneBodyRotation) {
  const double dt = 1e-4;
  for (int threads : {1, 2}) {
    std::mt19937_64 rng(7);
    ParticleStore p = mixed_store(rng);
    const ParticleStore before = p;
    omp_set_num_threads(threads);
    Integrator::drift(p, dt);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const ParticleType& t = p.types[p.type[i]];
      EXPECT_EQ(p.position[i].x, before.position[i].x + dt * before.velocity[i].x);
      if (t.is_sphere) continue;
      Quat q = before.orientation[i];
      Vec3 L = rotate_inverse(q, before.angular_velocity[i]);
      L = {L.x * t.inertia.x, L.y * t.inertia.y, L.z * t.inertia.z};
      if (norm2(L) > 0) free_rotation(q, L, t.inertia, dt);
      const Vec3 omega = norm2(L) > 0 ? rotate(q, Vec3{L.x / t.inertia.x, L.y / t.inertia.y, L.z / t.inertia.z})
                                      : before.angular_velocity[i];
      const Quat& got = p.orientation[i];
      // round-off only: 1e-13 of a unit quaternion, 1e-12 of the spin rate
      EXPECT_NEAR(got.w, q.w, 1e-13) << i;
      EXPECT_NEAR(got.x, q.x, 1e-13) << i;
      EXPECT_NEAR(got.y, q.y, 1e-13) << i;
      EXPECT_NEAR(got.z, q.z, 1e-13) << i;
      const double tol = 1e-12 * (norm(omega) + 1e-300);
      EXPECT_NEAR(p.angular_velocity[i].x, omega.x, tol) << i;
      EXPECT_NEAR(p.angular_velocity[i].y, omega.y, tol) << i;
      EXPECT_NEAR(p.angular_velocity[i].z, omega.z, tol) << i;
      if (norm2(before.angular_velocity[i]) > 0) {
        // and it did turn: a wrong axis order or a lost lane would not match
        EXPECT_GT(std::fabs(got.w - before.orientation[i].w) + std::fabs(got.x - before.orientation[i].x), 1e-9) << i;
      }
    }
  }
  omp_set_num_threads(1);
}

// A scene of spheres only takes its own loop (no rotation lanes). Reference: the exact
// steady spin, q(t) = (cos(|w| t / 2), sin(|w| t / 2) w/|w|) q0, after 1000
// drifts, for spins from rest to beyond the series (the cos/sin pass), on
// one and two threads.
TEST(Integrator, SpheresOnlySpinSteadilyAboutOmega) {
  const double dt = 1e-4;
  const int steps = 1000;
  for (int threads : {1, 2}) {
    std::mt19937_64 rng(3);
    std::normal_distribution<double> gauss(0.0, 1.0);
    ParticleStore p;
    p.types.push_back(ParticleType::make("ball", 0.002, 0.002, 0.002, 2500));
    for (int i = 0; i < 21; ++i) {
      p.add(0, {0.01 * i, 0, 0}, normalized(Quat{gauss(rng), gauss(rng), gauss(rng), gauss(rng)}),
            {gauss(rng), gauss(rng), gauss(rng)});
      const double scale = i % 5 == 2 ? 600.0 : 30.0;  // 600 rad/s: |w| dt / 2 > 0.01 for most draws
      p.angular_velocity[i] = i % 7 == 4 ? Vec3{} : scale * Vec3{gauss(rng), gauss(rng), gauss(rng)};
    }
    const ParticleStore before = p;
    omp_set_num_threads(threads);
    for (int s = 0; s < steps; ++s) Integrator::drift(p, dt);
    for (std::size_t i = 0; i < p.size(); ++i) {
      const Vec3 w = before.angular_velocity[i];
      const double rate = norm(w), t = steps * dt;
      const Quat q = rate > 0 ? normalized(axis_angle((1.0 / rate) * w, rate * t) * before.orientation[i])
                              : before.orientation[i];
      const double sign = q.w * p.orientation[i].w + q.x * p.orientation[i].x + q.y * p.orientation[i].y +
                                      q.z * p.orientation[i].z < 0 ? -1.0 : 1.0;  // q and -q are one turn
      // 1000 steps of round-off: 1e-11 of a unit quaternion
      EXPECT_NEAR(sign * p.orientation[i].w, q.w, 1e-11) << i;
      EXPECT_NEAR(sign * p.orientation[i].x, q.x, 1e-11) << i;
      EXPECT_NEAR(sign * p.orientation[i].y, q.y, 1e-11) << i;
      EXPECT_NEAR(sign * p.orientation[i].z, q.z, 1e-11) << i;
      EXPECT_NEAR(p.position[i].x, before.position[i].x + t * before.velocity[i].x, 1e-12) << i;
    }
  }
  omp_set_num_threads(1);
}
