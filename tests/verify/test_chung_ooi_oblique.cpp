// Oblique impacts in the gross-sliding regime: Chung & Ooi (2011, Granular
// Matter 13:643) Test 4 (sphere on a rigid plane, 3.9 m/s at a sweep of
// incident angles) and a sphere-sphere impact, run from sims/verify through
// the ovoid command. Reference: impulse theory with Coulomb sliding
// throughout the contact (the sliding branch of Maw, Barber & Fawcett 1976):
// normal impulse m* (1 + e) v_n, tangential impulse mu m* (1 + e) v_n.
// Only incidence angles with tan(theta) > 7/2 mu (1 + e) (theta > 32.5 deg
// here) are checked: below that the contact sticks part of the time and the
// result depends on the tangential compliance (Maw et al.'s partial-slip
// regime), which this test does not assert.
#include <gtest/gtest.h>

#include <cmath>

#include "verify_support.hpp"

namespace {

using namespace ovoid::verify;

constexpr double pi = 3.14159265358979323846;
constexpr double mu = 0.092, e = 0.98, radius = 0.0025;  // aluminium oxide (Test 4)

// Test 4 at theta = 45, 60 and 80 deg from the normal, |v| = 3.9 m/s:
//   v_n' = e v_n, v_t' = v_t - mu (1 + e) v_n, omega_y' = 5 mu (1 + e) v_n/(2 R).
// Tolerances: 0.5 % on v_n' and v_t', 1 % on omega (the spin is the
// tangential impulse alone; a factor 2 in it or in the torque arm is 100 %).
TEST(ChungOoiOblique, Test4SlidingRegimeOnAPlane) {
  const std::string file = scene("chung-ooi-4-oblique-plane.ini");
  const double speed = 3.9;
  for (double degrees : {45.0, 60.0, 80.0}) {
    const double theta = degrees * pi / 180;
    const double vn = speed * std::cos(theta), vt = speed * std::sin(theta);
    ASSERT_GT(vt, 3.5 * mu * (1 + e) * vn) << "theta must be in the sliding regime";
    const auto s = run_scene(file, {"particle.ball.velocity=" + vec_text({vt, 0, -vn})});
    const double vt_out = vt - mu * (1 + e) * vn, spin = 5 * mu * (1 + e) * vn / (2 * radius);
    EXPECT_NEAR(figure(s, "output.impact.rebound_vz") / (e * vn), 1, 0.005) << degrees << " deg";
    EXPECT_NEAR(figure(s, "output.impact.rebound_vx") / vt_out, 1, 0.005) << degrees << " deg";
    EXPECT_NEAR(figure(s, "output.impact.rebound_wy") / spin, 1, 0.01) << degrees << " deg";
    EXPECT_NEAR(figure(s, "output.impact.rebound_vy"), 0, 1e-12) << "no motion out of the plane";
    if (degrees == 60.0) {
      const Study st = study_of(file);
      ASSERT_EQ(st.reference.size(), 3u);
      EXPECT_NEAR(st.reference[0] / vt_out, 1, 1e-5);
      EXPECT_NEAR(st.reference[1] / spin, 1, 1e-5);
      EXPECT_NEAR(st.reference[2] / (e * vn), 1, 1e-5);
    }
  }
}

// Two identical spheres, v_n = 0.2 m/s, v_t = 0.3 m/s relative, each with
// half: m* = m/2, so the left sphere leaves with v_x' = -e v_n/2,
// v_y' = (v_t - mu (1 + e) v_n)/2, omega_z' = -5 mu (1 + e) v_n/(4 R).
// Tolerances 0.5 % (velocities) and 1 % (spin); the impulse theory's fixed
// line of centres is good to ~1e-3 at this speed (see the run file).
TEST(ChungOoiOblique, SphereSphereSlidingRegime) {
  const std::string file = scene("oblique-sphere-sphere.ini");
  const double vn = 0.2, vt = 0.3;
  const auto s = run_scene(file);
  const double vx = -e * vn / 2, vy = (vt - mu * (1 + e) * vn) / 2;
  const double wz = -5 * mu * (1 + e) * vn / (4 * radius);
  EXPECT_NEAR(figure(s, "output.impact.rebound_vx") / vx, 1, 0.005);
  EXPECT_NEAR(figure(s, "output.impact.rebound_vy") / vy, 1, 0.005);
  EXPECT_NEAR(figure(s, "output.impact.rebound_wz") / wz, 1, 0.01);
  const Study st = study_of(file);
  ASSERT_EQ(st.reference.size(), 3u);
  EXPECT_NEAR(st.reference[0] / vx, 1, 1e-5);
  EXPECT_NEAR(st.reference[1] / vy, 1, 1e-5);
  EXPECT_NEAR(st.reference[2] / wz, 1, 1e-5);
}

}  // namespace
