// Unit tests of the fluidization figures (ovoid/fluidization.hpp): the bed
// weight against a hand computation, the branches of a ramp, the binning, and
// U_mf by the intersection of the fixed-bed curve and the plateau on
// synthetic curves with a known intersection, exact and noisy.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "ovoid/fluidization.hpp"

using namespace ovoid;

namespace {
// A curve of the usual shape: the fixed bed dP/W = a U + b U^2 up to U_mf,
// the plateau `level` above it, at n velocities from 0 to u_top.
struct Curve {
  std::vector<double> u, y;
};
Curve ergun_then_plateau(double a, double b, double level, double u_top, int n) {
  Curve c;
  for (int k = 0; k < n; ++k) {
    const double u = u_top * k / (n - 1);
    c.u.push_back(u);
    c.y.push_back(std::min(level, a * u + b * u * u));
  }
  return c;
}
}  // namespace

// Hand computation (reference): 3 spheres r = 1 mm of 2500 kg/m^3 and 2
// ellipsoids of semi-axes 1, 2, 3 mm of 1000 kg/m^3 on a 10 x 20 mm floor,
// g = 9.81: W = [3 (2500 - rho_g) V_s + 2 (1000 - rho_g) V_e] g / A with
// V_s = 4/3 pi 1e-9 m^3 and V_e = 4/3 pi 6e-9 m^3. Air: 4.0027748 Pa (without
// buoyancy it would be 4.0064731); a gas of 500 kg/m^3: 2.4655219 Pa.
TEST(Fluidization, BuoyantWeightPerAreaIsTheHandComputation) {
  ParticleStore p;
  p.types = {ParticleType::make("sphere", 1e-3, 1e-3, 1e-3, 2500),
             ParticleType::make("ellipsoid", 1e-3, 2e-3, 3e-3, 1000)};
  for (int i = 0; i < 3; ++i) p.add(0, {0.001 * i, 0, 0}, Quat{}, {});
  for (int i = 0; i < 2; ++i) p.add(1, {0.001 * i, 0.005, 0}, Quat{}, {});
  const double area = 0.01 * 0.02;
  EXPECT_NEAR(buoyant_weight_per_area(p, 1.2, 9.81, area), 4.0027748282512565, 1e-12);
  EXPECT_NEAR(buoyant_weight_per_area(p, 500, 9.81, area), 2.4655219145372698, 1e-12);
  EXPECT_EQ(buoyant_weight_per_area(p, 1.2, 9.81, 0), 0) << "no floor";
  EXPECT_EQ(buoyant_weight_per_area(p, 1.2, 0, area), 0) << "no gravity";
}

TEST(Fluidization, BranchesFollowTheVelocity) {
  using B = VelocityBranch;
  EXPECT_EQ(velocity_branches({0, 1, 2, 2, 1, 0, 0}),
            (std::vector<B>{B::held, B::rising, B::rising, B::held, B::falling, B::falling, B::held}));
  const BranchSamples down = branch_samples({0, 1, 2, 1, 0}, {0, 0.5, 1, 0.4, 0}, {3, 3, 4, 3, 3}, B::falling);
  EXPECT_EQ(down.velocity, (std::vector<double>{1, 0}));
  EXPECT_EQ(down.pressure_drop_per_weight, (std::vector<double>{0.4, 0}));
}

// Bins of 0.5 m/s: [0, 0.5) holds 0.1 and 0.3 (dP/W 1 and 3: mean 2, std 1),
// [1, 1.5) holds 1.2 alone; [0.5, 1) is empty and left out.
TEST(Fluidization, BinsHoldMeanAndSpread) {
  const BranchSamples s{{0.1, 0.3, 1.2}, {1, 3, 5}, {0.02, 0.04, NAN}};
  const std::vector<VelocityBin> b = bin_by_velocity(s, 0.5);
  ASSERT_EQ(b.size(), 2u);
  EXPECT_DOUBLE_EQ(b[0].velocity, 0.2);
  EXPECT_DOUBLE_EQ(b[0].pressure_drop_per_weight, 2);
  EXPECT_NEAR(b[0].pressure_drop_per_weight_std, 1, 1e-12);
  EXPECT_NEAR(b[0].bed_height, 0.03, 1e-15);
  EXPECT_NEAR(b[0].bed_height_std, 0.01, 1e-12);
  EXPECT_EQ(b[0].samples, 2u);
  EXPECT_DOUBLE_EQ(b[1].velocity, 1.2);
  EXPECT_TRUE(std::isnan(b[1].bed_height)) << "no finite height in the bin";
  EXPECT_DOUBLE_EQ(velocity_bin_width({0, 2, 1}, 20), 0.1);
}

// A line through the origin meeting the plateau 1 at U_mf = 0.8 (analytic):
// the fit finds 0.8 and the plateau 1, and splits between the two pieces.
TEST(Fluidization, UmfOfALineAndAPlateauIsTheirIntersection) {
  const Curve c = ergun_then_plateau(1 / 0.8, 0, 1, 2, 101);
  const MinimumFluidization m = fit_minimum_fluidization(c.u, c.y);
  ASSERT_TRUE(m.found) << m.reason;
  EXPECT_NEAR(m.u_mf, 0.8, 1e-9);
  EXPECT_NEAR(m.plateau, 1, 1e-12);
  EXPECT_NEAR(m.fixed_bed_linear, 1.25, 1e-9);
  EXPECT_NEAR(m.fixed_bed_quadratic, 0, 1e-9);
  EXPECT_LE(m.fixed_bed_to, 0.8 + 1e-12);
  EXPECT_GE(m.plateau_from, 0.8 - 0.02 - 1e-12);
  EXPECT_EQ(m.fixed_bed_samples + m.plateau_samples, 101u);
}

// Ergun's form 0.3 U + 0.7 U^2 reaches the plateau 1 at U = 1 exactly
// ((-0.3 + sqrt(0.09 + 2.8)) / 1.4 = 1); a line through the origin fitted
// to the same points would meet it elsewhere (at about 1.2).
TEST(Fluidization, UmfOfAnErgunCurveIsItsRoot) {
  const Curve c = ergun_then_plateau(0.3, 0.7, 1, 2.2, 221);
  const MinimumFluidization m = fit_minimum_fluidization(c.u, c.y);
  ASSERT_TRUE(m.found) << m.reason;
  EXPECT_NEAR(m.u_mf, 1.0, 1e-9);
  EXPECT_NEAR(m.fixed_bed_linear, 0.3, 1e-9);
  EXPECT_NEAR(m.fixed_bed_quadratic, 0.7, 1e-9);
}

// The same curve with Gaussian noise of 0.03 in dP/W (seeded), the samples
// in random order: U_mf within 3 % of 1 (the plateau mean alone is good to
// 0.03 / sqrt(120) = 0.003, i.e. 0.2 % in U_mf at the slope 1.7 there), and the
// plateau's spread is the noise.
TEST(Fluidization, UmfOfANoisyCurveIsNearTheTrueOne) {
  Curve c = ergun_then_plateau(0.3, 0.7, 1, 2.2, 221);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0, 0.03);
  for (double& y : c.y) y += noise(rng);
  std::vector<std::size_t> order(c.u.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  Curve shuffled;
  for (std::size_t i : order) { shuffled.u.push_back(c.u[i]); shuffled.y.push_back(c.y[i]); }
  const MinimumFluidization m = fit_minimum_fluidization(shuffled.u, shuffled.y);
  ASSERT_TRUE(m.found) << m.reason;
  EXPECT_NEAR(m.u_mf, 1.0, 0.03);
  EXPECT_NEAR(m.plateau, 1.0, 0.01);
  EXPECT_NEAR(m.plateau_std, 0.03, 0.01);
}

// A branch that never reached the plateau (U only up to 0.8, dP/W at most
// 0.69) has no U_mf, and says why; so has one of five samples.
TEST(Fluidization, NoUmfWithoutAPlateau) {
  const Curve c = ergun_then_plateau(0.3, 0.7, 1, 0.8, 81);
  const MinimumFluidization m = fit_minimum_fluidization(c.u, c.y);
  EXPECT_FALSE(m.found);
  EXPECT_FALSE(m.reason.empty());
  const MinimumFluidization few = fit_minimum_fluidization({0, 1, 2, 3, 4}, {0, 1, 1, 1, 1});
  EXPECT_FALSE(few.found);
  EXPECT_NE(few.reason.find("too few"), std::string::npos) << few.reason;
}
