// Fine particles and the implicit drag update. A 50 um glass sphere
// (2500 kg/m^3) settles in still gas (plug-flow, di-felice, porosity 1):
//  - in air its response time rho d^2 / (18 mu) = 19 ms is far above any dt a
//    contact model allows (dt ~ 1e-7 s): it reaches the drag law's terminal
//    velocity (independent bisection of K(v) v = (m - rho_f V) g, 0.5 %);
//  - in a gas of viscosity 60 Pa s the response time is 5.8 ns, about 20 times
//    below dt: the implicit update K (u - v_new) must stay stable, reach the
//    terminal velocity within a few steps and approach it monotonically (an
//    explicit update would amplify the error by |1 - dt/tau| ~ 30 per step).
// The kernel's terminal_velocity (elutriation guard) is checked against the
// same bisection.
#include <gtest/gtest.h>

#include <cmath>

#include "ovoid_testing.hpp"
#include "sim/guards.hpp"
#include "stability_support.hpp"

using namespace ovoid;

namespace {
std::string fine(double viscosity) {
  return R"([run]
dt = auto
end_time = 1
impact_speed = 0.2
[domain]
lo = 0,0,0
hi = 0.002,0.002,0.2
walls = none
[gas]
density = 1.2
viscosity = )" + std::to_string(viscosity) + R"(
[type.fine]
semi_axes = 25e-6,25e-6,25e-6
density = 2500
[particle.one]
type = fine
position = 0.001,0.001,0.19
[contact]
model = hertz-mindlin
[fluid]
model = plug-flow
cells_z = 4
coupling_interval = 10
superficial_velocity = 0
[drag]
model = di-felice
)";
}

// Terminal speed from the drag law alone (no kernel code), m/s.
double law_terminal_speed(const Simulation& sim) {
  auto law = ovoid::testing::make_plugin<DragLaw>("drag", "di-felice");
  const ParticleType& t = sim.state().particles.types[0];
  const double weight = (t.mass - sim.scene().gas.density * t.volume) * 9.81;
  auto drag = [&](double v) {
    return single_particle_drag(*law, DragContext{&sim.state().particles, sim.scene().gas}, 0, Quat{}, Vec3{0, 0, v}, 1.0) * v;
  };
  double lo = 0, hi = 10;
  for (int k = 0; k < 200; ++k) (drag(0.5 * (lo + hi)) < weight ? lo : hi) = 0.5 * (lo + hi);
  return 0.5 * (lo + hi);
}
}  // namespace

TEST(FineParticles, FiftyMicronGlassInAirReachesItsTerminalVelocity) {
  auto sim = stability::build_scene(fine(1.8e-5));
  const ParticleType& t = sim->state().particles.types[0];
  const double tau = t.density * t.d_v * t.d_v / (18 * 1.8e-5);
  EXPECT_NEAR(tau, 0.0193, 0.0002);
  EXPECT_GT(tau / sim->state().dt, 1e3);  // the drag is soft next to the contact time step
  const double vt = law_terminal_speed(*sim);
  while (sim->state().time < 8 * tau) sim->advance();
  EXPECT_NEAR(-sim->state().particles.velocity[0].z / vt, 1.0, 0.005);
  EXPECT_NEAR(sim->record().guards.terminal[0].slowest / vt, 1.0, 1e-6);
  std::printf("50 um glass in air: tau %.4g s, dt %.3g s, terminal velocity %.4g m/s, reached %.5f of it at t = %.3g s\n",
              tau, sim->state().dt, vt, -sim->state().particles.velocity[0].z / vt, sim->state().time);
}

TEST(FineParticles, ResponseTimeFarBelowTheTimeStepIsStableAndMonotone) {
  auto sim = stability::build_scene(fine(60));
  const ParticleType& t = sim->state().particles.types[0];
  const double tau = t.density * t.d_v * t.d_v / (18 * 60.0);
  SCOPED_TRACE("dt / tau = " + std::to_string(sim->state().dt / tau));
  EXPECT_GT(sim->state().dt / tau, 15);
  const double vt = law_terminal_speed(*sim);
  double previous = 0;
  for (int s = 1; s <= 2000; ++s) {
    sim->advance();
    const double v = -sim->state().particles.velocity[0].z;
    ASSERT_TRUE(std::isfinite(v));
    EXPECT_GE(v, previous - 1e-6 * vt) << "step " << s;  // no oscillation (K is refreshed every 10 steps)
    EXPECT_LE(v, vt * (1 + 1e-6)) << "step " << s;        // no overshoot
    previous = v;
    if (s == 50) {  // there within 50 steps (one drag update is 10)
      EXPECT_NEAR(v / vt, 1.0, 0.01);
    }
  }
  std::printf("mu 60 Pa s: tau %.3g s, dt %.3g s (dt/tau %.1f), v/v_t after 2000 steps %.8f\n", tau, sim->state().dt,
              sim->state().dt / tau, previous / vt);
  EXPECT_NEAR(previous / vt, 1.0, 1e-4);
  EXPECT_NEAR(sim->record().guards.terminal[0].slowest / vt, 1.0, 1e-6);
}
