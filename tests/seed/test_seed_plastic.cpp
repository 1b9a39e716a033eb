// Quick variants of the seed's Figure 2 (plastic ellipsoids of Wu 2001):
// sims/quick/seed-plastic-holzer-sommerfeld.ini and seed-plastic-ergun-wu.ini,
// 300 particles in a 30 x 33 mm slice, poured, then the inlet ramped to
// 1.75 m/s and held. Checked, for both drag laws:
//  - packed-bed porosity (series monitor, one d_v from walls) in 0.30-0.50;
//  - fixed bed: the pressure drop rises with U (0.2, 0.4, 0.6, 0.8 m/s), and is
//    near zero at U = 0 (|dP| < 2 % of the bed weight per area);
//  - fluidized plateau (mean over the hold at 1.75 m/s) within 10 % of the
//    buoyant bed weight per floor area N (rho_p - rho_f) V_p g / (Lx Ly).
// The values are recorded (RecordProperty) for docs/reproduction.md.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "seed_quick_support.hpp"

using namespace seed_test;

namespace {
constexpr double kPi = 3.14159265358979323846;
// 300 ellipsoids of semi-axes 0.841, 2.75, 2.75 mm, 950 kg/m^3, gas 1.2 kg/m^3,
// floor 30 x 33 mm.
const double kWeightPerArea =
    300 * (4.0 / 3.0 * kPi * 0.841e-3 * 2.75e-3 * 2.75e-3) * (950 - 1.2) * 9.81 / (0.03 * 0.033);

const QuickRun& quick(const std::string& stem) {
  static std::map<std::string, QuickRun> runs;
  auto it = runs.find(stem);
  if (it == runs.end()) it = runs.emplace(stem, run_quick(stem)).first;
  return it->second;
}

void check_bed(const std::string& stem) {
  const QuickRun& r = quick(stem);
  ASSERT_EQ(r.status, 0) << r.err;
  const Series& s = r.series;
  // packed bed: last row before the inlet opens (0.2 s)
  const std::size_t packed = s.nearest("time", 0.19, 0.1, 0.2);
  const double eps = s.at(packed, "porosity");
  ::testing::Test::RecordProperty("packed_porosity", std::to_string(eps));
  EXPECT_GT(eps, 0.30);
  EXPECT_LT(eps, 0.50);
  EXPECT_LT(std::fabs(s.at(packed, "pressure_drop")), 0.02 * kWeightPerArea);
  // fixed bed on the up ramp (0.2 s: 0 -> 0.9 s: 1.75 m/s)
  double last = 0;
  for (double u : {0.2, 0.4, 0.6, 0.8}) {
    const std::size_t row = s.nearest("superficial_velocity", u, 0.2, 0.9);
    const double dp = s.at(row, "pressure_drop");
    ::testing::Test::RecordProperty("dp_at_" + std::to_string(u).substr(0, 3), std::to_string(dp));
    EXPECT_GT(dp, last) << "fixed-bed pressure drop must rise with U (U = " << u << " m/s)";
    last = dp;
  }
  // plateau: hold at 1.75 m/s from 0.95 s to the end
  double sum = 0;
  int n = 0;
  for (std::size_t row = 0; row < s.rows.size(); ++row)
    if (s.at(row, "time") >= 0.95) { sum += s.at(row, "pressure_drop"); ++n; }
  ASSERT_GT(n, 5);
  const double plateau = sum / n / kWeightPerArea;
  ::testing::Test::RecordProperty("plateau_over_weight", std::to_string(plateau));
  EXPECT_NEAR(plateau, 1.0, 0.10) << "fluidized pressure drop / (bed weight per area)";
  // summary.json's W is the hand computation above; the report shows dP/W against U.
  ASSERT_TRUE(r.summary.contains("fluidization"));
  EXPECT_NEAR(r.summary["fluidization"]["bed_weight_per_area"].get<double>(), kWeightPerArea, 1e-9 * kWeightPerArea);
  EXPECT_NE(r.report.find("id=\"plot-pressure_drop_per_weight_vs_velocity\""), std::string::npos);
}
}  // namespace

TEST(SeedQuickPlastic, HolzerSommerfeldFixedBedAndPlateau) { check_bed("seed-plastic-holzer-sommerfeld"); }

TEST(SeedQuickPlastic, ModifiedErgunFixedBedAndPlateau) { check_bed("seed-plastic-ergun-wu"); }
