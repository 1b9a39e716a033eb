// Very stiff materials: a sphere hits the floor at 1 m/s for Young's moduli
// from 1e7 Pa (soft plastic) to 2e11 Pa (steel) with dt = auto. Checks that
// the chosen dt resolves the Hertz contact (50 steps per contact: at least
// 49 whole steps in contact, dt at most a fiftieth of the analytic contact
// time), that an elastic impact
// (restitution 1) gives back its energy to 1 % and never gains more, and that
// the largest overlap is the Hertz value (2 %) and under 10 % of the radius
// (8 % at 1e7 Pa, 0.03 % for steel). A given dt above the contact model's hard limit is refused (exit 2,
// naming [run] dt and the limit); one between the recommended and the hard
// limit runs with a warning, still with bounded energy.
#include <gtest/gtest.h>

#include <cmath>

#include "stability_support.hpp"

using namespace ovoid;

namespace {
struct Ball {
  double youngs = 1e7, density = 2500, restitution = 1, r = 0.001, v0 = 1, poisson = 0.3;
  double mass() const { return density * 4.0 / 3.0 * M_PI * r * r * r; }
  double e_star() const { return youngs / (2 * (1 - poisson * poisson)); }  // sphere on a plane of itself
  // Johnson (1985) 11.4: delta_max and t_c = 2.9432 delta_max / v0.
  double delta_max() const { return std::pow(15 * mass() * v0 * v0 / (16 * e_star() * std::sqrt(r)), 0.4); }
  double contact_time() const { return 2.9432 * delta_max() / v0; }
};

std::string scene(const Ball& b, const std::string& dt) {
  char buf[1200];
  std::snprintf(buf, sizeof buf, R"([run]
dt = %s
steps = 200000
gravity = 0,0,0
impact_speed = %.17g
[domain]
lo = 0,0,0
hi = 0.01,0.01,0.01
walls = z-
[type.ball]
semi_axes = %.17g,%.17g,%.17g
density = %.17g
youngs_modulus = %.17g
poisson_ratio = %.17g
restitution = %.17g
friction = 0
[particle.one]
type = ball
position = 0.005,0.005,%.17g
velocity = 0,0,%.17g
[contact]
model = hertz-mindlin
)", dt.c_str(), b.v0, b.r, b.r, b.r, b.density, b.youngs, b.poisson, b.restitution,
                b.r + 0.2 * b.v0 * b.contact_time(), -b.v0);
  return buf;
}

struct Impact {
  double dt = 0, max_overlap = 0, rebound = 0, energy_ratio_max = 0;
  int contact_steps = 0;
  std::string dt_reason;
};

// Steps through one impact until the ball leaves the floor again.
Impact impact(const Ball& b, const std::string& dt) {
  auto sim = stability::build_scene(scene(b, dt));
  const double e0 = stability::kinetic_energy(*sim);
  Impact out;
  out.dt = sim->state().dt;
  out.dt_reason = sim->scene().dt_reason;
  bool touched = false;
  for (int s = 0; s < 100000; ++s) {
    sim->advance();
    const bool touching = sim->record().contact_stats.wall_contacts > 0;
    out.max_overlap = std::max(out.max_overlap, sim->record().contact_stats.max_overlap);
    out.energy_ratio_max = std::max(out.energy_ratio_max, stability::kinetic_energy(*sim) / e0);
    if (touching) { touched = true; ++out.contact_steps; }
    if (touched && !touching) break;
  }
  out.rebound = sim->state().particles.velocity[0].z / b.v0;
  return out;
}
}  // namespace

TEST(Stiffness, AutoTimeStepResolvesHertzImpactsFromSoftPlasticToSteel) {
  for (double E : {1e7, 1e9, 6e10, 2e11}) {
    Ball b;
    b.youngs = E;
    b.density = E > 1e11 ? 7800 : 2500;
    const Impact r = impact(b, "auto");
    SCOPED_TRACE("E = " + std::to_string(E) + " Pa, dt " + std::to_string(r.dt) + " s (" + r.dt_reason + ")");
    std::printf("E %.3g Pa: dt %.3g s (t_c %.3g s), %d steps in contact, rebound %.5f, KE max/start %.5f, "
                "overlap %.4g of r (Hertz %.4g)\n", E, r.dt, b.contact_time(), r.contact_steps, r.rebound,
                r.energy_ratio_max, r.max_overlap / b.r, b.delta_max() / b.r);
    EXPECT_LE(r.dt, b.contact_time() / 50 * 1.01);
    EXPECT_GE(r.contact_steps, 49);
    EXPECT_NEAR(r.rebound, 1.0, 0.01);          // elastic: the speed comes back
    EXPECT_LE(r.energy_ratio_max, 1.005);       // and is never exceeded
    EXPECT_NEAR(r.max_overlap / b.delta_max(), 1.0, 0.02);
    EXPECT_LT(r.max_overlap / b.r, 0.1);  // 8 % at 1e7 Pa is Hertz's own figure
  }
}

TEST(Stiffness, DampedImpactOfSteelReboundsWithItsRestitution) {
  Ball b;
  b.youngs = 2e11;
  b.density = 7800;
  b.restitution = 0.5;
  const Impact r = impact(b, "auto");
  std::printf("steel, e = 0.5: dt %.3g s, %d steps in contact, rebound %.5f\n", r.dt, r.contact_steps, r.rebound);
  EXPECT_NEAR(r.rebound, 0.5, 0.005);  // 1 % of e (with 21 steps per contact it was 0.5 +- 0.02)
  EXPECT_LE(r.energy_ratio_max, 1.0 + 1e-9);
}

TEST(Stiffness, TimeStepAboveTheHardLimitIsRefusedNamingTheSettingAndTheLimit) {
  Ball b;
  b.youngs = 2e11;
  b.density = 7800;
  const auto r = stability::run_text(scene(b, std::to_string(b.contact_time())));  // dt = t_c > t_c / 3
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("[run] dt"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("above the stable limit"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("dt = auto"), std::string::npos) << r.err;
  EXPECT_TRUE(r.summary.is_null());  // refused before anything was written
}

TEST(Stiffness, TimeStepBetweenRecommendedAndHardLimitWarnsAndStaysBounded) {
  Ball b;
  b.youngs = 2e11;
  b.density = 7800;
  char dt[40];
  std::snprintf(dt, sizeof dt, "%.6g", b.contact_time() / 4);
  const auto run = stability::run_text(scene(b, dt), {"run.steps=200"});
  EXPECT_EQ(run.status, 0) << run.err;
  EXPECT_NE(stability::warning_with(run.summary, "above the recommended"), "") << run.summary.dump(1);
  const Impact r = impact(b, dt);
  std::printf("dt = t_c / 4: %d steps in contact, rebound %.4f, KE max/start %.4f\n", r.contact_steps, r.rebound,
              r.energy_ratio_max);
  EXPECT_LT(r.contact_steps, 10);  // coarsely resolved, as warned
  EXPECT_LE(r.energy_ratio_max, 1.10);  // about 6 % gained at dt = t_c / 4 (undamped)
  RecordProperty("energy_ratio_max", std::to_string(r.energy_ratio_max));
  EXPECT_NEAR(r.rebound, 1.0, 0.05);
}
