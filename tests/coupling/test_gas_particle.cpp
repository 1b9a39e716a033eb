// The coupled gas-particle system against references that do not use the
// coupling code: terminal velocity from the drag law alone, the Ergun
// equation for a fixed bed, and the bed weight for a fluidized bed.
#include <gtest/gtest.h>

#include <cmath>

#include "ovoid_testing.hpp"
#include "scene_helpers.hpp"

using namespace ovoid;

namespace {
std::string settling(const std::string& semi_axes, const std::string& orientation, const std::string& drag,
                     const std::string& fluid) {
  return R"([run]
dt = 2.5e-5
end_time = 5
impact_speed = 0.5
[domain]
lo = 0,0,0
hi = 0.1,0.1,40
walls = none
[type.p]
semi_axes = )" + semi_axes + R"(
density = 1000
[particle.one]
type = p
position = 0.05,0.05,39.5
orientation = )" + orientation + R"(
[contact]
model = hertz-mindlin
[fluid]
coupling_interval = 1
)" + fluid + R"(
[drag]
model = )" + drag + "\n";
}

const char* kPlug = "model = plug-flow\ncells_z = 4\nsuperficial_velocity = 0\n";

double settle_and_compare(const std::string& text, const std::string& drag) {
  auto sim = ovoid::testing::build_scene(text);
  ovoid::testing::run_until(*sim, 5.0);  // about 8 response times v_t / g
  auto law = ovoid::testing::make_plugin<DragLaw>("drag", drag);
  const double expected = ovoid::testing::terminal_speed(*sim, *law, sim->state().particles.porosity[0]);
  const double measured = -sim->state().particles.velocity[0].z;
  return measured / expected - 1;
}
}  // namespace

// Reference: K(v) v = (m - rho_f V) g from the drag law alone; tolerance 1 %.
TEST(Settling, SphereReachesTheDragLawsTerminalVelocity) {
  EXPECT_NEAR(settle_and_compare(settling("0.001,0.001,0.001", "1,0,0,0", "di-felice", kPlug), "di-felice"), 0, 0.01);
}

TEST(Settling, EllipsoidBroadsideAndEdgeOnEachReachTheirOwn) {
  // oblate disc a < b = c; axis a vertical: broadside to the flow
  const std::string disc = "0.0005,0.0015,0.0015";
  const double broadside = settle_and_compare(settling(disc, "1,0,0,0", "holzer-sommerfeld", kPlug), "holzer-sommerfeld");
  // axis a horizontal (rotated 90 degrees about y): edge-on
  const std::string edge_q = "0.70710678118654752,0,0.70710678118654752,0";
  const double edge = settle_and_compare(settling(disc, edge_q, "holzer-sommerfeld", kPlug), "holzer-sommerfeld");
  EXPECT_NEAR(broadside, 0, 0.01);
  EXPECT_NEAR(edge, 0, 0.01);
}

TEST(Settling, SameWithTheFiniteVolumeGas) {
  const std::string fvm = "model = fvm\ncells = 1,1,8\nsuperficial_velocity = 0\nviscosity_model = laminar\n";
  EXPECT_NEAR(settle_and_compare(settling("0.001,0.001,0.001", "1,0,0,0", "di-felice", fvm), "di-felice"), 0, 0.01);
}

namespace {
// 300 glass spheres (d 3 mm) poured into a 15 x 15 mm column, then gas at U.
std::string bed(const std::string& fluid, const std::string& drag, const std::string& velocity,
                const std::string& domain = "") {
  return R"([run]
dt = 4e-5
end_time = 1.2
seed = 3
[domain]
lo = 0,0,0
hi = 0.015,0.015,0.12
)" + domain + R"(
[type.glass]
semi_axes = 0.0015,0.0015,0.0015
density = 2500
restitution = 0.3
[insert.pour]
type = glass
count = 300
region_lo = 0,0,0
region_hi = 0.015,0.015,0.075
[contact]
model = hertz-mindlin
[fluid]
coupling_interval = 5
)" + fluid + "superficial_velocity = " + velocity + R"(
[drag]
model = )" + drag + "\n";
}

// Ergun (1952) for one layer: dp/dz = 150 mu U (1-e)^2 / (e^3 d^2) + 1.75 rho U^2 (1-e) / (e^3 d).
double ergun_gradient(double eps, double U, double d, const GasProperties& g) {
  return 150 * g.viscosity * U * (1 - eps) * (1 - eps) / (eps * eps * eps * d * d) +
         1.75 * g.density * U * U * (1 - eps) / (eps * eps * eps * d);
}

double pressure_drop(const Simulation& sim) { return sim.record().monitors.find("pressure_drop")->value; }
}  // namespace

// Reference: the Ergun equation evaluated independently on the porosity of
// the gas cells, over the inside of the bed (from the first cell above the
// inlet to two cells below the bed surface, where porosity varies gently):
// dp = sum over faces dz (G(eps_k) + G(eps_k+1)) / 2. Tolerance 2 %.
TEST(FixedBed, PressureDropFollowsErgunWithPlugFlowAndFvm) {
  const char* fluids[] = {"model = plug-flow\ncells_z = 24\n",
                          "model = fvm\ncells = 1,1,24\nviscosity_model = laminar\n"};
  for (const char* fluid : fluids) {
    // one poured bed per fluid model, two velocities held in turn
    auto sim = ovoid::testing::build_scene(bed(fluid, "ergun", "0.5:0, 0.55:0.3, 0.8:0.3, 0.85:0.7"));
    // measured while U is held (a ramp adds the gas acceleration term)
    for (const auto& [t, U] : {std::pair{0.75, 0.3}, std::pair{1.1, 0.7}}) {
      ovoid::testing::run_until(*sim, t);
      sim->compute_monitors();
      const CellStore& c = *sim->state().cells;
      int top = 0;  // first cell above the bed
      while (top < c.nz && c.porosity[top] < 0.9) ++top;
      ASSERT_GE(top, 5) << "the bed is too shallow for the test";
      const int k1 = 1, k2 = top - 2;
      double expected = 0;
      for (int k = k1; k < k2; ++k)
        expected += 0.5 * c.spacing.z *
                    (ergun_gradient(c.porosity[k], U, 0.003, sim->scene().gas) + ergun_gradient(c.porosity[k + 1], U, 0.003, sim->scene().gas));
      const double measured = c.pressure[k1] - c.pressure[k2];
      EXPECT_NEAR(measured / expected, 1, 0.02) << fluid << " U = " << U;
      EXPECT_LT(sim->record().monitors.find("rms_speed")->value, 0.01) << "the bed must stay fixed";
    }
  }
}

// Periodic sides: no wall friction to carry part of the bed (Janssen) and no
// slug jammed against a lid, as happens in a column five particles wide.
// Reference: the gas carries the bed's weight less buoyancy,
// W = N m g (1 - rho_f / rho_p), so over a window T the impulse balance is
// mean(dP) A = W + (change of the bed's vertical momentum) / T; tolerance 3 %.
// (Without the momentum term a 0.2 s window of this slugging bed is off by up
// to 8 %, and which way depends on round-off.)
TEST(FluidizedBed, PressureDropPlateauIsTheBedWeight) {
  auto sim = ovoid::testing::build_scene(bed("model = plug-flow\ncells_z = 24\n", "gidaspow", "0.5:0, 0.6:2.2",
                                                 "periodic = x,y\n"));
  ovoid::testing::run_until(*sim, 0.5);
  sim->compute_monitors();
  const double packed_height = sim->record().monitors.find("bed_height")->value;
  ovoid::testing::run_until(*sim, 0.8);
  const ParticleType& t = sim->state().particles.types[0];
  auto momentum_z = [&] {
    double pz = 0;
    for (std::size_t i = 0; i < sim->state().particles.size(); ++i) pz += t.mass * sim->state().particles.velocity[i].z;
    return pz;
  };
  const double t0 = sim->state().time, pz0 = momentum_z();
  double sum = 0;
  int n = 0;
  while (sim->state().time < 1.4) {
    sim->advance();
    if (sim->state().step % 25 == 0) {
      sim->compute_monitors();
      sum += pressure_drop(*sim);
      ++n;
    }
  }
  const double area = 0.015 * 0.015;
  const double weight = 300 * t.mass * 9.81 * (1 - sim->scene().gas.density / t.density) / area;
  const double momentum_rate = (momentum_z() - pz0) / (sim->state().time - t0) / area;  // Pa
  EXPECT_NEAR((sum / n - momentum_rate) / weight, 1, 0.03);
  sim->compute_monitors();
  EXPECT_GT(sim->record().monitors.find("bed_height")->value, packed_height) << "the bed must have expanded";
  EXPECT_GT(sim->record().monitors.find("rms_speed")->value, 0.02) << "the particles must be moving";
}

namespace {
// A settled bed of 150 glass beads, then 150 more released at rest above it
// while gas flows at U = 0.2 m/s (below minimum fluidization).
std::string batched_pour(const std::string& fluid) {
  return R"([run]
dt = 4e-5
end_time = 1
seed = 5
[domain]
lo = 0,0,0
hi = 0.015,0.015,0.12
[type.glass]
semi_axes = 0.0015,0.0015,0.0015
density = 2500
restitution = 0.3
[insert.first]
type = glass
count = 150
region_lo = 0,0,0
region_hi = 0.015,0.015,0.05
[insert.second]
type = glass
count = 150
region_lo = 0,0,0.06
region_hi = 0.015,0.015,0.11
velocity = 0,0,0
velocity_spread = 0
time = 0.3
[contact]
model = hertz-mindlin
[fluid]
coupling_interval = 5
superficial_velocity = 0.2
)" + fluid + R"(
[drag]
model = ergun
)";
}

// Gas volume flux eps u_z through layer k, mean over the layer (m/s).
double layer_flux(const CellStore& c, int k) {
  double q = 0;
  for (int j = 0; j < c.ny; ++j)
    for (int i = 0; i < c.nx; ++i) {
      const std::size_t P = c.index(i, j, k);
      q += c.porosity[P] * c.gas_velocity[P].z;
    }
  return q / (c.nx * c.ny);
}
}  // namespace

// Particles inserted mid-run appear without displacing gas. Reference:
// continuity with the solid at rest, so the gas volume flux through every
// layer above the new particles stays the inlet's U = 0.2 m/s; tolerance
// 0.02 m/s (the released beads start to fall, which pushes a little gas up).
// Were the insertion taken as solid flowing in within one fluid step
// (3.2 mm^3 x 150 in 2e-4 s), the layers above would carry several m/s.
TEST(Insertion, NewParticlesDisplaceNoGas) {
  const char* fluids[] = {"model = plug-flow\ncells_z = 24\n",
                          "model = fvm\ncells = 1,1,24\nviscosity_model = k-epsilon\n"};
  for (const char* fluid : fluids) {
    auto sim = ovoid::testing::build_scene(batched_pour(fluid));
    ovoid::testing::run_until(*sim, 0.3 + 12 * sim->state().dt);  // two fluid steps after the second batch
    ASSERT_EQ(sim->state().particles.size(), 300u) << fluid;
    const CellStore& c = *sim->state().cells;
    for (int k = c.nz - 2; k < c.nz; ++k) EXPECT_NEAR(layer_flux(c, k), 0.2, 0.02) << fluid << " layer " << k;
    ovoid::testing::run_until(*sim, 0.6);  // the second batch lands and settles, gas on throughout
    sim->compute_monitors();
    const Figure* mb = sim->record().monitors.find("mass_balance_error");
    ASSERT_NE(mb, nullptr) << fluid;
    EXPECT_LT(mb->value, 1e-3) << fluid;
    for (int k = c.nz - 2; k < c.nz; ++k) EXPECT_NEAR(layer_flux(c, k), 0.2, 0.02) << fluid << " layer " << k;
  }
}
