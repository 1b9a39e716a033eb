// Contact materials in the run file: [type.NAME] takes the contact model's
// declared keys (checked against the model's own bounds), [walls] and
// [wall.FACE] its wall keys. Every bad input is an InputError naming the
// file, section and key and what is accepted.
#include <gtest/gtest.h>

#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "sim/simulation.hpp"

using namespace ovoid;

namespace {
const char* kScene = R"([run]
dt = auto
end_time = 0.001
[domain]
lo = 0,0,0
hi = 0.05,0.05,0.05
walls = z-, z+
[type.glass]
semi_axes = 0.002,0.002,0.002
density = 2500
youngs_modulus = 1e8
[particle.one]
type = glass
position = 0.025,0.025,0.01
[contact]
model = hertz-mindlin
)";

std::string error_of(const std::string& text, const std::vector<std::string>& sets = {}) {
  PluginRegistry r({ovoid::testing::plugin_dir()});
  const std::string file =
      ovoid::testing::write_file(ovoid::testing::temp_dir("materials") + "/scene.ini", text);
  try {
    Simulation::build(read_run_file(file, sets), r, RunOptions{});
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

const std::string kLinear = replace(replace(kScene, "youngs_modulus = 1e8\n", "restitution = 0.7\n"),
                                    "model = hertz-mindlin", "model = linear-spring-dashpot\nnormal_stiffness = 1e4");
}  // namespace

TEST(Materials, TypeKeysAreTheModels) {
  EXPECT_EQ(error_of(kScene), "");
  EXPECT_EQ(error_of(kLinear), "");
  // linear-spring-dashpot reads no E: the key is unknown, and the message
  // lists what the model does read.
  const std::string e = error_of(kLinear, {"type.glass.youngs_modulus=1e8"});
  EXPECT_NE(e.find("scene.ini [type.glass] youngs_modulus"), std::string::npos) << e;
  EXPECT_NE(e.find("linear-spring-dashpot"), std::string::npos) << e;
  EXPECT_NE(e.find("restitution"), std::string::npos) << e;
}

TEST(Materials, OneBoundPerValueTheModels) {
  // hertz-mindlin: nu in (-1, 0.5], e in [0.001, 1]; linear-spring-dashpot: e in (0, 1].
  EXPECT_EQ(error_of(kScene, {"type.glass.poisson_ratio=0.5"}), "");
  EXPECT_EQ(error_of(kScene, {"type.glass.poisson_ratio=-0.5"}), "");
  const std::string nu = error_of(kScene, {"type.glass.poisson_ratio=0.6"});
  EXPECT_NE(nu.find("[type.glass] poisson_ratio (from --set) = 0.6"), std::string::npos) << nu;
  EXPECT_NE(nu.find("(-1, 0.5]"), std::string::npos) << nu;
  EXPECT_EQ(error_of(kScene, {"type.glass.restitution=0.005"}), "");
  EXPECT_NE(error_of(kScene, {"type.glass.restitution=0.0005"}).find("[0.001, 1]"), std::string::npos);
  EXPECT_EQ(error_of(kLinear, {"type.glass.restitution=0.0005"}), "");
  EXPECT_NE(error_of(kLinear, {"type.glass.restitution=0"}).find("(0, 1]"), std::string::npos);
  const std::string both = error_of(kScene, {"type.glass.rolling_friction=1e-5", "type.glass.rolling_friction_dv=0.01"});
  EXPECT_NE(both.find("[type.glass]"), std::string::npos) << both;
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
}

TEST(Materials, WallSections) {
  EXPECT_EQ(error_of(std::string(kScene) + "[walls]\nrigid = true\n[wall.z+]\nrigid = false\nfriction = 0.1\n"), "");
  const std::string key = error_of(std::string(kScene) + "[walls]\nfricton = 0.1\n");
  EXPECT_NE(key.find("scene.ini [walls] fricton"), std::string::npos) << key;
  EXPECT_NE(key.find("did you mean 'friction'"), std::string::npos) << key;
  const std::string face = error_of(std::string(kScene) + "[wall.x-]\nfriction = 0.1\n");
  EXPECT_NE(face.find("[wall.x-]"), std::string::npos) << face;
  EXPECT_NE(face.find("walls ([domain] walls): z-, z+"), std::string::npos) << face;
  const std::string rigid = error_of(std::string(kScene) + "[wall.z-]\nrigid = true\nyoungs_modulus = 2e11\n");
  EXPECT_NE(rigid.find("scene.ini [wall.z-] (wall z-) rigid = true takes no youngs_modulus"), std::string::npos)
      << rigid;
  const std::string bound = error_of(std::string(kScene) + "[walls]\nrestitution = 1.5\n");
  EXPECT_NE(bound.find("[walls] restitution = 1.5"), std::string::npos) << bound;
  // linear-spring-dashpot has no E and so no rigid walls.
  const std::string linear = error_of(kLinear + "[walls]\nrigid = true\n");
  EXPECT_NE(linear.find("[walls] rigid"), std::string::npos) << linear;
}

TEST(Materials, RigidWallShortensTheContactAndTheTimeStep) {
  // Hertz contact time t_c ~ (m*^2 / (R* E*^2 v))^(1/5). On the default wall
  // (the particle's own material, E* = E/(2 (1 - nu^2)), m* = m, R* = R, at
  // the impact speed v) it is 4^(1/5) times the pair's (m* = m/2, R* = R/2,
  // the same E*, at 2 v); a rigid wall (E* = E/(1 - nu^2)) takes 2^(-2/5) of
  // the default wall's. With the walls' restitution 0.2 (150 steps per
  // contact to meet it, against the pairs' 50 at 0.5) the wall contact sets
  // dt = auto, so the rigid scene's dt is 2^(-2/5) of the default's.
  PluginRegistry r({ovoid::testing::plugin_dir()});
  const std::string dir = ovoid::testing::temp_dir("materials");
  auto dt_of = [&](const std::string& text) {
    const std::string file = ovoid::testing::write_file(dir + "/dt.ini", text);
    return Simulation::build(read_run_file(file, {}), r, RunOptions{})->state().dt;
  };
  const std::string lossy_walls = std::string(kScene) + "[walls]\nrestitution = 0.2\n";
  const double soft = dt_of(lossy_walls), rigid = dt_of(lossy_walls + "rigid = true\n");
  EXPECT_NEAR(rigid / soft, std::pow(2.0, -0.4), 1e-9);
}

TEST(Materials, DeclaredByThePluginAndDescribed) {
  PluginRegistry r({ovoid::testing::plugin_dir()});
  auto names = [](const MaterialKeys& keys) {
    std::string all;
    for (const auto& k : keys) all += k.spec.name + (k.for_types ? "" : "(walls)") + " ";
    return all;
  };
  EXPECT_EQ(names(r.require("contact", "hertz-mindlin", "test").material),
            "youngs_modulus poisson_ratio rigid(walls) friction rolling_friction rolling_friction_dv restitution ");
  EXPECT_EQ(names(r.require("contact", "linear-spring-dashpot", "test").material),
            "friction rolling_friction rolling_friction_dv restitution ");
  EXPECT_TRUE(r.require("fluid", "none", "test").material.empty());
  const auto d = ovoid::testing::run_ovoid({"describe", "hertz-mindlin"});
  EXPECT_EQ(d.status, 0);
  EXPECT_NE(d.out.find("material keys (in [type.NAME]"), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("(-1, 0.5]"), std::string::npos) << d.out;
  EXPECT_NE(d.out.find("mixing: "), std::string::npos) << d.out;
}
