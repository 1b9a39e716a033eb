// Quick variants of the seed's chocolate-candy cases 1, 3 and 5 (Table 3,
// Figures 5 and 6): sims/quick/seed-chocolate-{prolate,sphere,oblate}.ini, 300
// spheroids of d_v 8.634 mm in a 60 x 50 mm slice, poured (settled at 0.7 s),
// then the inlet ramped at 4 m/s per s to 2.2 m/s. Checked:
//  - packed-bed porosity (series monitor at 0.69 s) in 0.30-0.50, and the
//    sphere bed the loosest of the three (Table 3: 0.396 against 0.354, 0.360);
//  - fixed bed: the pressure drop rises with U (0.4, 0.8, 1.2 m/s), and at
//    1.2 m/s the sphere bed has the lowest pressure drop (Figure 6);
//  - prolate and oblate beds start to fluidize below 2.2 m/s: the largest
//    pressure drop is 0.9-1.4 times the bed weight per area (the excess over 1
//    is the wall friction and interlocking of a 7 d_v wide bed);
//  - orientation of body axis a in the packed bed (vtk frame at 0.7 s), seed
//    Figure 5: prolate axis a lies down (<|a_z|> < 0.45), oblate axis a stands
//    up (<|a_z|> > 0.55), spheres isotropic (|<|a_z|> - 0.5| < 0.06; 300 random
//    axes have a standard deviation of 0.017).
// The values are recorded (RecordProperty) for docs/reproduction.md.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "ovoid_testing.hpp"
#include "seed_quick_support.hpp"

using namespace seed_test;

namespace {
constexpr double kPi = 3.14159265358979323846;
// 300 spheroids of d_v 8.634 mm, 1439 kg/m^3, gas 1.2 kg/m^3, floor 60 x 50 mm.
const double kWeightPerArea =
    300 * (kPi / 6 * 8.634e-3 * 8.634e-3 * 8.634e-3) * (1439 - 1.2) * 9.81 / (0.06 * 0.05);

const QuickRun& quick(const std::string& shape) {
  static std::map<std::string, QuickRun> runs;
  auto it = runs.find(shape);
  if (it == runs.end()) it = runs.emplace(shape, run_quick("seed-chocolate-" + shape)).first;
  return it->second;
}

double packed_porosity(const QuickRun& r) { return r.series.at(r.series.nearest("time", 0.69, 0.6, 0.7), "porosity"); }

double dp_at(const QuickRun& r, double u) {
  return r.series.at(r.series.nearest("superficial_velocity", u, 0.7, 1.25), "pressure_drop");
}

double mean_abs_az(const QuickRun& r) {
  const auto a = vtp_axis_a(r.dir + "/particles_000018939.vtp");
  double s = 0;
  for (std::size_t i = 2; i < a.size(); i += 3) s += std::fabs(a[i]);
  return s / static_cast<double>(a.size() / 3);
}

void check_bed(const std::string& shape) {
  const QuickRun& r = quick(shape);
  ASSERT_EQ(r.status, 0) << r.err;
  // summary.json's W is the hand computation above; the report shows dP/W
  // against U, and the packed porosity is the series' before the gas (0.7 s).
  ASSERT_TRUE(r.summary.contains("fluidization"));
  const auto& f = r.summary["fluidization"];
  EXPECT_NEAR(f["bed_weight_per_area"].get<double>(), kWeightPerArea, 1e-9 * kWeightPerArea);
  EXPECT_LT(f["packed"]["time"].get<double>(), 0.7);
  EXPECT_NEAR(f["packed"]["porosity"].get<double>(), packed_porosity(r), 0.01);
  EXPECT_NE(r.report.find("id=\"plot-pressure_drop_per_weight_vs_velocity\""), std::string::npos);
  const double eps = packed_porosity(r);
  ::testing::Test::RecordProperty("packed_porosity", std::to_string(eps));
  EXPECT_GT(eps, 0.30);
  EXPECT_LT(eps, 0.50);
  double last = 0;
  for (double u : {0.4, 0.8, 1.2}) {
    const double dp = dp_at(r, u);
    ::testing::Test::RecordProperty("dp_over_weight_at_" + std::to_string(u).substr(0, 3), std::to_string(dp / kWeightPerArea));
    EXPECT_GT(dp, last) << "fixed-bed pressure drop must rise with U (U = " << u << " m/s)";
    last = dp;
  }
  double peak = 0, u_peak = 0;
  for (std::size_t row = 0; row < r.series.rows.size(); ++row)
    if (r.series.at(row, "pressure_drop") > peak) {
      peak = r.series.at(row, "pressure_drop");
      u_peak = r.series.at(row, "superficial_velocity");
    }
  ::testing::Test::RecordProperty("peak_dp_over_weight", std::to_string(peak / kWeightPerArea));
  ::testing::Test::RecordProperty("u_at_peak", std::to_string(u_peak));
  const double az = mean_abs_az(r);
  ::testing::Test::RecordProperty("packed_mean_abs_az", std::to_string(az));
  if (shape == "sphere") {
    EXPECT_NEAR(az, 0.5, 0.06);
  } else {
    EXPECT_GT(peak / kWeightPerArea, 0.9);
    EXPECT_LT(peak / kWeightPerArea, 1.4);
    if (shape == "prolate") {
      EXPECT_LT(az, 0.45) << "prolate axis a should lie down (Figure 5a)";
    }
    if (shape == "oblate") {
      EXPECT_GT(az, 0.55) << "oblate axis a should stand up (Figure 5c)";
    }
  }
}
}  // namespace

TEST(SeedQuickChocolate, ProlateCase1) { check_bed("prolate"); }
TEST(SeedQuickChocolate, SphereCase3) { check_bed("sphere"); }
TEST(SeedQuickChocolate, OblateCase5) { check_bed("oblate"); }

TEST(SeedQuickChocolate, SpheresPackLoosestAndResistLeast) {
  const QuickRun& p = quick("prolate");
  const QuickRun& s = quick("sphere");
  const QuickRun& o = quick("oblate");
  ASSERT_TRUE(p.status == 0 && s.status == 0 && o.status == 0);
  EXPECT_GT(packed_porosity(s), packed_porosity(p)) << "Table 3: spheres 0.396, prolate 0.354";
  EXPECT_GT(packed_porosity(s), packed_porosity(o)) << "Table 3: spheres 0.396, oblate 0.360";
  EXPECT_LT(dp_at(s, 1.2), dp_at(p, 1.2)) << "Figure 6: spheres have the lowest fixed-bed pressure drop";
  EXPECT_LT(dp_at(s, 1.2), dp_at(o, 1.2)) << "Figure 6: spheres have the lowest fixed-bed pressure drop";
}
