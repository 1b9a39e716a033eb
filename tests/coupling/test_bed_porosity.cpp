// The bed porosity of summary.json (sim/bed_porosity.hpp).
//  - Lattice (analytic): a simple cubic lattice of touching spheres, and the
//    seed's oblate ellipsoids flat in their 1.682 x 5.5 x 5.5 mm boxes (as in
//    sims/verify/fixed-bed-lattice-ergun.ini), both periodic sideways: every
//    body fills pi/6 of its box, so eps = 1 - pi/6 = 0.4763984 whatever the
//    region's faces cut. Tolerance 0.5 %. The former 7^3-point count read
//    0.4542 on the ellipsoid bed.
//  - The ellipsoid lattice in regions whose faces cut its layers anywhere:
//    1 - pi/6 to round-off.
//  - Random poured bed (independent computation): 600 oblate ellipsoids poured
//    into a 30 x 33 mm box, periodic sideways, with a plug-flow column of
//    2.5 mm layers at rest (porosity_samples = 7). A region of whole layers
//    with hard faces against the cells' volume average, and the summary's bed
//    porosity against the layers weighted by its window, each within 1 %.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include "scene_helpers.hpp"
#include "sim/bed_porosity.hpp"

using namespace ovoid;

namespace {
const double kLattice = 1 - M_PI / 6;

// nx x nx x nz bodies with semi-axes (a, b, c) in the body frame, turned by q,
// on a lattice of world spacing (sx, sy, sz), sides periodic.
std::string lattice(int nx, int nz, Vec3 axes, Vec3 spacing, const char* q) {
  char buf[800];
  std::snprintf(buf, sizeof buf, R"([run]
dt = 1e-6
steps = 1
gravity = 0,0,0
[domain]
lo = 0,0,0
hi = %.17g,%.17g,%.17g
walls = z-
periodic = x, y
[type.p]
semi_axes = %.17g,%.17g,%.17g
density = 950
youngs_modulus = 1e7
[contact]
model = hertz-mindlin
)", nx * spacing.x, nx * spacing.y, nz * spacing.z + 0.01, axes.x, axes.y, axes.z);
  std::string s = buf;
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < nx; ++j)
      for (int k = 0; k < nz; ++k) {
        std::snprintf(buf, sizeof buf, "[particle.p%d_%d_%d]\ntype = p\nposition = %.17g,%.17g,%.17g\norientation = %s\n",
                      i, j, k, (i + 0.5) * spacing.x, (j + 0.5) * spacing.y, (k + 0.5) * spacing.z, q);
        s += buf;
      }
  return s;
}

double monitor_porosity(Simulation& sim) {
  sim.compute_monitors();
  const auto* f = sim.record().monitors.find("porosity");
  return f ? f->value : -1;
}
}  // namespace

TEST(BedPorosity, SimpleCubicLatticeOfSpheresIsOneMinusPiOverSix) {
  const double r = 0.001;
  auto sim = ovoid::testing::build_scene(lattice(4, 12, {r, r, r}, {2 * r, 2 * r, 2 * r}, "1,0,0,0"));
  const double eps = monitor_porosity(*sim);
  std::printf("sphere lattice: porosity %.6f, 1 - pi/6 = %.6f\n", eps, kLattice);
  EXPECT_NEAR(eps / kLattice, 1.0, 0.005);
}

TEST(BedPorosity, LatticeOfFlatOblateEllipsoidsIsOneMinusPiOverSix) {
  // The fixed-bed file's bed: short axis x' turned vertical.
  const double a = 0.000841, b = 0.00275;
  auto sim = ovoid::testing::build_scene(
      lattice(4, 12, {a, b, b}, {2 * b, 2 * b, 2 * a}, "0.70710678118654752,0,0.70710678118654752,0"));
  const double eps = monitor_porosity(*sim);
  const BedRegion region = bed_porosity_region(sim->state().particles, sim->state().box, bed_height(sim->state().particles, 0));
  std::printf("ellipsoid lattice: porosity %.6f over z %.4f..%.4f mm, 1 - pi/6 = %.6f\n", eps, 1e3 * region.lo.z,
              1e3 * region.hi.z, kLattice);
  // The region's faces cut through the layers (d_v = 3.7 mm is 2.2 layers).
  EXPECT_GT(std::fmod(region.lo.z, 2 * a) / (2 * a), 0.05);
  EXPECT_NEAR(eps / kLattice, 1.0, 0.005);
}

TEST(BedPorosity, LatticeReadsOneMinusPiOverSixWhereverTheFacesCutItsLayers) {
  // Regions 5.37 layers tall starting anywhere in a layer, faces ramped over
  // one layer (ramp = a): the lattice's porosity to round-off. With hard
  // faces the slab [3.7055, 16.4785] mm holds solid fraction 0.5369 (porosity
  // 0.4631, -2.8 %: a slab through the middle of a layer is denser than the
  // lattice); the former 7^3-point count read 0.4542.
  const double a = 0.000841, b = 0.00275;
  auto sim = ovoid::testing::build_scene(
      lattice(4, 12, {a, b, b}, {2 * b, 2 * b, 2 * a}, "0.70710678118654752,0,0.70710678118654752,0"));
  for (double start : {2.0, 2.13, 2.5, 2.87, 3.4}) {
    const BedRegion region{
        {0, 0, start * 2 * a}, {4 * 2 * b, 4 * 2 * b, (start + 5.37) * 2 * a}, {false, false, true}, {0, 0, a}};
    SCOPED_TRACE("region from layer " + std::to_string(start));
    EXPECT_NEAR(porosity_in_region(sim->state().particles, region) / kLattice, 1.0, 1e-9);
  }
}

TEST(BedPorosity, PouredBedAgreesWithTheCellsVolumeAverage) {
  auto sim = ovoid::testing::build_scene(R"([run]
dt = 3.696e-5
end_time = 0.6
seed = 7
[domain]
lo = 0, 0, 0
hi = 0.03, 0.033, 0.2
walls = z-
periodic = x, y
[gas]
density = 1.2
viscosity = 1.8e-5
[type.plastic]
semi_axes = 0.000841, 0.00275, 0.00275
density = 950
youngs_modulus = 1e7
poisson_ratio = 0.3
friction = 0.3
restitution = 0.5
[insert.pour]
type = plastic
count = 600
region_lo = 0, 0, 0.005
region_hi = 0.03, 0.033, 0.2
velocity = 0, 0, -0.5
[contact]
model = hertz-mindlin
[fluid]
model = plug-flow
cells_z = 80
superficial_velocity = 0
porosity_samples = 7
coupling_interval = 1
[drag]
model = di-felice
)");
  ovoid::testing::run_until(*sim, 0.5);
  sim->advance();  // the cells' porosity of the settled bed
  const CellStore& cells = *sim->state().cells;
  const double layer = (sim->state().box.hi.z - sim->state().box.lo.z) / cells.nz;
  const double top = bed_height(sim->state().particles, 0);
  // Whole layers from the second to the last one below the bed top minus a layer.
  const int first = 1, last = static_cast<int>(std::floor(top / layer)) - 2;
  ASSERT_GE(last - first, 2) << "bed height " << top;
  double sum = 0;
  for (int k = first; k <= last; ++k) sum += cells.porosity[static_cast<std::size_t>(k)];
  const double cells_mean = sum / (last - first + 1);
  // Hard faces (ramp 0), the whole period sideways: the region is exactly those cells.
  const BedRegion region{sim->state().box.lo + Vec3{0, 0, first * layer},
                         Vec3{sim->state().box.hi.x, sim->state().box.hi.y, (last + 1) * layer}, {false, false, true}, {}};
  const double eps = porosity_in_region(sim->state().particles, region);
  // The monitor's window (soft faces) against the layers weighted by the
  // window's part of each: sum_k eps_k w_k / sum_k w_k.
  const BedRegion bed = bed_porosity_region(sim->state().particles, sim->state().box, top);
  double weighted = 0, weights = 0;
  for (int k = 0; k < cells.nz; ++k) {
    double w = 0;  // integral of the window over layer k, by 200 midpoints
    for (int m = 0; m < 200; ++m) {
      const double z = (k + (m + 0.5) / 200) * layer, r = bed.ramp.z;
      const double up = std::clamp((z - bed.lo.z + r) / (2 * r), 0.0, 1.0);
      const double down = std::clamp((bed.hi.z + r - z) / (2 * r), 0.0, 1.0);
      w += std::max(0.0, up + down - 1) / 200;
    }
    weighted += w * cells.porosity[static_cast<std::size_t>(k)];
    weights += w;
  }
  const double monitor = monitor_porosity(*sim), cells_window = weighted / weights;
  std::printf("poured bed: height %.4f m, layers %d..%d: measure %.5f, cells %.5f; bed porosity %.5f, "
              "cells under its window %.5f\n", top, first, last, eps, cells_mean, monitor, cells_window);
  EXPECT_NEAR(eps / cells_mean, 1.0, 0.01);
  EXPECT_NEAR(monitor / cells_window, 1.0, 0.01);
}
