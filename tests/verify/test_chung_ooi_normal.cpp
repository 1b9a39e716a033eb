// Chung & Ooi (2011, Granular Matter 13:643) Tests 1-3, normal impacts, run
// from sims/verify through the ovoid command and measured by the impact
// writer. References: Hertz's impact solution (Johnson 1985, sec. 11.4) for
// the elastic tests, the definition of e for the restitution sweep.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "verify_support.hpp"

namespace {

using namespace ovoid::verify;

struct Material {
  const char* name;
  double youngs, poisson, density;  // Pa, -, kg/m^3
};

// Set a scene's type to one of the paper's materials (the wall scenes have
// [walls] rigid = true: E* = E/(1 - nu^2) of the sphere alone).
std::vector<std::string> material_sets(const std::string& type, const Material& m) {
  const std::string t = "type." + type + ".";
  return {t + "youngs_modulus=" + std::to_string(m.youngs), t + "poisson_ratio=" + std::to_string(m.poisson),
          t + "density=" + std::to_string(m.density)};
}

// The measured Hertz figures against the analytic ones. Tolerance 1 % (dt is
// t_c/1000; the impact writer places the contact's start and end within
// their steps, the force is sampled once a step); the elastic rebound keeps
// the speed to 0.1 %.
void expect_hertz(const nlohmann::json& s, const HertzImpact& h, double rebound, double v_out,
                  const std::string& what) {
  EXPECT_NEAR(figure(s, "output.impact.contact_time") / h.contact_time, 1, 0.01) << what;
  EXPECT_NEAR(figure(s, "output.impact.max_overlap") / h.max_overlap, 1, 0.01) << what;
  EXPECT_NEAR(figure(s, "output.impact.max_contact_force") / h.max_force, 1, 0.01) << what;
  EXPECT_NEAR(rebound / v_out, 1, 0.001) << what;
  EXPECT_EQ(figure(s, "output.impact.impacts"), 1) << what;
}

// The run file's [study] reference must be the closed form's value (its
// numbers are printed to 5-6 digits: 1e-4 relative).
void expect_study_matches(const std::string& file, const std::vector<double>& values) {
  const Study st = study_of(file);
  ASSERT_EQ(st.reference.size(), values.size()) << file;
  for (std::size_t k = 0; k < values.size(); ++k)
    EXPECT_NEAR(st.reference[k] / values[k], 1, 1e-4) << file << ": " << st.quantities[k];
}

// Test 1: two identical spheres, R = 10 mm, 10 m/s each (20 m/s relative);
// m* = m/2, R* = R/2, E* = E/(2(1 - nu^2)). Glass and limestone.
TEST(ChungOoiNormal, Test1SphereSphereElastic) {
  const std::string file = scene("chung-ooi-1-sphere-sphere.ini");
  const double r = 0.01, v = 20;
  for (const Material& m : {Material{"glass", 4.8e10, 0.20, 2800}, Material{"limestone", 2.0e10, 0.25, 2500}}) {
    const double e_star = m.youngs / (2 * (1 - m.poisson * m.poisson));
    const HertzImpact h = hertz_impact(sphere_mass(r, m.density) / 2, r / 2, e_star, v);
    const auto s = run_scene(file, material_sets("glass", m));
    // left sphere leaves at -10 m/s: rebound_normal_speed along normal -x
    expect_hertz(s, h, figure(s, "output.impact.rebound_normal_speed"), v / 2, m.name);
    if (std::string(m.name) == "glass")
      expect_study_matches(file, {h.contact_time, h.max_overlap, h.max_force, v / 2});
  }
}

// Test 2: sphere on a rigid plane, R = 0.1 m, 0.2 m/s; m* = m, R* = R,
// E* = E/(1 - nu^2). Aluminium alloy and magnesium alloy.
TEST(ChungOoiNormal, Test2SpherePlaneElastic) {
  const std::string file = scene("chung-ooi-2-sphere-plane.ini");
  const double r = 0.1, v = 0.2;
  for (const Material& m : {Material{"aluminium alloy", 7.0e10, 0.30, 2699},
                            Material{"magnesium alloy", 4.0e10, 0.35, 1800}}) {
    const HertzImpact h = hertz_impact(sphere_mass(r, m.density), r, m.youngs / (1 - m.poisson * m.poisson), v);
    const auto s = run_scene(file, material_sets("alloy", m));
    expect_hertz(s, h, figure(s, "output.impact.rebound_normal_speed"), v, m.name);
    if (std::string(m.name) == "aluminium alloy")
      expect_study_matches(file, {h.contact_time, h.max_overlap, h.max_force, v});
  }
}

// The wall's material decides the contact: with the paper's E a magnesium
// sphere on a rigid wall meets Hertz's E* = E/(1 - nu^2); on the default
// wall (the material of the particle it touches: E* = E/(2 (1 - nu^2)), the
// contact of two equal half-spaces) it lasts 2^(2/5) = 1.32 times as long;
// a wall of its own E and nu (steel) gives 1/E* = (1-nu^2)/E + (1-nu_w^2)/E_w.
TEST(ChungOoiNormal, Test2WallMaterialSetsTheContact) {
  const std::string file = scene("chung-ooi-2-sphere-plane.ini");
  const double r = 0.1, v = 0.2;
  const Material mg{"magnesium alloy", 4.0e10, 0.35, 1800};
  const double m = sphere_mass(r, mg.density), compliance = (1 - mg.poisson * mg.poisson) / mg.youngs;
  const HertzImpact rigid = hertz_impact(m, r, 1 / compliance, v);
  const HertzImpact same = hertz_impact(m, r, 1 / (2 * compliance), v);
  const HertzImpact steel = hertz_impact(m, r, 1 / (compliance + (1 - 0.09) / 2.1e11), v);
  const auto s_rigid = run_scene(file, material_sets("alloy", mg));
  expect_hertz(s_rigid, rigid, figure(s_rigid, "output.impact.rebound_normal_speed"), v, "rigid wall");
  auto sets = material_sets("alloy", mg);
  sets.push_back("walls.rigid=false");
  sets.push_back("run.end_time=1.2e-3");  // the softer contacts outlast the file's 8e-4 s
  const auto s_same = run_scene(file, sets);
  expect_hertz(s_same, same, figure(s_same, "output.impact.rebound_normal_speed"), v, "wall of the particle's material");
  EXPECT_NEAR(figure(s_same, "output.impact.contact_time") / figure(s_rigid, "output.impact.contact_time"),
              std::pow(2.0, 0.4), 0.01);
  sets = material_sets("alloy", mg);
  sets.push_back("walls.rigid=false");
  sets.push_back("run.end_time=1.2e-3");
  sets.push_back("wall.z-.youngs_modulus=2.1e11");
  sets.push_back("wall.z-.poisson_ratio=0.3");
  const auto s_steel = run_scene(file, sets);
  expect_hertz(s_steel, steel, figure(s_steel, "output.impact.rebound_normal_speed"), v, "steel wall");
}

// Test 3: rebound speed = e x 3.9 m/s for e = 0.2 ... 1.0 (aluminium oxide)
// and e = 0.2, 0.6 for cast iron. Tolerance 0.5 % of e (the brief's); a wrong
// factor 2 in c_n moves e by far more (e.g. 0.6 -> 0.37).
TEST(ChungOoiNormal, Test3RestitutionSweep) {
  const std::string file = scene("chung-ooi-3-restitution.ini");
  const double v = 3.9;
  const Material oxide{"aluminium oxide", 3.8e11, 0.23, 4000}, iron{"cast iron", 1.0e11, 0.25, 7000};
  struct Case { Material m; double e; };
  for (const Case& c : {Case{oxide, 0.2}, Case{oxide, 0.4}, Case{oxide, 0.6}, Case{oxide, 0.8}, Case{oxide, 1.0},
                        Case{iron, 0.2}, Case{iron, 0.6}}) {
    auto sets = material_sets("oxide", c.m);
    sets.push_back("type.oxide.restitution=" + std::to_string(c.e));
    const auto s = run_scene(file, sets);
    const double e = figure(s, "output.impact.rebound_normal_speed") / v;
    EXPECT_NEAR(e, c.e, 0.005 * c.e) << c.m.name << ", e = " << c.e;
    EXPECT_NEAR(figure(s, "output.impact.rebound_tangential_speed"), 0, 1e-12) << "head-on stays head-on";
    EXPECT_GT(figure(s, "output.impact.contact_time"), 0) << "the contact ended within the run";
  }
  expect_study_matches(file, {0.6 * v});
}

}  // namespace
