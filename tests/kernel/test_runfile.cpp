// Run-file validation: every bad input is an InputError that names the file,
// the section, the key and what is accepted.
#include <gtest/gtest.h>

#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "sim/simulation.hpp"

using namespace ovoid;

namespace {
const char* kGood = R"([run]
dt = 1e-5
end_time = 0.001
[domain]
lo = 0,0,0
hi = 0.05,0.05,0.05
[type.glass]
semi_axes = 0.002,0.002,0.002
density = 2500
[particle.one]
type = glass
position = 0.025,0.025,0.01
[contact]
model = hertz-mindlin
)";

std::string file_with(const std::string& text) {
  return ovoid::testing::write_file(ovoid::testing::temp_dir("runfile") + "/scene.ini", text);
}

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  PluginRegistry r({ovoid::testing::plugin_dir()});
  try {
    const RawRunFile f = read_run_file(file_with(text), sets);
    Simulation::build(f, r, RunOptions{});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string replace(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}
}  // namespace

TEST(RunFile, GoodFileBuilds) { EXPECT_EQ(error_of(kGood), ""); }

TEST(RunFile, UnknownKeyNamesSectionKeyAndSuggests) {
  const std::string e = error_of(replace(kGood, "density = 2500", "densty = 2500"));
  EXPECT_NE(e.find("scene.ini [type.glass] densty"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'density'"), std::string::npos) << e;
}

TEST(RunFile, UnknownPluginKeyIsAnErrorToo) {
  const std::string e = error_of(std::string(kGood) + "damping_ratio = 0.2\n");
  EXPECT_NE(e.find("[contact] damping_ratio"), std::string::npos) << e;
  EXPECT_NE(e.find("hertz-mindlin"), std::string::npos) << e;
}

TEST(RunFile, UnknownPluginSuggestsNearest) {
  const std::string e = error_of(replace(kGood, "model = hertz-mindlin", "model = hertz-mindlen"));
  EXPECT_NE(e.find("[contact] model"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean 'hertz-mindlin'"), std::string::npos) << e;
}

TEST(RunFile, BadValueSaysWhatIsAccepted) {
  const std::string e = error_of(replace(kGood, "density = 2500", "density = -3"));
  EXPECT_NE(e.find("[type.glass] density = -3"), std::string::npos) << e;
  EXPECT_NE(e.find("in [0.001, 100000] (kg/m^3)"), std::string::npos) << e;  // the declared bounds
}

TEST(RunFile, MissingRequiredKey) {
  const std::string e = error_of(replace(kGood, "density = 2500\n", ""));
  EXPECT_NE(e.find("[type.glass] density: missing"), std::string::npos) << e;
}

TEST(RunFile, UnknownSectionSuggests) {
  const std::string e = error_of(replace(kGood, "[domain]", "[domian]"));
  EXPECT_NE(e.find("[domian]: unknown section"), std::string::npos) << e;
  EXPECT_NE(e.find("did you mean [domain]"), std::string::npos) << e;
}

TEST(RunFile, DuplicateKeyIsAnError) {
  const std::string e = error_of(replace(kGood, "density = 2500", "density = 2500\ndensity = 2600"));
  EXPECT_NE(e.find("given twice"), std::string::npos) << e;
}

TEST(RunFile, SetOverridesAndIsValidatedTheSameWay) {
  EXPECT_EQ(error_of(kGood, {"run.dt=2e-6"}), "");
  const std::string e = error_of(kGood, {"run.dt=-1"});
  EXPECT_NE(e.find("[run] dt (from --set) = -1"), std::string::npos) << e;
  const std::string typo = error_of(kGood, {"run.dtt=1e-6"});
  EXPECT_NE(typo.find("did you mean 'dt'"), std::string::npos) << typo;
  PluginRegistry r({ovoid::testing::plugin_dir()});
  const RawRunFile f = read_run_file(file_with(kGood), {"run.dt=2e-6"});
  EXPECT_DOUBLE_EQ(Simulation::build(f, r, RunOptions{})->state().dt, 2e-6);
}

TEST(RunFile, DragWithoutGasIsRefusedNotIgnored) {
  const std::string e = error_of(std::string(kGood) + "[drag]\nmodel = ergun\n");
  EXPECT_NE(e.find("[drag]"), std::string::npos) << e;
  EXPECT_NE(e.find("no gas"), std::string::npos) << e;
}

TEST(RunFile, TypeNeedsExactlyOneSizeDefinition) {
  const std::string e = error_of(replace(kGood, "semi_axes = 0.002,0.002,0.002", "semi_axes = 0.002,0.002,0.002\nd_v = 0.004"));
  EXPECT_NE(e.find("exactly one"), std::string::npos) << e;
}

TEST(RunFile, DtAboveTheContactLimitIsRefused) {
  const std::string e = error_of(replace(kGood, "dt = 1e-5", "dt = 1e-2"));
  EXPECT_NE(e.find("[run] dt"), std::string::npos) << e;
  EXPECT_NE(e.find("above the stable limit"), std::string::npos) << e;
}

TEST(RunFile, AutoDtComesFromTheContactModel) {
  PluginRegistry r({ovoid::testing::plugin_dir()});
  const RawRunFile f = read_run_file(file_with(replace(kGood, "dt = 1e-5", "dt = auto")), {});
  auto sim = Simulation::build(f, r, RunOptions{});
  EXPECT_GT(sim->state().dt, 0);
  EXPECT_NE(sim->scene().dt_reason.find("auto"), std::string::npos);
}

// 5000 spheres of r = 2 mm in a 5 cm cube: their bounding spheres would fill
// 5000 x 4/3 pi (2 mm)^3 / (5 cm)^3 = 1.34 of it, above the 0.384 at which
// random sequential insertion jams: refused when the scene is built, before
// any attempt to place them.
TEST(RunFile, InsertionRegionTooSmallForTheCount) {
  const std::string e = error_of(replace(kGood, "[particle.one]\ntype = glass\nposition = 0.025,0.025,0.01\n",
                                         "[insert.pour]\ntype = glass\ncount = 5000\nregion_lo = 0,0,0\n"
                                         "region_hi = 0.05,0.05,0.05\n"));
  EXPECT_NE(e.find("[insert.pour] count = 5000: the particles' bounding spheres would fill 1.34 of the region"),
            std::string::npos) << e;
}
