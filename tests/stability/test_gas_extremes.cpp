// Porosity and grid extremes of the gas coupling (fvm, laminar, di-felice).
//  - Cells (1 mm) smaller than the particles (d 3 mm): a warning names
//    [fluid] smoothing_width; with a 3 x 3 layer of touching spheres on the
//    floor the raw porosity of the cells inside them falls below the floor
//    (near 0): the clamps are counted in summary.json porosity_clamps, a
//    warning names [fluid] porosity_floor, and the run stays finite with the
//    layer at rest. With smoothing_width = 6 mm neither warning and no clamp.
//  - A dilute freeboard (4 particles in a 10 cm column, most cells at
//    porosity 1) with an inlet below the terminal velocity: no warning, the
//    particles settle on the floor, the gas stays finite.
//  - An inlet above the terminal velocity: the elutriation warning names the
//    type, both velocities and [fluid] superficial_velocity, and the
//    particles indeed rise; a ramp warns when it crosses.
#include <gtest/gtest.h>

#include <cmath>

#include "stability_support.hpp"

using namespace ovoid;

namespace {
std::string layer(const std::string& extra_fluid) {
  std::string s = R"([run]
dt = auto
steps = 1500
[domain]
lo = 0,0,0
hi = 0.009,0.009,0.012
[type.glass]
semi_axes = 0.0015,0.0015,0.0015
density = 2500
restitution = 0.3
[contact]
model = hertz-mindlin
[fluid]
model = fvm
cells = 9,9,12
viscosity_model = laminar
superficial_velocity = 0.3
coupling_interval = 10
porosity_samples = 15
)" + extra_fluid + R"(
[drag]
model = di-felice
)";
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      s += "[particle.p" + std::to_string(3 * i + j) + "]\ntype = glass\nposition = " +
           std::to_string(0.0015 + 0.003 * i) + "," + std::to_string(0.0015 + 0.003 * j) + ",0.0015\n";
  return s;
}

std::string column(const std::string& velocity, double end_time) {
  return R"([run]
dt = auto
end_time = )" + std::to_string(end_time) + R"(
seed = 5
[domain]
lo = 0,0,0
hi = 0.01,0.01,0.1
[type.glass]
semi_axes = 0.0005,0.0005,0.0005
density = 2500
restitution = 0.3
[insert.few]
type = glass
count = 4
region_lo = 0,0,0.02
region_hi = 0.01,0.01,0.04
[contact]
model = hertz-mindlin
[fluid]
model = fvm
cells = 1,1,20
viscosity_model = laminar
coupling_interval = 10
superficial_velocity = )" + velocity + R"(
[drag]
model = di-felice
)";
}
}  // namespace

TEST(GasExtremes, CellsSmallerThanParticlesWarnAndPackedCellsAreClampedAndCounted) {
  const auto r = stability::run_text(layer(""));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto& s = r.summary;
  EXPECT_NE(stability::warning_with(s, "[fluid] smoothing_width"), "");
  EXPECT_NE(stability::warning_with(s, "[fluid] porosity_floor"), "");
  EXPECT_GT(s.value("porosity_clamps", 0.0), 0) << s.dump(1);
  EXPECT_EQ(s.value("non_finite", 1), 0);
  EXPECT_TRUE(std::isfinite(s.value("pressure_drop", NAN)));
  EXPECT_LT(s.value("rms_speed", 1.0), 0.01);  // the layer rests: 0.3 m/s does not lift 3 mm glass
  std::printf("cells 1 mm, spheres 3 mm: %g porosity clamps in %d steps; %s\n", s.value("porosity_clamps", 0.0),
              s.value("steps", 0), stability::warning_with(s, "porosity fell").c_str());
}

TEST(GasExtremes, SmoothingWidthRemovesBothWarningsAndTheClamps) {
  const auto r = stability::run_text(layer("smoothing_width = 0.006\n"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(stability::warning_with(r.summary, "smoothing_width"), "");
  EXPECT_EQ(r.summary.value("porosity_clamps", -1.0), 0);
}

TEST(GasExtremes, DiluteFreeboardBelowTerminalVelocitySettlesQuietly) {
  auto sim = stability::build_scene(column("0.5", 0.3));
  const double vt = sim->record().guards.terminal[0].slowest;
  std::printf("1 mm glass: terminal velocity %.4g m/s (di-felice, porosity 1)\n", vt);
  EXPECT_GT(vt, 0.5);
  while (sim->state().time < sim->scene().end_time) sim->advance();
  EXPECT_EQ(sim->record().warnings.size(), 0u) << sim->record().warnings.front();
  EXPECT_NEAR(sim->record().coupling_stats.max_porosity, 1.0, 1e-12);  // the freeboard: empty cells
  sim->compute_monitors();
  EXPECT_TRUE(std::isfinite(sim->record().monitors.find("pressure_drop")->value));
  for (const auto& x : sim->state().particles.position) EXPECT_LT(x.z, 0.002);  // all on the floor
}

TEST(GasExtremes, InletAboveTerminalVelocityWarnsOfElutriationAndParticlesRise) {
  auto probe = stability::build_scene(column("0.5", 0.3));
  const double vt = probe->record().guards.terminal[0].slowest;
  char u[40];
  std::snprintf(u, sizeof u, "%.4g", 1.5 * vt);
  auto sim = stability::build_scene(column(u, 0.1));
  const std::string w = stability::warning_with(*sim, "exceeds the terminal velocity");
  ASSERT_NE(w, "") << "warned at the first coupling";
  for (const char* part : {"type glass", "particles will be carried out", "lower [fluid] superficial_velocity",
                           "close the top"})
    EXPECT_NE(w.find(part), std::string::npos) << part << " in " << w;
  while (sim->state().time < sim->scene().end_time) sim->advance();
  double vz = 0;
  for (const auto& v : sim->state().particles.velocity) vz += v.z / sim->state().particles.size();
  EXPECT_GT(vz, 0) << "the warning is right: they go up";
  EXPECT_EQ(sim->record().warnings.size(), 1u);  // once per type
}

TEST(GasExtremes, RampedInletWarnsWhenItCrossesTheTerminalVelocity) {
  auto probe = stability::build_scene(column("0.5", 0.3));
  const double vt = probe->record().guards.terminal[0].slowest;
  char u[80];
  std::snprintf(u, sizeof u, "0:0, 0.1:%.4g", 2 * vt);  // crosses v_t at t = 0.05 s
  auto sim = stability::build_scene(column(u, 0.08));
  EXPECT_EQ(stability::warning_with(*sim, "terminal velocity"), "");
  while (sim->state().time < sim->scene().end_time) sim->advance();
  const std::string w = stability::warning_with(*sim, "exceeds the terminal velocity");
  ASSERT_NE(w, "");
  const double t = std::stod(w.substr(w.find("at t = ") + 7));
  // Within two fluid steps, plus half the last digit the warning prints (4 digits).
  EXPECT_NEAR(t, 0.05, 2 * sim->state().dt * sim->scene().coupling_interval + 5e-6) << w;
}
