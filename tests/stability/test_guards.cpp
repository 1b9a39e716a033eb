// The non-finite guard names the phase that produced the first non-finite
// value. Positions change only in the drift, forces are computed from them,
// then the kick: a NaN planted in each array in turn must be reported with
// its phase, the particle id, the step and the setting to change, and
// counted in non_finite. A real blow-up (an infinite velocity) stops at the
// next step from the drift.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "ovoid/errors.hpp"
#include "sim/guards.hpp"
#include "stability_support.hpp"

using namespace ovoid;

namespace {
const char* kScene = R"([run]
dt = auto
steps = 10
[domain]
lo = 0,0,0
hi = 0.01,0.01,0.05
[type.glass]
semi_axes = 0.0005,0.0005,0.0005
density = 2500
[particle.a]
type = glass
position = 0.005,0.005,0.01
[particle.b]
type = glass
position = 0.005,0.005,0.02
[contact]
model = hertz-mindlin
[fluid]
model = plug-flow
cells_z = 5
coupling_interval = 1
superficial_velocity = 0.1
[drag]
model = di-felice
)";

// The guard's message for the state now ("" when it passes); its count goes
// into `record`.
std::string message_of(const Simulation& sim, RunRecord& record) {
  try {
    check_finite_state(sim.state(), sim.scene(), record);
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}
const double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST(Guards, NonFiniteValueNamesItsPhaseParticleStepAndSetting) {
  struct Case {
    const char* phase;
    const char* setting;
    std::function<void(ParticleStore&)> plant;
  };
  const Case cases[] = {
      {"from the integrate (drift) phase", "run.dt", [](ParticleStore& p) { p.position[1].z = kNaN; }},
      {"from the contact (plugin hertz-mindlin) phase", "ovoid describe hertz-mindlin",
       [](ParticleStore& p) { p.contact_force[1].x = kNaN; }},
      {"from the couple/fluid (drag law di-felice, fluid plug-flow) phase", "[fluid] coupling_interval",
       [](ParticleStore& p) { p.drag_coefficient[1] = kNaN; }},
      {"from the fluid_forces phase", "[fluid] coupling_interval", [](ParticleStore& p) { p.force[1].z = kNaN; }},
      {"from the integrate (kick) phase", "run.dt", [](ParticleStore& p) { p.angular_velocity[1].y = kNaN; }},
  };
  for (const auto& c : cases) {
    auto sim = stability::build_scene(kScene);
    for (int s = 0; s < 3; ++s) sim->advance();
    RunRecord record;
    EXPECT_EQ(message_of(*sim, record), "");
    c.plant(sim->particles_mut());
    const std::string m = message_of(*sim, record);
    EXPECT_NE(m.find(c.phase), std::string::npos) << m;
    EXPECT_NE(m.find(c.setting), std::string::npos) << m;
    EXPECT_NE(m.find("particle " + std::to_string(sim->state().particles.id[1])), std::string::npos) << m;
    EXPECT_NE(m.find("at step 3"), std::string::npos) << m;
    EXPECT_EQ(record.non_finite, 1u);
  }
}

TEST(Guards, InfiniteVelocityStopsTheNextStepInTheDrift) {
  auto sim = stability::build_scene(kScene);
  sim->advance();
  sim->particles_mut().velocity[0].x = std::numeric_limits<double>::infinity();
  try {
    sim->advance();
    FAIL() << "no RunError";
  } catch (const RunError& e) {
    EXPECT_NE(std::string(e.what()).find("position or orientation at step 2"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("integrate (drift)"), std::string::npos) << e.what();
  }
}

// A non-finite force made by the contact phase (here from a NaN planted in
// a touching pair's tangential history, which the law adds to its force)
// stops the step that made it, in the step's last pass, and is named as the
// contact phase's, at that step.
TEST(Guards, NonFiniteContactForceStopsItsStepNamingTheContactPhase) {
  std::string touching = kScene;
  const std::string above = "position = 0.005,0.005,0.02";
  touching.replace(touching.find(above), above.size(), "position = 0.005,0.005,0.01099");
  auto sim = stability::build_scene(touching.c_str());
  sim->advance(3);
  ASSERT_EQ(sim->state().neighbours.pairs(), 1u);
  ASSERT_EQ(sim->state().neighbours.active[0], 1u) << "the two spheres overlap by 10 um";
  ASSERT_GT(sim->state().neighbours.width, 0);
  sim->pair_history_mut()[0] = kNaN;
  try {
    sim->advance();
    FAIL() << "no RunError";
  } catch (const RunError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("from the contact (plugin hertz-mindlin) phase"), std::string::npos) << m;
    EXPECT_NE(m.find("at step 4"), std::string::npos) << m;
  }
}
