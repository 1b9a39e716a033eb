// bin/ovoid on a small bed: a scene with gas writes the fluidization figures
// into summary.json (and dP/W into series.csv); the same scene without gas
// writes none of them.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "ovoid_testing.hpp"

namespace {
using ovoid::testing::read_file;

// 100 of the seed's plastic ellipsoids in a 40 x 11 mm box, poured onto the
// floor from the whole box; with gas, a plug-flow inlet ramped 0 -> 1.5 m/s
// -> 0 from 0.15 s.
std::string bed(bool gas) {
  std::string s = R"([run]
dt = 3.696e-5
end_time = 0.75
seed = 3

[domain]
lo = 0, 0, 0
hi = 0.04, 0.011, 0.1
walls = x-, x+, y-, y+, z-, z+

[type.plastic]
semi_axes = 0.000841, 0.00275, 0.00275
density = 950

[insert.bed]
type = plastic
count = 100
region_lo = 0, 0, 0
region_hi = 0.04, 0.011, 0.1

[contact]
model = hertz-mindlin

[output.series]
interval = 200

[output.checkpoint]
interval = 1000000
)";
  if (gas)
    s += R"(
[gas]
density = 1.2
viscosity = 1.8e-5

[fluid]
model = plug-flow
cells_z = 18
superficial_velocity = 0.15:0, 0.45:1.5, 0.75:0

[drag]
model = holzer-sommerfeld
)";
  return s;
}

nlohmann::json run(const std::string& name, bool gas, std::string* series = nullptr,
                   const std::vector<std::string>& extra = {}) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-fluidization-" + name);
  const std::string file = ovoid::testing::write_file(dir + "/bed.ini", bed(gas));
  std::vector<std::string> args = {"run", file, "--out", dir + "/out", "--quiet", "--force"};
  args.insert(args.end(), extra.begin(), extra.end());
  const auto r = ovoid::testing::run_ovoid(args);
  EXPECT_EQ(r.status, 0) << r.out << r.err;
  if (series) *series = read_file(dir + "/out/series.csv");
  return nlohmann::json::parse(read_file(dir + "/out/summary.json"));
}
}  // namespace

// W against a hand computation: 100 (950 - 1.2) kg/m^3 x 4/3 pi abc x 9.81
// / (0.04 x 0.011 m^2) with a, b, c = 0.841, 2.75, 2.75 mm: 56.19 Pa.
TEST(FluidizationRun, SceneWithGasHasTheFiguresInSummaryAndSeries) {
  std::string series;
  const nlohmann::json j = run("gas", true, &series);
  ASSERT_TRUE(j.contains("fluidization")) << j.dump(1);
  const nlohmann::json& f = j["fluidization"];
  const double v = 4.0 / 3.0 * M_PI * 0.000841 * 0.00275 * 0.00275;
  const double w = 100 * (950 - 1.2) * v * 9.81 / (0.04 * 0.011);
  EXPECT_NEAR(f["bed_weight_per_area"].get<double>(), w, 1e-9 * w);
  EXPECT_NEAR(j["bed_weight_per_area"].get<double>(), w, 1e-9 * w) << "the monitor, now";
  EXPECT_NEAR(j["pressure_drop_per_weight"].get<double>(), j["pressure_drop"].get<double>() / w, 1e-9);
  EXPECT_NE(f["weight"].get<std::string>().find("rho_g"), std::string::npos) << "says buoyancy is subtracted";
  for (const char* k : {"pressure_drop_per_weight", "floor_area", "samples", "bin_width", "packed", "rising", "falling"})
    EXPECT_TRUE(f.contains(k)) << k;
  // The packed bed: sampled before 0.15 s, when the gas starts.
  EXPECT_LT(f["packed"]["time"].get<double>(), 0.15);
  EXPECT_GT(f["packed"]["porosity"].get<double>(), 0.2);
  EXPECT_LT(f["packed"]["porosity"].get<double>(), 0.7);
  for (const char* b : {"rising", "falling"}) {
    const nlohmann::json& br = f[b];
    EXPECT_TRUE(br.contains("u_mf") || br.contains("u_mf_not_found")) << b;
    ASSERT_TRUE(br.contains("bins")) << b;
    EXPECT_GE(br["bins"].size(), 10u) << b;
    for (const char* k : {"velocity", "pressure_drop_per_weight", "pressure_drop_per_weight_std", "bed_height",
                          "expansion"})
      EXPECT_TRUE(br["bins"][0].contains(k)) << b << " " << k;
  }
  // Fluidized at 1.5 m/s (seed U_mf about 1 m/s): the falling branch's U_mf,
  // also at the top level.
  ASSERT_TRUE(f.contains("u_mf")) << f["falling"].dump(1);
  EXPECT_EQ(f["u_mf"], f["falling"]["u_mf"]);
  EXPECT_GT(f["u_mf"].get<double>(), 0.3);
  EXPECT_LT(f["u_mf"].get<double>(), 1.5);
  EXPECT_NE(series.substr(0, series.find('\n')).find("pressure_drop_per_weight [-]"), std::string::npos);
}

TEST(FluidizationRun, SceneWithoutGasHasNone) {
  const nlohmann::json j = run("dry", false);
  EXPECT_FALSE(j.contains("fluidization"));
  EXPECT_FALSE(j.contains("bed_weight_per_area"));
  EXPECT_FALSE(j.contains("pressure_drop_per_weight"));
}

// A run continued from a checkpoint (step 10000 of 20292, on the rising
// branch) ends with the same fluidization figures as the run straight
// through: the samples are part of the checkpoint, and the sample of the
// checkpoint's own step is taken once.
TEST(FluidizationRun, ContinuedRunHasTheFiguresOfTheWholeRun) {
  const nlohmann::json straight = run("straight", true, nullptr, {"--set", "output.checkpoint.interval=5000"});
  const std::string dir = ovoid::testing::temp_dir("ovoid-fluidization-restart");
  const std::string file = ovoid::testing::write_file(dir + "/bed.ini", bed(true));
  const auto first = ovoid::testing::run_ovoid({"run", file, "--out", dir + "/first", "--quiet", "--set",
                                                "run.end_time=0.3696", "--set", "output.checkpoint.interval=5000"});
  ASSERT_EQ(first.status, 0) << first.err;
  const auto second = ovoid::testing::run_ovoid({"run", file, "--out", dir + "/second", "--quiet", "--restart",
                                                 dir + "/first", "--set", "output.checkpoint.interval=5000"});
  ASSERT_EQ(second.status, 0) << second.err;
  const nlohmann::json continued = nlohmann::json::parse(read_file(dir + "/second/summary.json"));
  ASSERT_TRUE(continued.contains("fluidization"));
  EXPECT_EQ(continued["fluidization"]["samples"], straight["fluidization"]["samples"]);
  EXPECT_EQ(continued["fluidization"]["packed"], straight["fluidization"]["packed"]) << "from before the checkpoint";
  EXPECT_TRUE(continued["fluidization"] == straight["fluidization"])
      << continued["fluidization"].dump(1) << "\n" << straight["fluidization"].dump(1);
}
