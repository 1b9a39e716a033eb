// The executor runs a region's ranges on one thread per range, or on one
// thread for all of them when that is faster (parallel/team_governor.hpp).
// The ranges and their spills are the same either way, so the state must
// be the same bit for bit (tolerance 0). Reference: the scene on two ranges
// and two threads throughout. Checked: one thread throughout, sizes that
// change every few hundred steps, and the governor's own choice; a poured
// bed of ellipsoids and spheres, and a gas scene with insertions.
#include <gtest/gtest.h>

#include <omp.h>

#include "stability_support.hpp"

using namespace ovoid;

namespace {
// Ellipsoids poured into a blown gas, coupled every step (the couple
// phase's sums over the ranges run in every region).
const char* kGasPour = R"([run]
dt = 3.696e-5
end_time = 1
seed = 5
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
count = 120
region_lo = 0, 0, 0.003
region_hi = 0.03, 0.033, 0.09
velocity = 0, 0, -0.5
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
[drag]
model = holzer-sommerfeld
)";

// `steps` steps on two ranges, in pieces of `piece` steps whose team size
// is sizes[k % sizes.size()] (0: the governor's choice).
std::unique_ptr<Simulation> run_in_pieces(const char* text, std::uint64_t steps, std::uint64_t piece,
                                          const std::vector<int>& sizes) {
  auto sim = stability::build_scene(text);
  omp_set_num_threads(2);
  for (std::uint64_t done = 0, k = 0; done < steps; done += piece, ++k) {
    sim->fix_team_size(sizes[k % sizes.size()]);
    sim->advance(std::min(piece, steps - done));
  }
  omp_set_num_threads(1);
  return sim;
}

void expect_same_for_any_team(const char* text, std::uint64_t steps) {
  const auto reference = run_in_pieces(text, steps, steps, {2});
  ASSERT_EQ(reference->particle_ranges().count(), 2);
  EXPECT_GT(reference->record().contact_stats.pair_contacts, 20u);
  for (const auto& sizes : std::vector<std::vector<int>>{{1}, {1, 2}, {2, 1, 1}, {0}}) {
    const auto other = run_in_pieces(text, steps, 250, sizes);
    stability::expect_same_state(*reference, *other);
    EXPECT_EQ(reference->record().contact_stats.pair_contacts, other->record().contact_stats.pair_contacts);
    EXPECT_EQ(reference->state().neighbours.builds, other->state().neighbours.builds);
    if (reference->state().cells) {
      EXPECT_TRUE(stability::same_bits(reference->state().cells->drag_beta, other->state().cells->drag_beta));
      EXPECT_TRUE(stability::same_bits(reference->state().cells->pressure, other->state().cells->pressure));
    }
  }
}
}  // namespace

TEST(TeamSizes, PouredBedSameStateOnOneThreadOrTwo) { expect_same_for_any_team(stability::kPouredMixedBed, 6000); }

TEST(TeamSizes, GasSceneSameStateOnOneThreadOrTwo) { expect_same_for_any_team(kGasPour, 1500); }
