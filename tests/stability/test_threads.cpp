// One and two threads give the same contact forces: the contact phase cuts
// the particles into thread ranges, and each thread adds the j sides beyond
// its range through a spill. Reference: the one-thread step from the same
// state (restored from one checkpoint), three steps on; per particle (matched
// by id) the contact count must
// be equal and force and torque equal to round-off (1e-12 of the largest), in
// a poured bed of ellipsoids and spheres with a periodic axis and walls.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <numeric>

#include "stability_support.hpp"

using namespace ovoid;


TEST(Threads, TwoThreadsGiveTheOneThreadContactForces) {
  auto [one, two] = stability::settled_mixed_bed_pair();
  // Three steps: the spills' sums must start from zero at every step, not
  // only after a restore.
  one->advance(3);
  omp_set_num_threads(2);
  two->advance(3);
  omp_set_num_threads(1);
  one->compute_monitors();  // counts each particle's contacts
  two->compute_monitors();
  const ParticleStore& a = one->state().particles;
  const ParticleStore& b = two->state().particles;
  ASSERT_EQ(a.size(), b.size());
  double largest_force = 0, largest_torque = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    largest_force = std::max(largest_force, norm(a.contact_force[i]));
    largest_torque = std::max(largest_torque, norm(a.torque[i]));
  }
  ASSERT_GT(one->record().contact_stats.pair_contacts, 300u);
  EXPECT_EQ(one->record().contact_stats.pair_contacts, two->record().contact_stats.pair_contacts);
  EXPECT_EQ(one->record().contact_stats.wall_contacts, two->record().contact_stats.wall_contacts);
  // Each pair contact counts at both particles, each wall contact at one.
  const std::uint64_t counted = std::accumulate(a.contacts.begin(), a.contacts.end(), std::uint64_t{0});
  EXPECT_EQ(counted, 2 * one->record().contact_stats.pair_contacts + one->record().contact_stats.wall_contacts);
  for (std::size_t i = 0; i < a.size(); ++i) {
    // The two-thread run groups each range's border particles at its ends
    // (a renumbering at its new cut): the same particle, by id.
    const std::size_t k = b.index_of(a.id[i]);
    ASSERT_LT(k, b.size()) << "particle " << a.id[i] << " is missing";
    EXPECT_EQ(a.contacts[i], b.contacts[k]) << i;
    EXPECT_LE(norm(a.contact_force[i] - b.contact_force[k]), 1e-12 * largest_force) << i;
    EXPECT_LE(norm(a.force[i] - b.force[k]), 1e-12 * largest_force) << i;
    EXPECT_LE(norm(a.torque[i] - b.torque[k]), 1e-12 * largest_torque) << i;
  }
}
