// The team governor (parallel/team_governor.hpp) against chunk timings made
// up for the purpose. References: its rules by hand: it starts on every
// thread, measures in windows of kChunkSeconds of wall time, tries one
// thread after kFirstProbeGap windows, takes the faster by more than
// kMargin, and tries the loser again at gaps that double up to kMaxProbeGap.
#include <gtest/gtest.h>

#include <map>

#include "parallel/team_governor.hpp"

using namespace ovoid;

namespace {
// Runs `chunks` chunks whose seconds per step are given per team size;
// returns the steps run on each size.
std::map<int, std::uint64_t> drive(TeamGovernor& g, int chunks, double one, double all) {
  std::map<int, std::uint64_t> steps;
  for (int c = 0; c < chunks; ++c) {
    const int size = g.team_size();
    const std::uint64_t n = g.chunk_steps();
    g.record(n, static_cast<double>(n) * (size == 1 ? one : all));
    steps[size] += n;
  }
  return steps;
}
}  // namespace

TEST(TeamGovernor, StaysOnAllThreadsWhenTheyAreFasterAndTriesOneLessAndLessOften) {
  TeamGovernor g;
  g.reset(2);
  EXPECT_EQ(g.team_size(), 2);
  EXPECT_EQ(g.chunk_steps(), 8u);  // no estimate yet
  const auto steps = drive(g, 400, 1.4e-3, 1.0e-3);
  EXPECT_EQ(g.chosen_size(), 2);
  // Trials at gaps 4, 8, 16, 32, then every 64 windows of kChunkSeconds:
  // about 9 of 400, each about as long in steps as the windows around it.
  const double alone = static_cast<double>(steps.at(1)) / static_cast<double>(steps.at(1) + steps.at(2));
  EXPECT_GT(alone, 0.5 * 9.0 / 400.0);
  EXPECT_LT(alone, 2.0 * 9.0 / 400.0);
  EXPECT_EQ(g.note(), "");  // trials are not a choice
  // A chunk fills a window of kChunkSeconds at 1 ms a step: 40 steps (+1).
  EXPECT_NEAR(static_cast<double>(g.chunk_steps()), 41.0, 1.0);
}

TEST(TeamGovernor, GoesToOneThreadWhenTwoAreSlowerAndBackWhenTheyAreFasterAgain) {
  TeamGovernor g;
  g.reset(2);
  drive(g, 20, 1.0e-3, 1.7e-3);  // a busy machine: one thread 1.7x faster
  EXPECT_EQ(g.chosen_size(), 1);
  EXPECT_NE(g.note().find("ran on one thread"), std::string::npos) << g.note();
  drive(g, 200, 1.0e-3, 1.7e-3);
  EXPECT_EQ(g.chosen_size(), 1);
  drive(g, 80, 1.0e-3, 0.6e-3);  // the machine is free again: within one gap
  EXPECT_EQ(g.chosen_size(), 2);
}

TEST(TeamGovernor, WithinTheMarginKeepsWhatItHas) {
  TeamGovernor g;
  g.reset(2);
  drive(g, 300, 1.0e-3, 1.0e-3 / (1 - 0.5 * TeamGovernor::kMargin));
  EXPECT_EQ(g.chosen_size(), 2);
}

TEST(TeamGovernor, FixedOrOneRangeNeverChunks) {
  TeamGovernor g;
  g.reset(2, 1);
  EXPECT_EQ(g.team_size(), 1);
  EXPECT_EQ(g.chunk_steps(), UINT64_MAX);
  g.reset(1);
  EXPECT_EQ(g.team_size(), 1);
  EXPECT_EQ(g.chunk_steps(), UINT64_MAX);
}
