// Runs on several MPI ranks against the same scene on one rank: the
// reference is the one-rank run of the same probe (ranks_probe.cpp), which
// is today's kernel unchanged. Pairs across a rank boundary are computed on
// both ranks from the same copies, so the runs differ only by the order in
// which forces are summed: positions agree to round-off grown over the
// steps (tolerance 1e-9 m, half a millionth of a diameter); a ghost, a
// contact's history or a migrant lost would move a particle by far more.
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "ovoid_testing.hpp"

namespace {

std::string scene(const std::string& name) { return std::string(OVOID_RANKS_SCENES) + "/" + name; }

struct Outcome {
  int status = -1;
  std::string log;
  nlohmann::json out;
};

// The command through the shell, its output into a file; `ranks` 0: no mpirun.
Outcome run(int ranks, const std::string& program, const std::string& args, const std::string& json = "") {
  static const bool env_set = [] {
    if (geteuid() == 0) {  // Open MPI refuses root without these
      setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
      setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
    }
    setenv("OMPI_MCA_rmaps_base_oversubscribe", "1", 1);  // 4 ranks on a 2-core machine
    return true;
  }();
  (void)env_set;
  const std::string dir = ovoid::testing::temp_dir("ranks");
  const std::string log = dir + "/log.txt";
  std::ostringstream cmd;
  cmd << "timeout 300 ";
  if (ranks > 0) cmd << OVOID_MPIEXEC << " " << OVOID_MPIEXEC_NUMPROC_FLAG << " " << ranks << " ";
  cmd << program << " " << args << " > " << log << " 2>&1";
  Outcome r;
  const int raw = std::system(cmd.str().c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.log = ovoid::testing::read_file(log);
  if (!json.empty()) {
    std::ifstream in(json);
    if (in) in >> r.out;
  }
  return r;
}

Outcome probe(int ranks, const std::string& file, int steps, const std::string& extra = "") {
  const std::string json = ovoid::testing::temp_dir("probe") + "/out.json";
  return run(ranks, OVOID_RANKS_PROBE, scene(file) + " " + std::to_string(steps) + " " + json + " " + extra, json);
}

// Largest distance between the same particle's positions in two runs.
double largest_shift(const nlohmann::json& a, const nlohmann::json& b) {
  double worst = 0;
  for (auto it = a.begin(); it != a.end(); ++it) {
    if (!b.contains(it.key())) return INFINITY;
    const auto& x = it.value();
    const auto& y = b[it.key()];
    const double d = std::hypot(x[0].get<double>() - y[0].get<double>(), x[1].get<double>() - y[1].get<double>(),
                                x[2].get<double>() - y[2].get<double>());
    worst = std::max(worst, d);
  }
  return worst;
}

void expect_agreement(const Outcome& one, const Outcome& many, double tolerance_m) {
  ASSERT_EQ(many.status, 0) << many.log;
  EXPECT_EQ(many.out["census_mismatches"], 0) << "a step lost or doubled a particle";
  EXPECT_EQ(many.out["census"], one.out["census"]);
  EXPECT_EQ(many.out["particles"].size(), one.out["particles"].size());
  EXPECT_EQ(many.out["contacts"], one.out["contacts"]);
  EXPECT_EQ(many.out["wall_contacts"], one.out["wall_contacts"]);
  EXPECT_LT(largest_shift(one.out["particles"], many.out["particles"]), tolerance_m);
  // the monitors are totals over the ranks (round-off of the sums' order)
  for (const char* m : {"kinetic_energy", "bed_height", "porosity"}) {
    ASSERT_EQ(many.out.contains(m), one.out.contains(m)) << m;
    if (!one.out.contains(m)) continue;
    const double a = one.out[m].get<double>(), b = many.out[m].get<double>();
    EXPECT_NEAR(b, a, 1e-9 * std::abs(a)) << m;
  }
}

TEST(Ranks, PouredBedAgreesWithOneRankOnTwoToFourRanks) {
  const int steps = 200;
  const Outcome one = probe(0, "bed.ini", steps);
  ASSERT_EQ(one.status, 0) << one.log;
  ASSERT_EQ(one.out["census"][0], 600);
  EXPECT_GT(one.out["contacts"].get<double>(), 50);  // a bed, not a dilute cloud
  for (int ranks = 2; ranks <= 4; ++ranks) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    const Outcome many = probe(ranks, "bed.ini", steps);
    expect_agreement(one, many, 1e-9);
    EXPECT_EQ(many.out["ranks"], ranks);
  }
}

TEST(Ranks, PeriodicBedAgreesWithOneRank) {
  const int steps = 300;
  const Outcome one = probe(0, "periodic-bed.ini", steps);
  ASSERT_EQ(one.status, 0) << one.log;
  for (int ranks : {2, 3}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    expect_agreement(one, probe(ranks, "periodic-bed.ini", steps), 1e-9);
  }
}

TEST(Ranks, EllipsoidBedAgreesWithOneRank) {
  const int steps = 800;
  const Outcome one = probe(0, "ellipsoids.ini", steps);
  ASSERT_EQ(one.status, 0) << one.log;
  EXPECT_GT(one.out["contacts"].get<double>(), 20);
  for (int ranks : {2, 4}) {
    SCOPED_TRACE(std::to_string(ranks) + " ranks");
    expect_agreement(one, probe(ranks, "ellipsoids.ini", steps), 1e-9);
  }
}

// The driver rolls on the floor, to and fro across the cut (x = x0 + A sin
// 2 pi t / T, A = 1 mm, T = 0.2 s: after a few ms of spin-up it rolls
// without sliding, so its tangential spring holds the force): the spring
// (the wall contact's history) must go with it to the other rank, so the
// contact force along x is the one-rank force at every step. Without the
// migrants' history it is off by 1e-4 of its largest value, without any
// wall history by most of it.
TEST(Ranks, ParticleDrivenAcrossTheCutKeepsItsTangentialForce) {
  const int steps = 22000;  // 1.1 periods: two crossings
  const std::string drive = "--drive 0 0.001 0.2";
  const Outcome one = probe(0, "driven.ini", steps, drive);
  ASSERT_EQ(one.status, 0) << one.log;
  const Outcome two = probe(2, "driven.ini", steps, drive);
  ASSERT_EQ(two.status, 0) << two.log;
  const auto& owner = two.out["owner"];
  int changes = 0;
  for (std::size_t s = 1; s < owner.size(); ++s) changes += owner[s] != owner[s - 1];
  EXPECT_GE(changes, 2) << "the driver did not cross between the ranks";
  const auto& f1 = one.out["force_x"];
  const auto& f2 = two.out["force_x"];
  ASSERT_EQ(f1.size(), f2.size());
  double largest = 0, worst = 0;
  for (std::size_t s = 0; s < f1.size(); ++s) {
    largest = std::max(largest, std::abs(f1[s].get<double>()));
    worst = std::max(worst, std::abs(f1[s].get<double>() - f2[s].get<double>()));
  }
  // what spins the sphere up: I dw/dt / R = 0.4 m A (2 pi / T)^2, m = 1.05e-5 kg
  const double mass = 2500 * M_PI / 6 * 8e-9, omega = 2 * M_PI / 0.2;
  EXPECT_GT(largest, 0.4 * mass * 0.001 * omega * omega);
  EXPECT_LT(worst, 1e-6 * largest);
  EXPECT_EQ(two.out["census_mismatches"], 0);
}

TEST(Ranks, RanksLeftWithoutParticlesRunOn) {
  const int steps = 1500;
  const Outcome one = probe(0, "column.ini", steps);
  ASSERT_EQ(one.status, 0) << one.log;
  const Outcome four = probe(4, "column.ini", steps);
  expect_agreement(one, four, 1e-9);
  int empty = 0;
  for (const auto& n : four.out["owned_per_rank"]) empty += n.get<double>() == 0;
  EXPECT_GE(empty, 1) << four.out["owned_per_rank"].dump();
  // the falling particles leave the cuts behind: recut, and migrants sent
  // on over several bricks in one build
  EXPECT_GE(four.out["recuts"].get<int>(), 1);
  double migrated = 0;
  for (const auto& n : four.out["migrated"]) migrated += n.get<double>();
  EXPECT_GE(migrated, 6);
}

TEST(Ranks, MoreRanksThanBricksEndsEveryRankWithStatus2) {
  const std::string out = ovoid::testing::temp_dir("bricks") + "/out";
  const Outcome r = run(4, ovoid::testing::ovoid_binary(), "run " + scene("small-box.ini") + " --out " + out + " --quiet");
  EXPECT_EQ(r.status, 2) << r.log;
  std::size_t said = 0;
  for (std::size_t at = r.log.find("do not fit"); at != std::string::npos; at = r.log.find("do not fit", at + 1)) ++said;
  EXPECT_EQ(said, 4u) << r.log;  // every rank ends with the message
  EXPECT_NE(r.log.find("1 x 1 x 2 bricks"), std::string::npos) << r.log;
}

TEST(Ranks, FailureOnOneRankEndsEveryRank) {
  const Outcome r = probe(2, "bed.ini", 100, "--fail 1 20");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.status, 124) << "timed out: a rank hung";
  ASSERT_TRUE(r.out.contains("rank_failure")) << r.log;
  EXPECT_NE(r.out["rank_failure"].get<std::string>().find("rank 1 failed"), std::string::npos);
  EXPECT_EQ(r.out["failure_step"], 20);  // ended in the step after the failure
}

// The overlap guard of ovoid run stops the rank whose contacts overlap too
// far; the other rank ends at its next exchange, and rank 0 writes the
// summary of a failed run.
TEST(Ranks, GuardOnOneRankEndsOvoidRunOnEveryRank) {
  const std::string out = ovoid::testing::temp_dir("guard") + "/out";
  const Outcome r = run(2, ovoid::testing::ovoid_binary(),
                        "run " + scene("bed.ini") + " --set run.overlap_stop_ratio=0.02 --out " + out + " --quiet");
  EXPECT_EQ(r.status, 1) << r.log;
  EXPECT_NE(r.log.find("an overlap reached"), std::string::npos) << r.log;
  const nlohmann::json summary = nlohmann::json::parse(ovoid::testing::read_file(out + "/summary.json"));
  EXPECT_EQ(summary["status"].get<std::string>().rfind("error: ", 0), 0u) << summary["status"];
  EXPECT_EQ(summary["ranks"]["count"], 2);
}

TEST(Ranks, GasScenesAreRefusedOnSeveralRanks) {
  const std::string out = ovoid::testing::temp_dir("gas") + "/out";
  const Outcome r = run(2, ovoid::testing::ovoid_binary(),
                    "run " + ovoid::testing::source_dir() + "/sims/quick/fluidize-plastic.ini --out " + out + " --quiet");
  EXPECT_EQ(r.status, 2) << r.log;
  EXPECT_NE(r.log.find("[fluid]: a scene with gas runs on one rank only"), std::string::npos) << r.log;
}

#ifdef OVOID_KSP_PROBE
// The fvm's pressure-correction equation (a bed-like 12 x 10 x 16 grid, an
// outlet at the top) by KSP CG + BoomerAMG over the DMDA's ranks. Reference:
// Eigen's sparse Cholesky of the same matrix on one process; the KSP
// solution must match it within 1e-6 of its largest value, with a relative
// residual below 1e-8, on 1 and on 4 ranks, and 4 ranks must each own cells.
TEST(Ranks, PressureSolveOnOneAndFourRanksMatchesTheDirectSolve) {
  for (int ranks : {1, 4}) {
    const std::string json = ovoid::testing::temp_dir("ksp") + "/out.json";
    const Outcome r = run(ranks, OVOID_KSP_PROBE, json, json);
    ASSERT_EQ(r.status, 0) << r.log;
    ASSERT_EQ(r.out.value("ranks", 0), ranks) << r.log;
    EXPECT_LT(r.out["difference"].get<double>(), 1e-6) << r.out.dump();
    EXPECT_LT(r.out["residual"].get<double>(), 1e-8) << r.out.dump();
    double cells = 0;
    for (const auto& n : r.out["cells_per_rank"]) {
      EXPECT_GT(n.get<double>(), 0) << r.out.dump();
      cells += n.get<double>();
    }
    EXPECT_NEAR(cells, 12 * 10 * 16, 12 * 10 * 16 * 0.01) << r.out.dump();  // a cell's p' may be exactly 0
    EXPECT_LT(r.out["iterations"].get<int>(), 30) << r.out.dump();
    RecordProperty("iterations_on_" + std::to_string(ranks), r.out["iterations"].get<int>());
  }
}
#endif

}  // namespace
