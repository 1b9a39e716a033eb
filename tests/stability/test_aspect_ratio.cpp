// Aspect ratios from 0.1 (discs) to 10 (needles), d_v 2 mm, E 1e7 Pa, dt = auto:
//  - a small poured packing (12 particles dropped into a 20 x 20 mm box):
//    no contact-detection failure, the mechanical energy (kinetic plus
//    potential) never rises above its start (1 % allowed; measured < 1e-14), the overlaps stay small and the
//    packing comes to rest (rms speed < 0.05 m/s at 0.8 s: at 0.5 s a needle
//    may still be rocking, and whether it is depends on round-off);
//  - head-on collisions of two particles at random orientations (1 m/s
//    closing speed, no gravity, friction 0.3): no detection failure, momentum
//    conserved to round-off; with restitution 0.9 the kinetic energy never
//    exceeds its start, with restitution 1 by at most 2 % (measured 1.4 % for
//    one disc collision, not reduced by a 14 times smaller dt: a property of
//    the ellipsoid Hertz law, not of the time step).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "stability_support.hpp"

using namespace ovoid;

namespace {
const double kAspect[] = {0.1, 0.25, 4, 10};

std::string pour(double eta) {
  return R"([run]
dt = auto
end_time = 0.8
seed = 7
[domain]
lo = 0,0,0
hi = 0.03,0.03,0.06
[type.p]
d_v = 0.002
aspect_ratio = )" + std::to_string(eta) + R"(
density = 1000
restitution = 0.3
friction = 0.3
[insert.pour]
type = p
count = 12
region_lo = 0,0,0
region_hi = 0.03,0.03,0.05
[contact]
model = hertz-mindlin
)";
}

std::string quat(Quat q) {
  char b[120];
  std::snprintf(b, sizeof b, "%.17g,%.17g,%.17g,%.17g", q.w, q.x, q.y, q.z);
  return b;
}

// Two particles closing along x at 1 m/s, centres offset sideways by `offset` m.
std::string collision(double eta, Quat qa, Quat qb, double offset, const char* dt = "auto", double e = 1) {
  const double b = 0.001 / std::cbrt(eta), reach = std::max(eta * b, b);  // bounding radius
  char buf[1400];
  std::snprintf(buf, sizeof buf, R"([run]
dt = %s
steps = 1
gravity = 0,0,0
impact_speed = 1
[domain]
lo = -0.03,-0.03,-0.03
hi = 0.03,0.03,0.03
walls = none
[type.p]
d_v = 0.002
aspect_ratio = %.17g
density = 1000
restitution = %.17g
friction = 0.3
[particle.a]
type = p
position = %.17g,0,0
velocity = 0.5,0,0
orientation = %s
[particle.b]
type = p
position = %.17g,%.17g,0
velocity = -0.5,0,0
orientation = %s
[contact]
model = hertz-mindlin
)", dt, eta, e, -(reach + 1e-4), quat(qa).c_str(), reach + 1e-4, offset, quat(qb).c_str());
  return buf;
}
}  // namespace

TEST(AspectRatio, PouredPackingsOfDiscsAndNeedlesStayBoundedAndDetectEveryContact) {
  for (double eta : kAspect) {
    auto sim = stability::build_scene(pour(eta));
    SCOPED_TRACE("aspect ratio " + std::to_string(eta) + ", dt " + std::to_string(sim->state().dt) + " s");
    const double e0 = stability::mechanical_energy(*sim);  // all at rest: m g h
    double e_max = e0, worst_overlap = 0;
    const auto steps = static_cast<std::uint64_t>(std::ceil(sim->scene().end_time / sim->state().dt));
    for (std::uint64_t s = 1; s <= steps; ++s) {
      sim->advance();
      worst_overlap = std::max(worst_overlap, sim->record().contact_stats.max_overlap_ratio);
      if (s % 20 == 0) e_max = std::max(e_max, stability::mechanical_energy(*sim));
    }
    EXPECT_EQ(sim->record().contact_stats.detection_failures, 0u);
    EXPECT_LE(e_max, e0 * 1.01);
    EXPECT_LT(worst_overlap, 0.2);
    sim->compute_monitors();
    const double rms_speed = sim->record().monitors.find("rms_speed")->value;
    std::printf("eta %g pour: dt %.3g s, %llu steps, worst overlap %.4f, E max/start - 1 = %.2e, rms speed %.3g m/s\n",
                eta, sim->state().dt, static_cast<unsigned long long>(steps), worst_overlap, e_max / e0 - 1, rms_speed);
    EXPECT_LT(rms_speed, 0.05);  // at rest on the floor
    EXPECT_GT(sim->record().contact_stats.wall_contacts, 0u);
    RecordProperty("eta_" + std::to_string(eta) + "_worst_overlap_ratio", std::to_string(worst_overlap));
  }
}

TEST(AspectRatio, CollisionsAtRandomOrientationsConserveMomentumAndDoNotGainEnergy) {
  std::mt19937_64 rng(11);
  std::normal_distribution<double> g(0, 1);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  auto random_quat = [&] { return normalized(Quat{g(rng), g(rng), g(rng), g(rng)}); };
  for (double e : {1.0, 0.9}) {
    for (double eta : kAspect) {
    int collided = 0;
    for (int k = 0; k < 6; ++k) {
      const double b = 0.001 / std::cbrt(eta), reach = std::max(eta * b, b);
      auto sim = stability::build_scene(collision(eta, random_quat(), random_quat(), u(rng) * reach, "auto", e));
      SCOPED_TRACE("aspect ratio " + std::to_string(eta) + ", restitution " + std::to_string(e) + ", collision " +
                   std::to_string(k));
      const double e0 = stability::kinetic_energy(*sim);
      const ParticleType& t = sim->state().particles.types[0];
      bool touched = false;
      double e_max = e0;
      for (int s = 0; s < 40000; ++s) {
        sim->advance();
        const bool touching = sim->record().contact_stats.pair_contacts > 0;
        touched = touched || touching;
        e_max = std::max(e_max, stability::kinetic_energy(*sim));
        if (touched && !touching) break;
      }
      collided += touched;
      EXPECT_EQ(sim->record().contact_stats.detection_failures, 0u);
      if (e_max > e0)
        std::printf("eta %g restitution %g collision %d: dt %.3g s, kinetic energy max/start %.6f\n", eta, e, k,
                    sim->state().dt, e_max / e0);
      // Elastic: up to 1.4 % gained by a disc (eta 0.1) at dt = auto, the same
      // at dt / 14: the ellipsoid Hertz law (R* and contact point moving with
      // the contact) is not exactly conservative. Damped: never a gain.
      EXPECT_LE(e_max, e0 * (e == 1 ? 1.02 : 1 + 1e-9));
      const Vec3 momentum = t.mass * (sim->state().particles.velocity[0] + sim->state().particles.velocity[1]);
      EXPECT_LT(norm(momentum), 1e-12 * t.mass);
    }
    EXPECT_GE(collided, 3) << "most of the sideways offsets should hit";
    }
  }
}
