// High-speed impacts: a particle hits the floor at 20 m/s (no gravity).
//  - With dt = auto and run.impact_speed = 20, spheres and ellipsoids (aspect
//    ratios 0.4 and 2.5, tilted 45 degrees) of hard plastic (E 1e9 Pa), glass
//    (6e10 Pa) and steel stiffness (2e11 Pa) are resolved in at least 10
//    steps, give back no more energy than they had (1 %), and the sphere's
//    overlap is the Hertz value (3 %): 14 % of the radius for 1e9 Pa (the
//    material, not dt, sets it); for glass and steel every overlap stays
//    under 6 % of the smallest semi-axis.
//  - Too soft for the speed (E 1e6 Pa: the Hertz overlap would exceed the
//    radius) and a too-large dt (run.impact_speed understated as 0.01 m/s,
//    dt = 5e-5 s, below the hard limit for that speed): both stop with the overlap
//    guard's message (exit 1, summary.json status) naming
//    run.overlap_stop_ratio and the settings to change.
#include <gtest/gtest.h>

#include <cmath>

#include "stability_support.hpp"

using namespace ovoid;

namespace {
std::string scene(const std::string& axes, double youngs, const std::string& dt, double impact_speed,
                  double restitution = 0.9) {
  char buf[1200];
  std::snprintf(buf, sizeof buf, R"([run]
dt = %s
steps = 100000
gravity = 0,0,0
impact_speed = %.17g
[domain]
lo = 0,0,0
hi = 0.02,0.02,0.02
walls = z-
[type.p]
semi_axes = %s
density = 2500
youngs_modulus = %.17g
restitution = %.17g
friction = 0.3
[particle.one]
type = p
position = 0.01,0.01,0.004
velocity = 0,0,-20
orientation = 0.92387953251128674,0.38268343236508978,0,0
[contact]
model = hertz-mindlin
)", dt.c_str(), impact_speed, axes.c_str(), youngs, restitution);
  return buf;
}
}  // namespace

TEST(ImpactSpeed, TwentyMetresPerSecondKeepOverlapSmallWithAutoTimeStep) {
  // semi-axes with d_v = 2 mm: sphere, oblate 0.4 (tilted 45 degrees), prolate 2.5
  const char* shapes[] = {"0.001,0.001,0.001", "0.000543,0.001357,0.001357", "0.001842,0.000737,0.000737"};
  for (double E : {1e9, 6e10, 2e11})
    for (const char* axes : shapes) {
      auto sim = stability::build_scene(scene(axes, E, "auto", 20, 1.0));
      SCOPED_TRACE(std::string("semi-axes ") + axes + ", E " + std::to_string(E) + " Pa, dt " +
                   std::to_string(sim->state().dt) + " s");
      const double e0 = stability::kinetic_energy(*sim);
      double worst = 0, e_max = e0;
      int contact_steps = 0;
      bool touched = false;
      for (int s = 0; s < 100000; ++s) {
        sim->advance();
        const bool touching = sim->record().contact_stats.wall_contacts > 0;
        worst = std::max(worst, sim->record().contact_stats.max_overlap_ratio);
        e_max = std::max(e_max, stability::kinetic_energy(*sim));
        if (touching) { touched = true; ++contact_steps; }
        if (touched && !touching) break;
      }
      std::printf("semi-axes %s E %.3g: dt %.3g s, worst overlap ratio %.4f, %d steps in contact, energy ratio %.4f\n",
                  axes, E, sim->state().dt, worst, contact_steps, e_max / e0);
      EXPECT_TRUE(touched);
      EXPECT_GE(contact_steps, 10);
      EXPECT_LE(e_max, e0 * 1.01);
      EXPECT_EQ(sim->record().contact_stats.detection_failures, 0u);
      if (E >= 6e10) {  // glass and steel: a few percent
        EXPECT_LT(worst, 0.06);
      }
      if (axes == shapes[0]) {                // sphere: the overlap is Hertz's, not dt's
        const double m = 2500 * 4.0 / 3.0 * M_PI * 1e-9, e_star = E / (2 * (1 - 0.09));
        const double hertz = std::pow(15 * m * 400 / (16 * e_star * std::sqrt(1e-3)), 0.4);
        EXPECT_NEAR(worst * 1e-3 / hertz, 1.0, 0.03);
      }
      EXPECT_GT(sim->state().particles.velocity[0].z, 0);  // it bounced
    }
}

TEST(ImpactSpeed, TooSoftForTheSpeedStopsWithTheOverlapGuard) {
  const auto r = stability::run_text(scene("0.001,0.001,0.001", 1e6, "auto", 20));
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string status = r.summary.value("status", "");
  EXPECT_EQ(status.rfind("error: an overlap reached", 0), 0u) << status;
  for (const char* key : {"run.overlap_stop_ratio", "youngs_modulus", "run.impact_speed", "run.dt"})
    EXPECT_NE(status.find(key), std::string::npos) << key << " in " << status;
  EXPECT_EQ(r.summary.value("non_finite", 1), 0);
  EXPECT_GT(r.summary.value("worst_overlap_ratio", 0.0), 0.5);
}

TEST(ImpactSpeed, TimeStepChosenForAFarSlowerImpactStopsWithTheOverlapGuard) {
  // E 1e8: the Hertz overlap at 20 m/s is 26 % of the radius, under the
  // guard; dt is what makes it fail. run.impact_speed = 0.01 m/s gives a hard
  // limit t_c / 3 = 6.8e-5 s, so dt = 5e-5 s (the sphere moves 1 mm a step at
  // 20 m/s) is accepted with a warning and stops at the impact.
  const auto r = stability::run_text(scene("0.001,0.001,0.001", 1e8, "5e-5", 0.01));
  EXPECT_EQ(r.status, 1) << r.err;
  const std::string status = r.summary.value("status", "");
  EXPECT_NE(status.find("an overlap reached"), std::string::npos) << status;
  EXPECT_NE(status.find("run.impact_speed at least the real impact speed"), std::string::npos) << status;
  EXPECT_NE(stability::warning_with(r.summary, "[run] dt = "), "");
  EXPECT_NE(stability::warning_with(r.summary, "above the recommended"), "");
}
