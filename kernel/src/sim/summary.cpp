#include "sim/summary.hpp"

#include <map>

#include <nlohmann/json.hpp>

#include "parallel/ranks/rank_domain.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

std::string summary_json(const Simulation& sim, const std::string& status, const RunOptions& options) {
  nlohmann::ordered_json j;
  j["status"] = status;
  j["name"] = sim.name;
  j["steps"] = sim.step;
  j["time"] = sim.time;
  j["dt"] = sim.dt;
  j["dt_reason"] = sim.dt_reason;
  j["wall_seconds"] = sim.wall_seconds;
  j["particles"] = sim.particles.size();
  j["particles_removed"] = sim.particles.added() - sim.particles.size();  // left through an open face
  j["threads"] = options.threads;
  j["threads_asked"] = options.threads_asked;
  if (!options.threads_reason.empty()) j["threads_reason"] = options.threads_reason;
  j["thread_work_shares"] = sim.particle_ranges().work_shares();  // per thread, at the last cut
  const double ps = sim.wall_seconds > 0 ? static_cast<double>(sim.particles.size()) * sim.step / sim.wall_seconds : 0;
  j["particle_steps_per_second"] = ps;
  nlohmann::ordered_json phases = nlohmann::ordered_json::object();
  for (const auto& p : sim.phases) phases[p.name] = phases.contains(p.name) ? phases[p.name].get<double>() + p.seconds : p.seconds;
  j["phases"] = phases;
  std::map<std::string, std::vector<std::string>> by_kind;
  for (const auto& [kind, name] : sim.plugin_names) by_kind[kind].push_back(name);
  j["plugins"] = by_kind;
  j["warnings"] = sim.warnings.size();
  j["warning_messages"] = sim.warnings;
  j["overrides"] = options.overrides;
  for (const auto& f : sim.monitors.all()) j[f.name] = f.value;
  if (!sim.means.empty()) {
    nlohmann::ordered_json mean;
    for (const auto& m : sim.means) mean[m.name] = m.sum / static_cast<double>(m.samples);
    j["mean"] = mean;
    j["mean_samples"] = sim.means.front().samples;
    j["mean_from"] = sim.average_from;
  }
  j["contact_detection_failures"] = sim.contact_stats.detection_failures;
  j["neighbour_builds"] = sim.neighbours.builds;
  j["non_finite"] = sim.non_finite;
  j["worst_overlap_ratio"] = sim.guards.worst_overlap_ratio;
  if (sim.drag) {
    j["fluid_failures"] = sim.guards.fluid_failures;
    j["drag_porosity_clamps"] = sim.drag->porosity_clamps() - sim.guards.drag_clamps_at_build;
    nlohmann::ordered_json vt = nlohmann::ordered_json::object();  // m/s, porosity 1, slowest orientation
    for (const auto& t : sim.guards.terminal) vt[t.type] = t.slowest;
    j["terminal_velocity"] = vt;
  }
  j["memory_bytes_per_particle"] =
      sim.particles.size() ? static_cast<double>(sim.memory_bytes()) / sim.particles.size() : 0.0;
  if (sim.cells) j["cells"] = {sim.cells->nx, sim.cells->ny, sim.cells->nz};
  if (sim.cells && sim.fluidization.samples() > 0)
    j["fluidization"] = sim.fluidization.summary(sim.monitors, sim.floor_area());
  auto add_figures = [&](const char* key, const Plugin* p) {
    if (!p) return;
    Figures f;
    p->report(f);
    if (f.all().empty()) return;
    nlohmann::ordered_json o;
    for (const auto& x : f.all()) o[x.name] = x.value;
    j[key] = o;
  };
  add_figures("contact_model", sim.contact.get());
  add_figures("fluid_solver", sim.fluid.get());
  add_figures("drag_law", sim.drag.get());
  for (const auto& w : sim.writers) {
    Figures f;
    if (w.writer) w.writer->report(f);
    if (f.all().empty()) continue;
    nlohmann::ordered_json o;
    for (const auto& x : f.all()) o[x.name] = x.value;
    j["output"][w.label] = o;
  }
  if (sim.ranks()) sim.ranks()->summarise(sim, j);  // totals and per-rank figures
  return j.dump(2) + "\n";
}

}  // namespace ovoid
