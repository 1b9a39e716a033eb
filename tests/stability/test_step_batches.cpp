// advance(n) and run() step in batches, each batch one parallel region.
// Reference: the same scene stepped by advance(), one step at a time. They
// must end in the same state bit for bit (tolerance 0): a kick dropped,
// doubled or run with stale forces at a batch's end shows.
// Scenes: a poured bed of ellipsoids and spheres (contacts, walls, a
// periodic axis, insertion during the steps) and spheres in an upward gas
// flow (the kick's implicit drag; coupling every 5 steps).
#include <gtest/gtest.h>

#include <algorithm>

#include "stability_support.hpp"

using namespace ovoid;

namespace {

const char* kGas = R"([run]
dt = auto
steps = 900
seed = 5
[domain]
lo = 0,0,0
hi = 0.01,0.01,0.04
[type.glass]
semi_axes = 0.0005,0.0005,0.0005
density = 2500
restitution = 0.3
[insert.few]
type = glass
count = 12
region_lo = 0,0,0.005
region_hi = 0.01,0.01,0.02
velocity_spread = 0.1
[contact]
model = hertz-mindlin
[fluid]
model = fvm
cells = 2,2,8
viscosity_model = laminar
coupling_interval = 5
superficial_velocity = 0.2
[drag]
model = di-felice
)";

// The stepwise reference: every step completed before the next.
std::unique_ptr<Simulation> stepwise(const char* scene) {
  auto sim = stability::build_scene(scene);
  while (sim->state().step < sim->scene().max_steps) sim->advance();
  return sim;
}
}  // namespace

TEST(StepBatches, AdvanceManyStepsEqualsOneStepAtATime) {
  for (const char* scene : {stability::kPouredMixedBed, kGas}) {
    const auto reference = stepwise(scene);
    auto batched = stability::build_scene(scene);
    batched->advance(batched->scene().max_steps / 3);  // two batches: the first ends mid-run
    batched->advance(batched->scene().max_steps - batched->state().step);
    stability::expect_same_state(*reference, *batched);
    // The reference moved: a scene at rest would hide a dropped kick.
    double speed = 0;
    for (const Vec3& v : reference->state().particles.velocity) speed = std::max(speed, norm(v));
    EXPECT_GT(speed, 1e-3);
  }
}

TEST(StepBatches, RunEqualsOneStepAtATime) {
  // run() completes the step only where the state is read: here the means
  // of the monitors every 7 steps, the settle check every 200 and the end.
  // The mean kinetic energy must be the stepwise one's: a reader that saw
  // velocities half a step behind would move it.
  for (const char* scene : {stability::kPouredMixedBed, kGas}) {
    auto reference = stability::build_scene(scene);
    reference->initial_forces();  // as run() does again (its list build renumbers)
    double energy_sum = 0;
    std::uint64_t samples = 0;
    while (reference->state().step < reference->scene().max_steps) {
      reference->advance();
      if (reference->state().step % 7 != 0) continue;
      reference->compute_monitors();
      energy_sum += reference->record().monitors.find("kinetic_energy")->value;
      ++samples;
    }
    std::string averaged = scene;  // the same scene, its monitors averaged every 7 steps from the start
    averaged.replace(averaged.find("[run]\n"), 6, "[run]\naverage_from = 0\naverage_interval = 7\n");
    auto ran = stability::build_scene(averaged);
    ran->run([](double) {});
    stability::expect_same_state(*reference, *ran);
    const auto mean = std::find_if(ran->record().means.begin(), ran->record().means.end(),
                                   [](const RunRecord::Mean& m) { return m.name == "kinetic_energy"; });
    ASSERT_NE(mean, ran->record().means.end());
    EXPECT_EQ(mean->samples, samples);
    EXPECT_EQ(mean->sum, energy_sum);
  }
}
