#include "verify_support.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include <omp.h>

#include "core/text.hpp"
#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"

namespace ovoid::verify {

std::string scene(const std::string& name) {
  return ovoid::testing::source_dir() + "/sims/verify/" + name;
}

nlohmann::json run_scene(const std::string& file, const std::vector<std::string>& sets) {
  const std::string out = ovoid::testing::temp_dir("ovoid-verify");
  std::vector<std::string> args = {"run", file, "--out", out, "--force", "--quiet"};
  for (const auto& s : sets) {
    args.push_back("--set");
    args.push_back(s);
  }
  const auto r = ovoid::testing::run_ovoid(args);
  if (r.status != 0) {
    ADD_FAILURE() << "ovoid run " << file << " exited with " << r.status << ":\n" << r.err;
    return nlohmann::json::object();
  }
  return nlohmann::json::parse(ovoid::testing::read_file(out + "/summary.json"));
}

double figure(const nlohmann::json& summary, const std::string& dotted) {
  const nlohmann::json* at = &summary;
  for (const auto& key : split(dotted, '.')) {
    if (!at->is_object() || !at->contains(key)) {
      ADD_FAILURE() << "summary.json has no " << dotted;
      return std::nan("");
    }
    at = &(*at)[key];
  }
  return at->get<double>();
}

Study study_of(const std::string& file) {
  const RawRunFile raw = read_run_file(file, {});
  Study s;
  for (const auto& q : split(raw.get("study", "quantities"), ',')) s.quantities.push_back(trim(q));
  for (const auto& r : split(raw.get("study", "reference"), ',')) s.reference.push_back(std::stod(trim(r)));
  return s;
}

std::unique_ptr<Simulation> build_scene(const std::string& file, const std::vector<std::string>& sets) {
  // Plugins' objects must die before their libraries: the registry lives on.
  static PluginRegistry* registry = new PluginRegistry({ovoid::testing::plugin_dir()});
  omp_set_num_threads(1);  // as `ovoid run` by default: one particle gains nothing from threads
  return Simulation::build(read_run_file(file, sets), *registry, RunOptions{});
}

HertzImpact hertz_impact(double m_star, double r_star, double e_star, double v) {
  const double pi = std::acos(-1.0);
  HertzImpact h;
  h.max_overlap = std::pow(15 * m_star * v * v / (16 * e_star * std::sqrt(r_star)), 0.4);
  h.max_force = 4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(h.max_overlap, 1.5);
  // int_0^1 (1 - x^(5/2))^(-1/2) dx = (2/5) B(2/5, 1/2) = 1.4716
  const double integral = 0.4 * std::tgamma(0.4) * std::sqrt(pi) / std::tgamma(0.9);
  h.contact_time = 2 * integral * h.max_overlap / v;
  return h;
}

double sphere_mass(double radius, double density) {
  return density * 4.0 / 3.0 * std::acos(-1.0) * radius * radius * radius;
}

namespace {
std::string numbers(std::initializer_list<double> xs) {
  std::ostringstream o;
  o.precision(17);
  bool first = true;
  for (double x : xs) {
    o << (first ? "" : ",") << x;
    first = false;
  }
  return o.str();
}
}  // namespace

std::string vec_text(Vec3 v) { return numbers({v.x, v.y, v.z}); }
std::string quat_text(Quat q) { return numbers({q.w, q.x, q.y, q.z}); }

}  // namespace ovoid::verify
