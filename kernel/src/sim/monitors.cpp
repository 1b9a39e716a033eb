// Monitors of a run: the figures of the time series and summary.json.
#include "sim/monitors.hpp"

#include <algorithm>
#include <cmath>

#include "ovoid/fluidization.hpp"
#include "sim/bed_porosity.hpp"
#include "sim/run_record.hpp"
#include "sim/scene_settings.hpp"
#include "sim/sim_state.hpp"

namespace ovoid {

Figures run_monitors(const SimState& state, const SceneSettings& scene, const RunRecord& record,
                     const FluidSolver* fluid, bool whole_bed) {
  const ParticleStore& particles = state.particles;
  const ContactStats& contact_stats = record.contact_stats;
  // The owned particles' (all of them on one rank; on several, RankDomain
  // then sums over the ranks).
  const MotionSums sums = motion_sums(particles, particles.owned(), state.box.lo.z);
  const double ke = sums.kinetic_energy, v2 = sums.speed2;
  const double n = static_cast<double>(std::max<std::size_t>(1, particles.size()));
  Figures monitors;
  monitors.set("particles", static_cast<double>(particles.size()), "-");
  monitors.set("kinetic_energy", ke, "J");
  monitors.set("rms_speed", std::sqrt(v2 / n), "m/s");
  monitors.set("contacts", static_cast<double>(contact_stats.pair_contacts), "-");
  monitors.set("wall_contacts", static_cast<double>(contact_stats.wall_contacts), "-");
  monitors.set("coordination_number", 2.0 * contact_stats.pair_contacts / n, "-");
  monitors.set("max_overlap_ratio", contact_stats.max_overlap_ratio, "-");
  monitors.set("max_overlap", contact_stats.max_overlap, "m");
  const double h = bed_height(particles, state.box.lo.z);
  monitors.set("bed_height", h, "m");
  const double eps = bed_porosity(particles, state.box, h);
  if (eps >= 0 && whole_bed) monitors.set("porosity", eps, "-");  // on several ranks: RankDomain's
  for (const auto& ph : record.phases) monitors.set("wall_" + ph.name, ph.seconds, "s");  // cost so far
  for (const std::size_t w : scene.load_walls) {  // [run] wall_loads
    const WallLoad load = w < record.wall_loads.size() ? record.wall_loads[w] : WallLoad{};
    const std::string at = "load." + state.box.walls[w].name + ".";
    const char* axes[3] = {"x", "y", "z"};
    for (int k = 0; k < 3; ++k) monitors.set(at + "force_" + axes[k], load.force[k], "N");
    for (int k = 0; k < 3; ++k) monitors.set(at + "torque_" + axes[k], load.torque[k], "N m");
  }
  if (fluid && state.cells) {
    fluid->monitors(*state.cells, monitors);
    // The bed's buoyant weight per floor area: the frictional pressure drop
    // of a fluidized bed, to which the fluid's pressure_drop is compared.
    const double w = buoyant_weight_per_area(particles, scene.gas.density, norm(scene.gravity), state.floor_area());
    monitors.set("bed_weight_per_area", w, "Pa");
    if (const Figure* dp = monitors.find("pressure_drop"))
      monitors.set("pressure_drop_per_weight", w > 0 ? dp->value / w : std::nan(""), "-");
    Vec3 total;
    for (std::size_t i = 0; i < particles.size(); ++i) total += particles.fluid_force[i];
    monitors.set("fluid_force_z", total.z, "N");
    monitors.set("porosity_clamps", static_cast<double>(record.coupling_stats.porosity_clamps), "-");
  }
  return monitors;
}

}  // namespace ovoid
