// [run] thread_balance = measured: the thread ranges are recut by each
// thread's measured speed (ThreadRanges::set_speeds, speeds_for_even_time,
// Simulation::rebalance_by_time). References: the speeds and cuts by hand
// (exact); for a recut in the middle of a run, the one-thread steps from the
// same state (restored from one checkpoint): per particle the same contact
// count and force and torque equal to round-off (1e-12 of the largest), as in
// test_threads. A recut that dropped the deferred step's spills would miss
// whole contact forces.
#include <gtest/gtest.h>
#include <omp.h>


#include "sim/thread_ranges.hpp"
#include "stability_support.hpp"

using namespace ovoid;

namespace {
double share_of_first(const ThreadRanges& ranges) { return ranges.work_shares().front(); }

// Per particle the same contact count, and force and torque to 1e-12 of the largest.
void expect_same_forces(Simulation& one, Simulation& two) {
  one.compute_monitors();
  two.compute_monitors();
  const ParticleStore& a = one.particles;
  const ParticleStore& b = two.particles;
  ASSERT_EQ(a.size(), b.size());
  double largest_force = 0, largest_torque = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    largest_force = std::max(largest_force, norm(a.contact_force[i]));
    largest_torque = std::max(largest_torque, norm(a.torque[i]));
  }
  ASSERT_GT(one.contact_stats.pair_contacts, 300u);
  EXPECT_EQ(one.contact_stats.pair_contacts, two.contact_stats.pair_contacts);
  for (std::size_t i = 0; i < a.size(); ++i) {
    const std::size_t k = b.index_of(a.id[i]);  // the runs may number the particles apart
    ASSERT_LT(k, b.size()) << "particle " << a.id[i] << " is missing";
    EXPECT_EQ(a.contacts[i], b.contacts[k]) << i;
    EXPECT_LE(norm(a.contact_force[i] - b.contact_force[k]), 1e-12 * largest_force) << i;
    EXPECT_LE(norm(a.force[i] - b.force[k]), 1e-12 * largest_force) << i;
    EXPECT_LE(norm(a.torque[i] - b.torque[k]), 1e-12 * largest_torque) << i;
  }
}
}  // namespace

TEST(MeasuredBalance, SpeedsAreWorkPerBusySecondWhenTheSlowestThreadWaitsLonger) {
  // 300 and 100 units done in 3 s and 2 s: speeds 100 and 50 units/s. On a
  // cut of 300 and 100 the threads take 3 s and 2 s; cut by speed, each
  // would take 400 / 150 = 2.67 s, 11 % less than 3 s.
  const auto speeds = speeds_for_even_time({300, 100}, {300.0, 100.0}, {3.0, 2.0}, 0.01);
  ASSERT_TRUE(speeds.has_value());
  EXPECT_DOUBLE_EQ((*speeds)[0], 100.0);
  EXPECT_DOUBLE_EQ((*speeds)[1], 50.0);
  // The same speeds, learnt on that cut, judge another: on 200 and 200 the
  // slow thread would take 4 s against an even 2.67 s.
  EXPECT_TRUE(speeds_for_even_time({200, 200}, {300.0, 100.0}, {3.0, 2.0}, 0.01).has_value());
  // Already cut by speed (267 and 133 units): within the tolerance.
  EXPECT_FALSE(speeds_for_even_time({267, 133}, {300.0, 100.0}, {3.0, 2.0}, 0.01).has_value());
  // Within the tolerance: 2.02 s against an even 2.01 s is 0.5 % longer.
  EXPECT_FALSE(speeds_for_even_time({200, 200}, {200.0, 200.0}, {2.0, 2.02}, 0.01).has_value());
  EXPECT_TRUE(speeds_for_even_time({200, 200}, {200.0, 200.0}, {2.0, 2.1}, 0.01).has_value());
  // Nothing to learn from a thread without work or time.
  EXPECT_FALSE(speeds_for_even_time({200, 200}, {200.0, 0.0}, {2.0, 1.0}, 0.01).has_value());
  EXPECT_FALSE(speeds_for_even_time({200, 200}, {200.0, 200.0}, {2.0, 0.0}, 0.01).has_value());
}

TEST(MeasuredBalance, TheCutGivesEachThreadWorkInProportionToItsSpeed) {
  ThreadRanges ranges;
  ranges.balance(1000, nullptr, nullptr, 2);  // 4 units a particle
  EXPECT_EQ(ranges.end(0), 500u);
  ranges.set_speeds({3.0, 1.0});
  ranges.balance(1000, nullptr, nullptr, 2);
  EXPECT_EQ(ranges.end(0), 750u);
  EXPECT_EQ(ranges.work()[0], 3000u);
  EXPECT_EQ(ranges.work()[1], 1000u);
  ranges.balance(1000, nullptr, nullptr, 3);  // speeds for another thread count: equal shares
  EXPECT_EQ(ranges.end(0), 334u);
  EXPECT_EQ(ranges.end(1), 667u);
}

TEST(MeasuredBalance, ARecutInTheMiddleOfARunKeepsTheOneThreadContactForces) {
  auto [one, two] = stability::settled_mixed_bed_pair();
  omp_set_num_threads(2);
  two->step_once();  // its tail deferred, its spills pending on the cut of equal shares
  const double equal_share = share_of_first(two->thread_ranges());
  two->set_thread_speeds({3.0, 1.0});
  EXPECT_NEAR(equal_share, 0.5, 0.02);
  EXPECT_NEAR(share_of_first(two->thread_ranges()), 0.75, 0.02);
  two->advance(2);
  omp_set_num_threads(1);
  one->advance(3);
  expect_same_forces(*one, *two);
}

TEST(MeasuredBalance, RunsWithTimedRecutsKeepThePhysicsToRoundOff) {
  // Recuts come from timings here, so how many is not fixed; every one of
  // them must leave the forces as the one-thread steps have them, to
  // round-off grown over 600 steps (1e-6 of the largest force; a lost
  // contact force is of order one).
  auto [one, two] = stability::settled_mixed_bed_pair();
  two->balance_by_time = true;
  omp_set_num_threads(2);
  two->advance(600);
  omp_set_num_threads(1);
  one->advance(600);
  one->compute_monitors();
  two->compute_monitors();
  double largest = 0, worst = 0;
  for (std::size_t i = 0; i < one->particles.size(); ++i) {
    const std::size_t k = two->particles.index_of(one->particles.id[i]);
    ASSERT_LT(k, two->particles.size());
    largest = std::max(largest, norm(one->particles.contact_force[i]));
    worst = std::max(worst, norm(one->particles.contact_force[i] - two->particles.contact_force[k]));
  }
  std::printf("measured recuts %llu; largest contact-force difference %.3g of the largest force\n",
              static_cast<unsigned long long>(two->measured_recuts), worst / largest);
  EXPECT_LE(worst, 1e-6 * largest);
}

TEST(MeasuredBalance, TheSummaryReportsTheModeAndABadModeNamesTheChoices) {
  const auto measured = stability::run_text(stability::kPouredMixedBed, {"run.thread_balance=measured", "run.steps=50"});
  ASSERT_EQ(measured.status, 0) << measured.err;
  EXPECT_EQ(measured.summary["thread_balance"], "measured");
  ASSERT_TRUE(measured.summary.contains("thread_work_shares"));
  double total = 0;
  for (const auto& s : measured.summary["thread_work_shares"]) total += s.get<double>();
  EXPECT_NEAR(total, 1.0, 1e-12);
  EXPECT_EQ(stability::warning_with(measured.summary, "thread_balance"), "");
  const auto bad = stability::run_text(stability::kPouredMixedBed, {"run.thread_balance=fast", "run.steps=50"});
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("thread_balance"), std::string::npos) << bad.err;
  EXPECT_NE(bad.err.find("measured"), std::string::npos) << bad.err;
}

TEST(MeasuredBalance, AGasSceneWarnsThatItHasNoEffect) {
  // A column of gas through a few grains: the steps couple to the gas, so
  // none is a plain step and nothing is timed.
  const auto gas = stability::run_text(R"([run]
dt = 2e-5
steps = 20
thread_balance = measured
[domain]
lo = 0,0,0
hi = 0.01,0.01,0.04
[type.grain]
semi_axes = 0.001,0.001,0.001
density = 1000
[insert.grains]
type = grain
count = 10
region_lo = 0,0,0
region_hi = 0.01,0.01,0.02
[contact]
model = hertz-mindlin
[fluid]
model = plug-flow
cells_z = 8
superficial_velocity = 0.1
[drag]
model = di-felice
)");
  ASSERT_EQ(gas.status, 0) << gas.err;
  EXPECT_NE(stability::warning_with(gas.summary, "thread_balance = measured has no effect"), "") << gas.summary.dump();
}
