// Particles that leave the domain through an open face are removed and
// counted, and the gas never sees them again (docs/stability.md).
//  - A gas column whose inlet (50 m/s) is far above the particles' terminal
//    velocity and whose top is open: every particle is blown out, counted in
//    summary.json particles_removed, named in a warning; the cells are empty
//    again (porosity 1 everywhere) and the pressure drop is that of an empty
//    column (below 1 % of the bed's weight per area while it was there).
//  - Particles alone: one particle shot up through an open top while a pile
//    of three rests on the floor (one in the groove of two): it is removed
//    at the next list build, and the pile goes on exactly as in the same
//    scene without the shot particle (positions to 1e-12 m, the same pairs
//    with the same tangential history).
#include <gtest/gtest.h>

#include <cmath>

#include "stability_support.hpp"

using namespace ovoid;

namespace {
std::string blown_column(const std::string& walls, bool with_bed = true) {
  const std::string bed = with_bed ? "[insert.bed]\ntype = glass\ncount = 60\nregion_lo = 0,0,0\nregion_hi = 0.02,0.02,0.03\n" : "";
  return R"([run]
dt = auto
end_time = 0.3
seed = 3
[domain]
lo = 0,0,0
hi = 0.02,0.02,0.06
walls = )" + walls + R"(
[type.glass]
semi_axes = 0.001,0.001,0.001
density = 2500
restitution = 0.3
)" + bed + R"([contact]
model = hertz-mindlin
[fluid]
model = fvm
cells = 2,2,6
viscosity_model = laminar
coupling_interval = 10
superficial_velocity = 50
[drag]
model = di-felice
)";
}

std::string pair_on_floor(bool with_shot) {
  std::string s = R"([run]
dt = 2e-6
steps = 4000
[domain]
lo = 0,0,0
hi = 0.02,0.02,0.02
walls = x-,x+,y-,y+,z-
[type.glass]
semi_axes = 0.001,0.001,0.001
density = 2500
restitution = 0.5
friction = 0.5
[contact]
model = hertz-mindlin
[particle.a]
type = glass
position = 0.009,0.01,0.001
[particle.b]
type = glass
position = 0.011,0.01,0.001
[particle.c]
type = glass
position = 0.01,0.01,0.0027320508
)";
  if (with_shot) s += "[particle.shot]\ntype = glass\nposition = 0.01,0.01,0.015\nvelocity = 0,0,3\n";
  return s;
}
}  // namespace

TEST(Outflow, ParticlesBlownThroughAnOpenTopAreRemovedAndTheGasForgetsThem) {
  const auto r = stability::run_text(blown_column("x-,x+,y-,y+,z-"));
  ASSERT_EQ(r.status, 0) << r.err;
  const auto& s = r.summary;
  EXPECT_EQ(s.value("status", ""), "completed");
  EXPECT_EQ(s.value("particles", -1), 0) << s.dump(1);
  EXPECT_EQ(s.value("particles_removed", -1), 60);
  const std::string w = stability::warning_with(s, "left the domain through an open face");
  EXPECT_NE(w.find("through z+"), std::string::npos) << w;
  EXPECT_NE(w.find("[domain] walls"), std::string::npos) << w;
  // The reference: the same column that never held particles. The
  // tolerance, 1 % of the 60 particles' weight per area (the pressure drop
  // they held up), would miss no particle the gas still felt.
  const auto empty = stability::run_text(blown_column("x-,x+,y-,y+,z-", false));
  ASSERT_EQ(empty.status, 0) << empty.err;
  const double m = 2500 * 4.0 / 3 * M_PI * 1e-9, weight_per_area = 60 * m * 9.81 / (0.02 * 0.02);
  EXPECT_NEAR(s.value("pressure_drop", 1e9), empty.summary.value("pressure_drop", 0.0), 0.01 * weight_per_area);
  // Every cell is empty again: no particle outside the box is clamped into one.
  auto sim = stability::build_scene(blown_column("x-,x+,y-,y+,z-"));
  while (sim->state().time < sim->scene().end_time) sim->advance(100);
  ASSERT_EQ(sim->state().particles.size(), 0u);
  sim->advance(10);  // a couple phase after the last removal
  for (double porosity : sim->state().cells->porosity) EXPECT_EQ(porosity, 1.0);
  EXPECT_EQ(s.value("non_finite", 1), 0);
}

TEST(Outflow, WithTheTopClosedNoParticleIsRemoved) {
  const auto r = stability::run_text(blown_column("x-,x+,y-,y+,z-,z+"), {"run.end_time=0.05"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.summary.value("particles", -1), 60);
  EXPECT_EQ(r.summary.value("particles_removed", -1), 0);
  EXPECT_EQ(stability::warning_with(r.summary, "open face"), "");
}

TEST(Outflow, AShotParticleLeavesAndTheRestingPairGoesOnAsWithoutIt) {
  auto with = stability::build_scene(pair_on_floor(true));
  auto without = stability::build_scene(pair_on_floor(false));
  ASSERT_EQ(with->state().dt, without->state().dt);
  with->advance(4000);
  without->advance(4000);
  ASSERT_EQ(with->state().particles.size(), 3u) << "the shot particle left through z+";
  EXPECT_EQ(with->state().particles.added(), 4u);
  EXPECT_NE(stability::warning_with(*with, "1 through z+"), "");
  for (std::uint64_t id : {0u, 1u, 2u}) {
    const std::size_t i = with->state().particles.index_of(id), j = without->state().particles.index_of(id);
    ASSERT_LT(i, with->state().particles.size());
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(with->state().particles.position[i][k], without->state().particles.position[j][k], 1e-12);
      EXPECT_NEAR(with->state().particles.velocity[i][k], without->state().particles.velocity[j][k], 1e-9);
    }
  }
  // The pile's three contacts lasted through the removal, with their history.
  ASSERT_EQ(with->state().neighbours.pairs(), 3u);
  ASSERT_EQ(without->state().neighbours.pairs(), 3u);
  double largest = 0;
  for (double h : without->state().neighbours.history) largest = std::max(largest, std::fabs(h));
  EXPECT_GT(largest, 0) << "a tangential history to carry";
  auto history_of = [](const Simulation& s, std::uint64_t a, std::uint64_t b) {
    const auto& nl = s.state().neighbours;
    const std::size_t i = s.state().particles.index_of(std::min(a, b)), j = s.state().particles.index_of(std::max(a, b));
    for (std::uint32_t k = nl.first[i]; k < nl.first[i + 1]; ++k)
      if (nl.partner[k] == j)
        return std::vector<double>(nl.history.begin() + k * nl.width, nl.history.begin() + (k + 1) * nl.width);
    return std::vector<double>{};
  };
  for (auto [a, b] : {std::pair<int, int>{0, 1}, {0, 2}, {1, 2}}) {
    const auto hw = history_of(*with, a, b), ho = history_of(*without, a, b);
    ASSERT_EQ(hw.size(), ho.size());
    ASSERT_FALSE(hw.empty()) << a << "-" << b;
    for (std::size_t k = 0; k < hw.size(); ++k) EXPECT_NEAR(hw[k], ho[k], 1e-12 + 1e-9 * std::fabs(ho[k]));
  }
}
