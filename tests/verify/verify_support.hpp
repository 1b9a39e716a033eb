// Helpers of the verification tests: run a scene of sims/verify (through the
// ovoid command or the Simulation API), read its summary.json figures and its
// [study] section, and the closed forms the scenes are checked against.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ovoid/vec3.hpp"
#include "sim/simulation.hpp"

namespace ovoid::verify {

// Path of sims/verify/NAME in the source tree.
std::string scene(const std::string& name);

// `ovoid run FILE --set ... --out TMP --quiet`; returns summary.json (a test
// failure, and an empty object, when the run does not succeed).
nlohmann::json run_scene(const std::string& file, const std::vector<std::string>& sets = {});

// A figure of summary.json by its dotted key ("output.impact.contact_time");
// NaN (and a test failure) when absent.
double figure(const nlohmann::json& summary, const std::string& dotted);

// The scene's [study] section: quantity keys and reference values.
struct Study {
  std::vector<std::string> quantities;
  std::vector<double> reference;
};
Study study_of(const std::string& file);

// Builds a scene (both run-file passes) without writing anything; step it
// with initial_forces() and then advance(). Sets one OpenMP thread, as
// `ovoid run` does by default.
std::unique_ptr<Simulation> build_scene(const std::string& file, const std::vector<std::string>& sets = {});

// Undamped Hertz impact at approach speed v (Johnson 1985, sec. 11.4):
// delta_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), F_max = 4/3 E* sqrt(R*)
// delta_max^(3/2), t_c = 2 delta_max / v * int_0^1 (1 - x^(5/2))^(-1/2) dx.
struct HertzImpact {
  double max_overlap = 0;   // m
  double max_force = 0;     // N
  double contact_time = 0;  // s
};
HertzImpact hertz_impact(double m_star, double r_star, double e_star, double v);

double sphere_mass(double radius, double density);          // kg
std::string vec_text(Vec3 v);                               // "x,y,z" with 17 digits
std::string quat_text(Quat q);                              // "w,x,y,z" with 17 digits

}  // namespace ovoid::verify
