// Particle <-> cell coupling: solid volume and momentum are conserved between
// the phases (to round-off), and the porosity counts a particle's volume in
// the cells where it lies.
#include <gtest/gtest.h>
#include <omp.h>

#include <memory>
#include <random>

#include "ovoid/drag.hpp"
#include "ovoid_testing.hpp"
#include "sim/coupling.hpp"

using namespace ovoid;

namespace {
struct Scene {
  ParticleStore p;
  CellStore cells{4, 1, 5, {0, 0, 0}, {0.04, 0.01, 0.05}};
  GasProperties gas;
  Scene() {
    p.types.push_back(ParticleType::make("disc", 0.001, 0.003, 0.003, 950));
    p.types.push_back(ParticleType::make("ball", 0.002, 0.002, 0.002, 2500));
    p.enable_fluid();
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 1);
    for (int i = 0; i < 200; ++i) {
      // centres at least a bounding radius inside the box: all volume counted
      const Vec3 x{0.003 + 0.034 * u(rng), 0.003 + 0.004 * u(rng), 0.003 + 0.044 * u(rng)};
      const Quat q = normalized(Quat{u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5});
      p.add(i % 2, x, q, {u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5});
    }
  }
};
}  // namespace

TEST(Coupling, SolidVolumeInCellsEqualsParticleVolume) {
  Scene s;
  Coupling c;
  c.configure(3, 0.01, 0.0);
  auto drag = ovoid::testing::make_plugin<DragLaw>("drag", "di-felice");
  CouplingStats stats;
  c.particles_to_cells(s.p, s.cells, *drag, s.gas, stats);
  double particles = 0, cells = 0;
  for (std::size_t i = 0; i < s.p.size(); ++i) particles += s.p.type_of(i).volume;
  for (double f : s.cells.solid_fraction_raw) cells += f * s.cells.cell_volume;
  EXPECT_NEAR(cells, particles, 1e-12 * particles);  // reference: sum of 4/3 pi abc
}

TEST(Coupling, SmoothingKeepsTheSolidVolume) {
  Scene s;
  Coupling c;
  c.configure(3, 0.01, 0.012);  // wider than a cell
  auto drag = ovoid::testing::make_plugin<DragLaw>("drag", "di-felice");
  CouplingStats stats;
  c.particles_to_cells(s.p, s.cells, *drag, s.gas, stats);
  double raw = 0, smoothed = 0, peak_raw = 0, peak = 0;
  for (std::size_t k = 0; k < s.cells.size(); ++k) {
    raw += s.cells.solid_fraction_raw[k];
    smoothed += 1 - s.cells.porosity[k];
    peak_raw = std::max(peak_raw, s.cells.solid_fraction_raw[k]);
    peak = std::max(peak, 1 - s.cells.porosity[k]);
  }
  EXPECT_NEAR(smoothed, raw, 1e-12 * raw);
  EXPECT_LT(peak, peak_raw);  // it does smooth
}

TEST(Coupling, DragMomentumLostByTheGasIsGainedByTheParticles) {
  Scene s;
  Coupling c;
  c.configure(3, 0.01, 0.0);
  auto drag = ovoid::testing::make_plugin<DragLaw>("drag", "di-felice");
  CouplingStats stats;
  // any gas field: what the solver returns does not matter for the identity
  for (std::size_t k = 0; k < s.cells.size(); ++k) s.cells.gas_velocity[k] = {0.1 * k, -0.3, 0.5 + 0.2 * (k % 3)};
  c.particles_to_cells(s.p, s.cells, *drag, s.gas, stats);
  for (std::size_t k = 0; k < s.cells.size(); ++k) s.cells.gas_velocity[k] = {0.2 * (k % 4), 0.1, 1.0 - 0.1 * k};
  c.cells_to_particles(s.p, s.cells);
  Vec3 on_particles, from_gas;
  for (std::size_t i = 0; i < s.p.size(); ++i)
    on_particles += s.p.drag_coefficient[i] * (s.p.gas_velocity[i] - s.p.velocity[i]);
  for (std::size_t k = 0; k < s.cells.size(); ++k)
    from_gas += s.cells.cell_volume * (s.cells.drag_beta[k] * s.cells.gas_velocity[k] - s.cells.drag_solid_momentum[k]);
  const double scale = norm(on_particles);
  ASSERT_GT(scale, 0);
  EXPECT_NEAR(on_particles.x, from_gas.x, 1e-12 * scale);
  EXPECT_NEAR(on_particles.y, from_gas.y, 1e-12 * scale);
  EXPECT_NEAR(on_particles.z, from_gas.z, 1e-12 * scale);
}

TEST(Coupling, ParticleAcrossACellFaceIsSplitByVolume) {
  ParticleStore p;
  p.types.push_back(ParticleType::make("ball", 0.004, 0.004, 0.004, 1000));
  p.enable_fluid();
  CellStore cells(2, 1, 1, {0, 0, 0}, {0.02, 0.01, 0.01});
  p.add(0, {0.01, 0.005, 0.005});  // centred on the face between the two cells
  Coupling c;
  c.configure(6, 0.01, 0.0);
  auto drag = ovoid::testing::make_plugin<DragLaw>("drag", "di-felice");
  CouplingStats stats;
  c.particles_to_cells(p, cells, *drag, GasProperties{}, stats);
  // reference: by symmetry half the sphere in each cell
  EXPECT_NEAR(cells.solid_fraction_raw[0], cells.solid_fraction_raw[1], 1e-12);
  EXPECT_NEAR(cells.solid_fraction_raw[0] * cells.cell_volume, 0.5 * p.types[0].volume, 1e-12 * p.types[0].volume);
}

// The couple phase over two particle ranges (two threads): each range sums
// into cells of its own and the sums are added in range order, so two runs
// on the same cut agree bit for bit, and they agree with the one-range loop
// (the reference: the plain sum over all particles) to round-off. A range
// left out or counted twice would be off by its share, ~50 %.
TEST(Coupling, TwoRangesRepeatBitForBitAndMatchOneRange) {
  const auto couple = [](int threads) {
    omp_set_num_threads(threads);
    Executor executor;
    executor.ranges().balance(200, nullptr, nullptr, threads);
    auto s = std::make_unique<Scene>();
    for (std::size_t k = 0; k < s->cells.size(); ++k) s->cells.gas_velocity[k] = {0.1 * k, -0.3, 0.5 + 0.2 * (k % 3)};
    Coupling c;
    c.configure(3, 0.01, 0.012);
    auto drag = ovoid::testing::make_plugin<DragLaw>("drag", "di-felice");
    CouplingStats stats;
    executor.run([&](Team& team) {
      c.particles_to_cells(s->p, s->cells, *drag, s->gas, stats, team);
      c.cells_to_particles(s->p, s->cells, team);
    });
    EXPECT_EQ(executor.ranges().count(), threads);
    EXPECT_GT(executor.ranges().end(0), 0u);
    omp_set_num_threads(1);
    return s;
  };
  const auto a = couple(1), b = couple(2), b2 = couple(2);
  double beta_total = 0;
  for (std::size_t k = 0; k < a->cells.size(); ++k) beta_total += a->cells.drag_beta[k];
  ASSERT_GT(beta_total, 0);
  for (std::size_t k = 0; k < a->cells.size(); ++k) {
    EXPECT_EQ(b->cells.drag_beta[k], b2->cells.drag_beta[k]) << "cell " << k;
    EXPECT_EQ(b->cells.porosity[k], b2->cells.porosity[k]) << "cell " << k;
    EXPECT_EQ(b->cells.drag_solid_momentum[k].z, b2->cells.drag_solid_momentum[k].z) << "cell " << k;
    EXPECT_NEAR(b->cells.drag_beta[k], a->cells.drag_beta[k], 1e-12 * beta_total) << "cell " << k;
    EXPECT_NEAR(b->cells.porosity[k], a->cells.porosity[k], 1e-12) << "cell " << k;
    EXPECT_NEAR(b->cells.solid_fraction_raw[k], a->cells.solid_fraction_raw[k], 1e-12) << "cell " << k;
  }
  for (std::size_t i = 0; i < a->p.size(); ++i) {
    EXPECT_EQ(b->p.drag_coefficient[i], b2->p.drag_coefficient[i]) << "particle " << i;
    EXPECT_NEAR(b->p.drag_coefficient[i], a->p.drag_coefficient[i], 1e-10 * a->p.drag_coefficient[i]) << "particle " << i;
    EXPECT_NEAR(b->p.gas_velocity[i].z, a->p.gas_velocity[i].z, 1e-12) << "particle " << i;
  }
}
