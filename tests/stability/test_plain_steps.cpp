// Steps with nothing serial between their phases run many to a parallel
// region (Simulation::run_plain_steps, reached by advance(n) and run()).
// Reference: the same scene stepped by step_once(), a parallel region per
// phase. The arithmetic is the same, so the states must match bit for bit
// (tolerance 0) on one thread and on two, and the guards must stop at the
// same step with the same message: an overlap beyond run.overlap_stop_ratio
// and a non-finite position.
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
// coupled every 10 steps: plain steps run between the couplings and the
// insertions, and the couple phase sums over the thread ranges.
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

// step_once() until `steps` steps are done or a guard throws; the message.
std::string step_by_phase(Simulation& sim, std::uint64_t steps) {
  try {
    for (std::uint64_t s = 0; s < steps; ++s) sim.step_once();
    sim.advance(0);  // completes the last step
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}
std::string step_plain(Simulation& sim, std::uint64_t steps) {
  try {
    sim.advance(steps);
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(PlainSteps, SameStateAsOneRegionPerPhase) {
  // Past the end of the run file's steps, so that the bed has settled into
  // many contacts.
  constexpr std::uint64_t kSteps = 6000;
  for (int threads : {1, 2}) {
    auto by_phase = scene(stability::kPouredMixedBed, threads);
    auto plain = scene(stability::kPouredMixedBed, threads);
    EXPECT_EQ(step_by_phase(*by_phase, kSteps), "");
    EXPECT_EQ(step_plain(*plain, kSteps), "");
    omp_set_num_threads(1);
    stability::expect_same_state(*by_phase, *plain);
    EXPECT_EQ(by_phase->plain_steps, 0u);
    // Most steps are plain; the others rebuilt the list, inserted or were
    // the first.
    EXPECT_GT(plain->plain_steps, kSteps / 2) << threads << " threads";
    EXPECT_GT(plain->neighbours.builds, 3u);
    EXPECT_EQ(by_phase->neighbours.builds, plain->neighbours.builds);
    EXPECT_EQ(by_phase->contact_stats.pair_contacts, plain->contact_stats.pair_contacts);
    EXPECT_EQ(by_phase->contact_stats.wall_contacts, plain->contact_stats.wall_contacts);
    EXPECT_GT(plain->contact_stats.pair_contacts, 20u);
    EXPECT_EQ(by_phase->guards.worst_overlap_ratio, plain->guards.worst_overlap_ratio);
  }
}

// With gas and insertions to come, the steps between two couplings and
// before an insertion are plain; the reference is step_once throughout.
TEST(PlainSteps, GasSceneWithInsertionsSameStateAsOneRegionPerPhase) {
  constexpr std::uint64_t kSteps = 1500;  // past the second insertion (step 541)
  for (int threads : {1, 2}) {
    auto by_phase = scene(kGasPour, threads);
    auto plain = scene(kGasPour, threads);
    EXPECT_EQ(step_by_phase(*by_phase, kSteps), "");
    EXPECT_EQ(step_plain(*plain, kSteps), "");
    omp_set_num_threads(1);
    stability::expect_same_state(*by_phase, *plain);
    EXPECT_EQ(plain->particles.size(), 80u);
    EXPECT_TRUE(stability::same_bits(by_phase->cells->drag_beta, plain->cells->drag_beta));
    EXPECT_TRUE(stability::same_bits(by_phase->cells->pressure, plain->cells->pressure));
    EXPECT_EQ(by_phase->plain_steps, 0u);
    // At most nine steps in ten are plain (every tenth couples the gas).
    EXPECT_GT(plain->plain_steps, kSteps / 2) << threads << " threads";
    EXPECT_LE(plain->plain_steps, 9 * kSteps / 10) << threads << " threads";
  }
}

TEST(PlainSteps, OverlapStopsAtTheSameStepWithTheSameMessage) {
  for (int threads : {1, 2}) {
    auto by_phase = scene(kImpact, threads);
    auto plain = scene(kImpact, threads);
    const std::string expected = step_by_phase(*by_phase, by_phase->max_steps);
    const std::string got = step_plain(*plain, plain->max_steps);
    omp_set_num_threads(1);
    ASSERT_NE(expected.find("an overlap reached"), std::string::npos) << expected;
    EXPECT_EQ(got, expected);
    EXPECT_EQ(plain->step, by_phase->step);
    EXPECT_GT(plain->plain_steps, 0u);
  }
}

TEST(PlainSteps, NonFinitePositionStopsAtTheSameStepWithTheSameMessage) {
  for (int threads : {1, 2}) {
    auto by_phase = scene(stability::kPouredMixedBed, threads);
    auto plain = scene(stability::kPouredMixedBed, threads);
    EXPECT_EQ(step_by_phase(*by_phase, 800), "");  // past the insertion
    EXPECT_EQ(step_plain(*plain, 800), "");
    // An infinite velocity: the next drift makes a position infinite.
    by_phase->particles.velocity[7].z = std::numeric_limits<double>::infinity();
    plain->particles.velocity[7].z = std::numeric_limits<double>::infinity();
    const std::string expected = step_by_phase(*by_phase, 10);
    const std::string got = step_plain(*plain, 10);
    omp_set_num_threads(1);
    ASSERT_NE(expected.find("integrate (drift)"), std::string::npos) << expected;
    EXPECT_EQ(got, expected);
    EXPECT_EQ(plain->step, by_phase->step);
    EXPECT_EQ(plain->non_finite, by_phase->non_finite);
  }
}
