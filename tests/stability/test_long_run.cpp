// A long run: 20 spheres (d 2 mm, E 1e7 Pa, friction 0.5, rolling friction)
// poured into a 6 x 6 mm column and left for 10^6 steps of dt = auto (about
// 10 s). Checks, sampled every 1000 steps: the particle count and the total
// mass never change, every particle stays inside the box, the mechanical
// energy never rises above its start (bounded), no contact-detection failure
// and no overlap above 5 % of the radius; and no drift of the resting bed:
// once settled (the second half of the run) no particle moves more than 1 %
// of its diameter and the kinetic energy stays below 1e-12 J.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>

#include "stability_support.hpp"

using namespace ovoid;

namespace {
const char* kBed = R"([run]
dt = auto
steps = 1000000
seed = 4
[domain]
lo = 0,0,0
hi = 0.006,0.006,0.03
[type.s]
semi_axes = 0.001,0.001,0.001
density = 2500
restitution = 0.5
friction = 0.5
rolling_friction_dv = 0.01
[insert.pour]
type = s
count = 20
region_lo = 0,0,0
region_hi = 0.006,0.006,0.03
[contact]
model = hertz-mindlin
)";

double total_mass(const Simulation& sim) {
  double m = 0;
  for (auto t : sim.state().particles.type) m += sim.state().particles.types[t].mass;
  return m;
}
}  // namespace

TEST(LongRun, MillionStepsOfASmallBedWithoutDrift) {
  const auto t0 = std::chrono::steady_clock::now();
  auto sim = stability::build_scene(kBed);
  ASSERT_EQ(sim->state().particles.size(), 20u);
  const double m0 = total_mass(*sim), e0 = stability::mechanical_energy(*sim);
  const std::uint64_t steps = 1000000, half = steps / 2;
  double e_max = e0, worst_overlap = 0, ke_late = 0;
  std::vector<Vec3> at_half;
  for (std::uint64_t s = 1; s <= steps; ++s) {
    sim->advance();
    if (s % 1000) continue;
    ASSERT_EQ(sim->state().particles.size(), 20u) << "step " << s;
    ASSERT_EQ(total_mass(*sim), m0) << "step " << s;
    e_max = std::max(e_max, stability::mechanical_energy(*sim));
    worst_overlap = std::max(worst_overlap, sim->record().contact_stats.max_overlap_ratio);
    for (const auto& x : sim->state().particles.position)
      for (int k = 0; k < 3; ++k) ASSERT_TRUE(x[k] >= sim->state().box.lo[k] && x[k] <= sim->state().box.hi[k]) << "step " << s;
    if (s == half) at_half = sim->state().particles.position;
    if (s > half) ke_late = std::max(ke_late, stability::kinetic_energy(*sim));
  }
  double creep = 0;
  for (std::size_t i = 0; i < at_half.size(); ++i) creep = std::max(creep, norm(sim->state().particles.position[i] - at_half[i]));
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(sim->state().step, steps);
  EXPECT_LE(e_max, e0 * (1 + 1e-9));
  EXPECT_EQ(sim->record().contact_stats.detection_failures, 0u);
  EXPECT_LT(worst_overlap, 0.05);
  EXPECT_LT(creep, 0.01 * 0.002);
  EXPECT_LT(ke_late, 1e-12);
  RecordProperty("simulated_time_s", std::to_string(sim->state().time));
  RecordProperty("wall_s", std::to_string(wall));
  RecordProperty("creep_m", std::to_string(creep));
  RecordProperty("late_kinetic_energy_J", std::to_string(ke_late));
  std::printf("10^6 steps (dt %.3g s, t = %.3g s) in %.1f s wall; creep %.3g m, late KE %.3g J, worst overlap %.3g\n",
              sim->state().dt, sim->state().time, wall, creep, ke_late, worst_overlap);
}
