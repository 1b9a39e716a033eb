#include "sim/summary.hpp"

#include <map>

#include <nlohmann/json.hpp>

#include "parallel/ranks/rank_domain.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

std::string summary_json(const SimState& state, const SceneSettings& scene, const RunRecord& record,
                         const ScenePlugins& plugins, const RunCost& cost, const std::string& status,
                         const RunOptions& options) {
  nlohmann::ordered_json j;
  j["status"] = status;
  j["name"] = scene.name;
  j["steps"] = state.step;
  j["time"] = state.time;
  j["dt"] = state.dt;
  j["dt_reason"] = scene.dt_reason;
  j["wall_seconds"] = record.wall_seconds;
  j["particles"] = state.particles.size();
  j["particles_removed"] = state.particles.added() - state.particles.size();  // left through an open face
  j["threads"] = options.threads;
  j["threads_asked"] = options.threads_asked;
  if (!options.threads_reason.empty()) j["threads_reason"] = options.threads_reason;
  j["thread_work_shares"] = cost.thread_work_shares;  // per thread, at the last cut
  // Steps one thread ran for all ranges: trials, and where the machine was busier (TeamGovernor).
  if (options.threads > 1) j["steps_on_one_thread"] = cost.steps_on_one_thread;
  if (!cost.threads_note.empty()) j["threads_note"] = cost.threads_note;
  const double wall = record.wall_seconds;
  const double ps = wall > 0 ? static_cast<double>(state.particles.size()) * state.step / wall : 0;
  j["particle_steps_per_second"] = ps;
  nlohmann::ordered_json phases = nlohmann::ordered_json::object();
  for (const auto& p : record.phases) phases[p.name] = phases.contains(p.name) ? phases[p.name].get<double>() + p.seconds : p.seconds;
  j["phases"] = phases;
  std::map<std::string, std::vector<std::string>> by_kind;
  for (const auto& [kind, name] : scene.plugin_names) by_kind[kind].push_back(name);
  j["plugins"] = by_kind;
  j["warnings"] = record.warnings.size();
  j["warning_messages"] = record.warnings;
  j["overrides"] = options.overrides;
  for (const auto& f : record.monitors.all()) j[f.name] = f.value;
  if (!record.means.empty()) {
    nlohmann::ordered_json mean;
    for (const auto& m : record.means) mean[m.name] = m.sum / static_cast<double>(m.samples);
    j["mean"] = mean;
    j["mean_samples"] = record.means.front().samples;
    j["mean_from"] = scene.average_from;
  }
  j["contact_detection_failures"] = record.contact_stats.detection_failures;
  j["neighbour_builds"] = state.neighbours.builds;
  j["non_finite"] = record.non_finite;
  j["worst_overlap_ratio"] = record.guards.worst_overlap_ratio;
  if (plugins.drag) {
    j["fluid_failures"] = record.guards.fluid_failures;
    j["drag_porosity_clamps"] = record.drag.porosity_clamps;
    nlohmann::ordered_json vt = nlohmann::ordered_json::object();  // m/s, porosity 1, slowest orientation
    for (const auto& t : record.guards.terminal) vt[t.type] = t.slowest;
    j["terminal_velocity"] = vt;
  }
  j["memory_bytes_per_particle"] =
      state.particles.size() ? static_cast<double>(cost.memory_bytes) / state.particles.size() : 0.0;
  if (state.cells) j["cells"] = {state.cells->nx, state.cells->ny, state.cells->nz};
  if (state.cells && record.fluidization.samples() > 0)
    j["fluidization"] = record.fluidization.summary(record.monitors, state.floor_area());
  // A plugin's figures, after those the kernel keeps for it (f).
  auto add_figures = [&](const char* key, const Plugin* p, Figures f = {}) {
    if (!p) return;
    p->report(f);
    if (f.all().empty()) return;
    nlohmann::ordered_json o;
    for (const auto& x : f.all()) o[x.name] = x.value;
    j[key] = o;
  };
  add_figures("contact_model", plugins.contact.get());
  add_figures("fluid_solver", plugins.fluid.get());
  Figures met;  // what the drag law met (DragTally), then its own figures
  met.set("porosity_clamps", static_cast<double>(record.drag.porosity_clamps), "-");
  met.set("drag_evaluations", static_cast<double>(record.drag.evaluations), "-");
  met.set("min_porosity_seen", record.drag.min_porosity_seen, "-");
  met.set("max_reynolds_seen", record.drag.max_reynolds_seen, "-");
  met.set("reynolds_above_fitted_range", static_cast<double>(record.drag.above_fitted_re), "-");
  add_figures("drag_law", plugins.drag.get(), met);
  for (const auto& w : plugins.writers) {
    Figures f;
    if (w.writer) w.writer->report(f);
    if (f.all().empty()) continue;
    nlohmann::ordered_json o;
    for (const auto& x : f.all()) o[x.name] = x.value;
    j["output"][w.label] = o;
  }
  if (cost.ranks) cost.ranks->summarise(state.particles, j);  // totals and per-rank figures
  return j.dump(2) + "\n";
}

std::string summary_json(const Simulation& sim, const std::string& status, const RunOptions& options) {
  const TeamGovernor& governor = sim.team_governor();
  const RunCost cost{sim.particle_ranges().work_shares(), sim.memory_bytes(), governor.steps_alone(), governor.note(),
                      sim.ranks()};
  return summary_json(sim.state(), sim.scene(), sim.record(), sim.plugins(), cost, status, options);
}

}  // namespace ovoid
