// advance(n) runs n steps in parallel regions of many steps each
// (Simulation::step_on on every thread of the team; the executor's
// governor chooses how many steps a region runs). Reference: the same scene stepped by
// advance(), one region per step. The step is the same, so the states
// must match bit for bit (tolerance 0) on one thread and on two, and the
// guards must stop at the same step with the same message: an overlap
// beyond run.overlap_stop_ratio and a non-finite position.
#include <gtest/gtest.h>

#include <omp.h>

#include <limits>

#include "ovoid/errors.hpp"
#include "stability_support.hpp"

using namespace ovoid;

namespace {
// Two spheres meeting head on far too fast for their stiffness: the overlap
// passes 5 % of the radius within a few hundred steps.
const char* kImpact = R"([run]
dt = 1e-6
steps = 3000
overlap_stop_ratio = 0.05
gravity = 0,0,0
[domain]
lo = 0,0,0
hi = 0.02,0.02,0.02
[type.glass]
semi_axes = 0.001,0.001,0.001
density = 2500
youngs_modulus = 1e6
[particle.a]
type = glass
position = 0.007,0.01,0.01
velocity = 5,0,0
[particle.b]
type = glass
position = 0.013,0.01,0.01
velocity = -5,0,0
[contact]
model = hertz-mindlin
)";

// Ellipsoids poured in two batches into a gas that is blown through them,
// coupled every 10 steps: list builds, insertions and the couple phase run
// within the regions, the couple phase summing over the thread ranges.
const char* kGasPour = R"([run]
dt = 3.696e-5
end_time = 1
seed = 3
[domain]
lo = 0, 0, 0
hi = 0.03, 0.033, 0.1
walls = x-, x+, y-, y+, z-, z+
[type.plastic]
semi_axes = 0.000841, 0.00275, 0.00275
density = 950
youngs_modulus = 1e7
poisson_ratio = 0.3
friction = 0.3
restitution = 0.5
[insert.first]
type = plastic
count = 50
region_lo = 0, 0, 0.003
region_hi = 0.03, 0.033, 0.06
velocity = 0, 0, -0.5
[insert.second]
type = plastic
count = 30
region_lo = 0, 0, 0.06
region_hi = 0.03, 0.033, 0.098
velocity = 0, 0, -0.5
time = 0.02
[contact]
model = hertz-mindlin
[gas]
density = 1.2
viscosity = 1.8e-5
[fluid]
model = fvm
cells = 3, 1, 8
superficial_velocity = 0:0.5
viscosity_model = laminar
coupling_interval = 10
[drag]
model = holzer-sommerfeld
)";

std::unique_ptr<Simulation> scene(const char* text, int threads) {
  auto sim = stability::build_scene(text);
  omp_set_num_threads(threads);
  return sim;
}

// advance() until `steps` steps are done or a guard throws; the message.
std::string step_by_step(Simulation& sim, std::uint64_t steps) {
  try {
    for (std::uint64_t s = 0; s < steps; ++s) sim.advance();
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}
std::string step_in_one_region(Simulation& sim, std::uint64_t steps) {
  try {
    sim.advance(steps);
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(StepRegions, ManyStepsPerRegionSameStateAsOne) {
  // Past the end of the run file's steps, so that the bed has settled into
  // many contacts.
  constexpr std::uint64_t kSteps = 6000;
  for (int threads : {1, 2}) {
    auto by_step = scene(stability::kPouredMixedBed, threads);
    auto batch = scene(stability::kPouredMixedBed, threads);
    EXPECT_EQ(step_by_step(*by_step, kSteps), "");
    EXPECT_EQ(step_in_one_region(*batch, kSteps), "");
    omp_set_num_threads(1);
    stability::expect_same_state(*by_step, *batch);
    EXPECT_GT(batch->state().neighbours.builds, 3u);
    EXPECT_EQ(by_step->state().neighbours.builds, batch->state().neighbours.builds);
    EXPECT_EQ(by_step->record().contact_stats.pair_contacts, batch->record().contact_stats.pair_contacts);
    EXPECT_EQ(by_step->record().contact_stats.wall_contacts, batch->record().contact_stats.wall_contacts);
    EXPECT_GT(batch->record().contact_stats.pair_contacts, 20u);
    EXPECT_EQ(by_step->record().guards.worst_overlap_ratio, batch->record().guards.worst_overlap_ratio);
  }
}

// With gas and insertions to come; the reference steps one at a time throughout.
TEST(StepRegions, GasSceneWithInsertionsSameStateAsOneStepPerRegion) {
  constexpr std::uint64_t kSteps = 1500;  // past the second insertion (step 541)
  for (int threads : {1, 2}) {
    auto by_step = scene(kGasPour, threads);
    auto batch = scene(kGasPour, threads);
    EXPECT_EQ(step_by_step(*by_step, kSteps), "");
    EXPECT_EQ(step_in_one_region(*batch, kSteps), "");
    omp_set_num_threads(1);
    stability::expect_same_state(*by_step, *batch);
    EXPECT_EQ(batch->state().particles.size(), 80u);
    EXPECT_TRUE(stability::same_bits(by_step->state().cells->drag_beta, batch->state().cells->drag_beta));
    EXPECT_TRUE(stability::same_bits(by_step->state().cells->pressure, batch->state().cells->pressure));
  }
}

TEST(StepRegions, OverlapStopsAtTheSameStepWithTheSameMessage) {
  for (int threads : {1, 2}) {
    auto by_step = scene(kImpact, threads);
    auto batch = scene(kImpact, threads);
    const std::string expected = step_by_step(*by_step, by_step->scene().max_steps);
    const std::string got = step_in_one_region(*batch, batch->scene().max_steps);
    omp_set_num_threads(1);
    ASSERT_NE(expected.find("an overlap reached"), std::string::npos) << expected;
    EXPECT_EQ(got, expected);
    EXPECT_EQ(batch->state().step, by_step->state().step);
  }
}

TEST(StepRegions, NonFinitePositionStopsAtTheSameStepWithTheSameMessage) {
  for (int threads : {1, 2}) {
    auto by_step = scene(stability::kPouredMixedBed, threads);
    auto batch = scene(stability::kPouredMixedBed, threads);
    EXPECT_EQ(step_by_step(*by_step, 800), "");  // past the insertion
    EXPECT_EQ(step_in_one_region(*batch, 800), "");
    // An infinite velocity: the next drift makes a position infinite.
    by_step->particles_mut().velocity[7].z = std::numeric_limits<double>::infinity();
    batch->particles_mut().velocity[7].z = std::numeric_limits<double>::infinity();
    const std::string expected = step_by_step(*by_step, 10);
    const std::string got = step_in_one_region(*batch, 10);
    omp_set_num_threads(1);
    ASSERT_NE(expected.find("integrate (drift)"), std::string::npos) << expected;
    EXPECT_EQ(got, expected);
    EXPECT_EQ(batch->state().step, by_step->state().step);
    EXPECT_EQ(batch->record().non_finite, by_step->record().non_finite);
  }
}
