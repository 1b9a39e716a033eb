// dt = auto resolves a contact well enough for its restitution, and a given
// dt that resolves it in fewer than 20 steps warns with the error to expect.
//  - Head-on impact of two steel spheres (R 5 mm, E 2e11 Pa, nu 0.3, 7800
//    kg/m^3), each at 0.5 or 5 m/s (approach 1 or 10 m/s), run.impact_speed
//    the particle's speed, e = 0.2, 0.5, 0.8, 1: with dt = auto the rebound
//    speed is e x the approach speed within 1 % (reference: the definition
//    of e; hertz-mindlin maps e to c_n exactly). Before, auto resolved the
//    contact in 10-21 steps: e = 0.2 came back 7 % low. At least 50 steps per
//    contact (from the impact writer's interpolated contact time).
//  - The warning's error model: at dt = t_c / 8 the measured rebound lies in
//    the warned range (widened by 0.5 % of e for the interpolation between
//    the model's table points), for e = 0.2 and 0.5.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <regex>

#include "stability_support.hpp"

using namespace ovoid;

namespace {
std::string pair_scene(const std::string& dt, double speed, double e) {
  char buf[1400];
  std::snprintf(buf, sizeof buf, R"([run]
dt = %s
end_time = 2e-4
gravity = 0,0,0
impact_speed = %.17g
[domain]
lo = -0.05,-0.05,-0.05
hi = 0.05,0.05,0.05
walls = none
[type.steel]
semi_axes = 0.005,0.005,0.005
density = 7800
youngs_modulus = 2e11
poisson_ratio = 0.3
friction = 0
restitution = %.17g
[particle.left]
type = steel
position = -0.0050002,0,0
velocity = %.17g,0,0
[particle.right]
type = steel
position = 0.0050002,0,0
velocity = %.17g,0,0
[contact]
model = hertz-mindlin
[output.impact]
writer = impact
interval = 1
particle = 1
normal = 1,0,0
)", dt.c_str(), speed, e, speed, -speed);
  return buf;
}

double figure(const nlohmann::json& s, const char* key) { return s.at("output").at("impact").at(key).get<double>(); }
}  // namespace

TEST(AutoTimeStep, HeadOnSteelImpactMeetsItsRestitutionWithinOnePercent) {
  for (double speed : {0.5, 5.0})
    for (double e : {0.2, 0.5, 0.8, 1.0}) {
      const auto r = stability::run_text(pair_scene("auto", speed, e));
      ASSERT_EQ(r.status, 0) << r.err;
      const double dt = r.summary.at("dt").get<double>();
      // Each sphere comes back at e x its own speed: e x the approach speed between them.
      const double rebound = figure(r.summary, "rebound_normal_speed") / speed;
      const double steps = figure(r.summary, "contact_time") / dt;
      std::printf("speed %.1f m/s, e %.1f: dt %.4g s, %.0f steps in contact, rebound / e %.5f\n", speed, e,
                  dt, steps, rebound / e);
      std::fflush(stdout);  // before the next run forks
      EXPECT_NEAR(rebound / e, 1.0, 0.01) << "speed " << speed << ", e " << e;
      EXPECT_GE(steps, 49.5);  // 50 steps per (undamped) contact, to the integrator's error
    }
}

TEST(AutoTimeStep, CoarseGivenStepWarnsWithTheRestitutionErrorItGives) {
  const double speed = 5;
  for (double e : {0.2, 0.5}) {
    // t_c of the pair at 10 m/s (Johnson eq. 11.24), from the auto run's reason.
    const auto ref = stability::run_text(pair_scene("auto", speed, e));
    ASSERT_EQ(ref.status, 0) << ref.err;
    const std::string reason = ref.summary.at("dt_reason").get<std::string>();
    std::smatch m;
    ASSERT_TRUE(std::regex_search(reason, m, std::regex("shortest contact ([0-9.e+-]+) s"))) << reason;
    const double t_c = std::stod(m[1]);
    char dt[32];
    std::snprintf(dt, sizeof dt, "%.17g", t_c / 8);
    const auto r = stability::run_text(pair_scene(dt, speed, e));
    ASSERT_EQ(r.status, 0) << r.err;
    const std::string w = stability::warning_with(r.summary, "fewer than 20");
    ASSERT_NE(w, "") << "no warning at 8 steps per contact";
    ASSERT_TRUE(std::regex_search(w, m, std::regex("off by ([-+0-9.]+) % to ([-+0-9.]+) %"))) << w;
    const double low = std::stod(m[1]) / 100, high = std::stod(m[2]) / 100;
    const double error = figure(r.summary, "rebound_normal_speed") / speed / e - 1;
    std::printf("e %.1f at t_c / 8: measured %+.4f, warned %+.4f to %+.4f\n", e, error, low, high);
    std::fflush(stdout);
    EXPECT_GE(error, low - 0.005);
    EXPECT_LE(error, high + 0.005);
    EXPECT_GT(high - low, 0);
  }
}
