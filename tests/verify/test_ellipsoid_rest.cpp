// Particles coming to rest on a plane (sims/verify/ellipsoid-settle.ini and
// rolling-friction.ini), run through the ovoid command: an ellipsoid settles
// flat from any start, and a rolling sphere stops where rolling friction
// says it must.
#include <gtest/gtest.h>

#include <cmath>

#include "verify_support.hpp"

namespace {

using namespace ovoid;
using namespace ovoid::verify;

constexpr double pi = 3.14159265358979323846;

// The seed's oblate plastic ellipsoid (0.841 x 2.75 x 2.75 mm) released at
// rest with its short axis x' tilted by beta below the horizontal about y,
// then turned 20 deg about x (a generic 3-D start), and a prolate one
// (3 x 1.2 x 1.2 mm). Reference: at rest on its flattest face the centre sits
// at the smallest semi-axis (less a static Hertz overlap of < 0.1 %);
// bed_height is twice the centre height. Tolerance 1 % (the brief's); a pose
// on any other face is >= 40 % off. At rest: kinetic energy below 1e-8 of
// m g a (the drop's energy scale; what is left are micrometre-per-second
// contact vibrations).
TEST(EllipsoidRest, SettlesFlatFromSeveralOrientations) {
  const std::string file = scene("ellipsoid-settle.ini");
  struct Case { double a, b, beta_deg; };
  for (const Case& c : {Case{0.841e-3, 2.75e-3, 15}, Case{0.841e-3, 2.75e-3, 40}, Case{0.841e-3, 2.75e-3, 60},
                        Case{0.841e-3, 2.75e-3, 80}, Case{3e-3, 1.2e-3, 40}}) {
    const Quat q = axis_angle({1, 0, 0}, 20 * pi / 180) * axis_angle({0, 1, 0}, c.beta_deg * pi / 180);
    const auto s = run_scene(file, {"particle.drop.orientation=" + quat_text(q),
                                    "type.plastic.semi_axes=" + vec_text({c.a, c.b, c.b})});
    const double smallest = std::min(c.a, c.b);
    const double mass = 950 * 4.0 / 3.0 * pi * c.a * c.b * c.b;
    EXPECT_NEAR(figure(s, "bed_height") / (2 * smallest), 1, 0.01)
        << "semi-axes " << c.a << ", " << c.b << "; tilt " << c.beta_deg << " deg";
    EXPECT_LT(figure(s, "kinetic_energy"), 1e-8 * mass * 9.81 * smallest) << "not at rest";
  }
  const Study st = study_of(file);
  ASSERT_EQ(st.reference.size(), 1u);
  EXPECT_NEAR(st.reference[0], 2 * 0.841e-3, 1e-12);
}

// Sphere R = 2 mm rolling at v0 = 0.05 m/s, mu_r = 4e-5 m. The kernel's
// rolling torque is a couple mu_r |F_n| against the spin; with rolling
// without slip, m dv/dt = F, I domega/dt = -R F - mu_r m g, v = R omega give
// a = -5 mu_r g/(7 R), so it stops after s = 7 R v0^2/(10 mu_r g) = 8.9195 mm.
// Tolerance 3 % (the brief's); a torque acting on the translation alone
// (a = mu_r g / R) would stop it at 5/7 of that, a missing factor 2 at 2 s.
TEST(EllipsoidRest, RollingSphereStopsAtThePredictedDistance) {
  const std::string file = scene("rolling-friction.ini");
  const double r = 0.002, v0 = 0.05, mu_r = 0.01 * 2 * r, g = 9.81;
  const double distance = 7 * r * v0 * v0 / (10 * mu_r * g);
  const auto s = run_scene(file);
  EXPECT_NEAR(figure(s, "output.impact.displacement_x") / distance, 1, 0.03);
  EXPECT_LT(figure(s, "output.impact.rebound_speed"), 1e-6) << "stopped by the end";
  EXPECT_LT(std::fabs(figure(s, "output.impact.rebound_wy")), 1e-3) << "spin stopped too";
  const Study st = study_of(file);
  ASSERT_EQ(st.reference.size(), 1u);
  EXPECT_NEAR(st.reference[0] / distance, 1, 1e-4);
}

}  // namespace
