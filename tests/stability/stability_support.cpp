#include "stability_support.hpp"

#include <algorithm>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include <omp.h>

#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"

namespace ovoid::stability {

const char* const kPouredMixedBed = R"([run]
dt = 2e-5
steps = 1500
seed = 3
[domain]
lo = 0,0,0
hi = 0.03,0.02,0.06
periodic = x
walls = y-, y+, z-
[type.grain]
semi_axes = 0.0025,0.0012,0.0012
density = 1000
youngs_modulus = 1e7
rolling_friction_dv = 0.01
[type.ball]
semi_axes = 0.0015,0.0015,0.0015
density = 1000
youngs_modulus = 1e7
[insert.grains]
type = grain
count = 60
region_lo = 0,0,0
region_hi = 0.03,0.02,0.03
velocity_spread = 0.5
[insert.balls]
type = ball
count = 40
region_lo = 0,0,0.03
region_hi = 0.03,0.02,0.06
velocity_spread = 0.5
time = 0.01
[contact]
model = hertz-mindlin
)";

const char* const kSettledMixedBed = R"([run]
dt = 2e-5
end_time = 1
seed = 3
[domain]
lo = 0,0,0
hi = 0.04,0.02,0.1
periodic = x
walls = y-, y+, z-
[type.grain]
semi_axes = 0.0025,0.0012,0.0012
density = 1000
youngs_modulus = 1e7
rolling_friction_dv = 0.01
[type.ball]
semi_axes = 0.0015,0.0015,0.0015
density = 1000
youngs_modulus = 1e7
[insert.grains]
type = grain
count = 180
region_lo = 0,0,0
region_hi = 0.04,0.02,0.07
velocity_spread = 0.2
[insert.balls]
type = ball
count = 120
region_lo = 0,0,0
region_hi = 0.04,0.02,0.07
velocity_spread = 0.2
[contact]
model = hertz-mindlin
)";

const std::string& settled_mixed_bed_state() {
  static const std::string state = [] {
    auto sim = build_scene(kSettledMixedBed);
    sim->advance(12000);
    std::ostringstream out;
    sim->save(out);
    return out.str();
  }();
  return state;
}

std::pair<std::unique_ptr<Simulation>, std::unique_ptr<Simulation>> settled_mixed_bed_pair() {
  auto one = build_scene(kSettledMixedBed);
  auto two = build_scene(kSettledMixedBed);
  std::istringstream state(settled_mixed_bed_state());
  one->restore(state);
  state.seekg(0);
  two->restore(state);
  return {std::move(one), std::move(two)};
}

void expect_same_state(const Simulation& a, const Simulation& b) {
  ASSERT_EQ(a.state().step, b.state().step);
  ASSERT_EQ(a.state().particles.size(), b.state().particles.size());
  EXPECT_TRUE(same_bits(a.state().particles.position, b.state().particles.position));
  EXPECT_TRUE(same_bits(a.state().particles.velocity, b.state().particles.velocity));
  EXPECT_TRUE(same_bits(a.state().particles.angular_velocity, b.state().particles.angular_velocity));
  EXPECT_TRUE(same_bits(a.state().particles.orientation, b.state().particles.orientation));
}

std::unique_ptr<Simulation> build_scene(const std::string& text) {
  static PluginRegistry* registry = new PluginRegistry({ovoid::testing::plugin_dir()});
  omp_set_num_threads(1);
  const std::string file = ovoid::testing::write_file(ovoid::testing::temp_dir("stab") + "/scene.ini", text);
  auto sim = Simulation::build(read_run_file(file, {}), *registry, RunOptions{});
  sim->initial_forces();
  return sim;
}

double kinetic_energy(const Simulation& sim) {
  const ParticleStore& p = sim.state().particles;
  double ke = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const ParticleType& t = p.types[p.type[i]];
    const Vec3 wb = rotate_inverse(p.orientation[i], p.angular_velocity[i]);
    ke += 0.5 * t.mass * norm2(p.velocity[i]) +
          0.5 * (t.inertia.x * wb.x * wb.x + t.inertia.y * wb.y * wb.y + t.inertia.z * wb.z * wb.z);
  }
  return ke;
}

double mechanical_energy(const Simulation& sim) {
  const ParticleStore& p = sim.state().particles;
  double e = kinetic_energy(sim);
  for (std::size_t i = 0; i < p.size(); ++i)
    e -= p.types[p.type[i]].mass * dot(sim.scene().gravity, p.position[i] - sim.state().box.lo);
  return e;
}

RunResult run_text(const std::string& text, const std::vector<std::string>& sets) {
  const std::string dir = ovoid::testing::temp_dir("stabrun");
  const std::string file = ovoid::testing::write_file(dir + "/scene.ini", text);
  std::vector<std::string> args = {"run", file, "--out", dir + "/out", "--quiet"};
  for (const auto& s : sets) { args.push_back("--set"); args.push_back(s); }
  const auto r = ovoid::testing::run_ovoid(args);
  RunResult out;
  out.status = r.status;
  out.err = r.err;
  std::ifstream in(dir + "/out/summary.json");
  if (in) in >> out.summary;
  return out;
}

std::string warning_with(const nlohmann::json& summary, const std::string& part) {
  if (!summary.contains("warning_messages")) return "";
  for (const auto& w : summary["warning_messages"])
    if (w.get<std::string>().find(part) != std::string::npos) return w.get<std::string>();
  return "";
}

std::string warning_with(const Simulation& sim, const std::string& part) {
  for (const auto& w : sim.record().warnings)
    if (w.find(part) != std::string::npos) return w;
  return "";
}

}  // namespace ovoid::stability
