// The ovoid command as a user runs it: exit statuses, messages, summary.json,
// the phase plan and the output-folder rules.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "ovoid_testing.hpp"

using namespace ovoid::testing;

namespace {
const std::string kScene = two_glass_spheres();

std::string scene(const std::string& extra = "") {
  return write_file(temp_dir("cli") + "/scene.ini", std::string(kScene) + extra);
}
}  // namespace

TEST(Cli, RunWritesSummaryWithTheDocumentedFields) {
  const std::string out = temp_dir("cli-out") + "/o";
  const auto r = run_ovoid({"run", scene(), "--out", out, "--quiet"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(out + "/summary.json"));
  EXPECT_EQ(j["status"], "completed");
  EXPECT_EQ(j["steps"], 1000);  // 0.002 s / 2e-6 s
  EXPECT_NEAR(j["time"].get<double>(), 0.002, 1e-12);
  EXPECT_EQ(j["particles"], 2);
  EXPECT_GT(j["wall_seconds"].get<double>(), 0);
  EXPECT_GT(j["particle_steps_per_second"].get<double>(), 0);
  EXPECT_TRUE(j["phases"].contains("contact"));
  EXPECT_FALSE(j["phases"].contains("fluid"));  // no gas: the phase is left out
  EXPECT_EQ(j["plugins"]["contact"][0], "hertz-mindlin");
  EXPECT_TRUE(j.contains("warnings"));
}

TEST(Cli, CheckPrintsThePlanAndWhatIsLeftOut) {
  const auto r = run_ovoid({"check", scene()});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("contact  <- contact plugin hertz-mindlin"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("left out"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("couple, fluid, fluid_forces"), std::string::npos) << r.out;
  EXPECT_EQ(r.out.find("  couple  <-"), std::string::npos) << r.out;
}

TEST(Cli, NonEmptyOutputFolderIsRefusedUnlessForced) {
  const std::string out = temp_dir("cli-out");
  write_file(out + "/keep.txt", "earlier results");
  const auto refused = run_ovoid({"run", scene(), "--out", out, "--quiet"});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  const auto forced = run_ovoid({"run", scene(), "--out", out, "--quiet", "--force"});
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_EQ(read_file(out + "/keep.txt"), "earlier results");
}

TEST(Cli, BadRunFileIsExitTwoWithTheKeyNamed) {
  const auto r = run_ovoid({"run", scene("[gas]\ndensity = 1.2\n"), "--out", temp_dir("cli-out") + "/o"});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("[gas]"), std::string::npos) << r.err;
  const auto missing = run_ovoid({"check", "/nonexistent/run.ini"});
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("no such run file"), std::string::npos) << missing.err;
}

TEST(Cli, SetOverridesAFileValue) {
  const std::string out = temp_dir("cli-out") + "/o";
  const auto r = run_ovoid({"run", scene(), "--out", out, "--quiet", "--set", "run.end_time=0.001"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(out + "/summary.json"));
  EXPECT_EQ(j["steps"], 500);
}

TEST(Cli, UnknownOptionAndCommandAreExitTwo) {
  EXPECT_EQ(run_ovoid({"run", scene(), "--frobnicate"}).status, 2);
  EXPECT_EQ(run_ovoid({"frobnicate"}).status, 2);
  EXPECT_EQ(run_ovoid({"--version"}).status, 0);
  EXPECT_EQ(run_ovoid({"run", "--help"}).status, 0);
}

TEST(Cli, FailureDuringARunIsExitOneAndKeepsWhatWasWritten) {
  // Far faster than the declared impact speed: the overlap guard stops the run.
  const std::string text = std::string(kScene) + "";
  std::string s = text;
  s.replace(s.find("position = 0.025,0.025,0.0065"), 29, "position = 0.025,0.025,0.0065\nvelocity = 0,0,-400");
  s.replace(s.find("end_time = 0.002"), 16, "end_time = 0.002\nimpact_speed = 0.1");
  const std::string dir = temp_dir("cli-out");
  const std::string file = write_file(dir + "/fast.ini", s + "[output.series]\ninterval = 10\n");
  const std::string out = dir + "/o";
  const auto r = run_ovoid({"run", file, "--out", out, "--quiet"});
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("overlap"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(read_file(out + "/summary.json"));
  EXPECT_NE(j["status"].get<std::string>().find("error"), std::string::npos);
  EXPECT_NE(read_file(out + "/series.csv").find("time"), std::string::npos);
}

TEST(Cli, DescribeListsDeclaredParameters) {
  const auto r = run_ovoid({"describe", "hertz-mindlin", "--json"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["kind"], "contact");
  ASSERT_FALSE(j["parameters"].empty());
  for (const auto& p : j["parameters"]) {
    EXPECT_FALSE(p["doc"].get<std::string>().empty()) << p["name"];
    EXPECT_TRUE(p.contains("unit"));
  }
  EXPECT_EQ(run_ovoid({"describe", "hertz-mindlun"}).status, 2);
  EXPECT_EQ(run_ovoid({"describe", "kernel"}).status, 0);
}

TEST(Cli, TimeAveragesOfTheMonitorsFromAGivenTime) {
  const std::string out = temp_dir("cli-out") + "/o";
  const auto r = run_ovoid({"run", scene(), "--out", out, "--quiet", "--set", "run.average_from=0.001",
                            "--set", "run.average_interval=100"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(read_file(out + "/summary.json"));
  // steps 500, 600, ..., 1000 of 2e-6 s: six samples from t = 0.001 s
  EXPECT_EQ(j["mean_samples"], 6);
  EXPECT_DOUBLE_EQ(j["mean"]["particles"].get<double>(), 2.0);
  EXPECT_GT(j["mean"]["kinetic_energy"].get<double>(), 0.0);
}
