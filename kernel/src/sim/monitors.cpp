// Monitors of a run: the figures of the time series and summary.json.
#include <algorithm>
#include <cmath>

#include "ovoid/fluidization.hpp"
#include "sim/bed_porosity.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

void Simulation::compute_monitors() {
  double ke = 0, v2 = 0;
  for (std::size_t i = 0; i < state_.particles.size(); ++i) {
    const ParticleType& t = state_.particles.types[state_.particles.type[i]];
    const Vec3 wb = rotate_inverse(state_.particles.orientation[i], state_.particles.angular_velocity[i]);
    ke += 0.5 * t.mass * norm2(state_.particles.velocity[i]) +
          0.5 * (t.inertia.x * wb.x * wb.x + t.inertia.y * wb.y * wb.y + t.inertia.z * wb.z * wb.z);
    v2 += norm2(state_.particles.velocity[i]);
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, state_.particles.size()));
  if (contact) contact_phase_.count_contacts(state_.particles, state_.neighbours);
  monitors = Figures();  // a monitor that no longer applies must not linger
  monitors.set("particles", static_cast<double>(state_.particles.size()), "-");
  monitors.set("kinetic_energy", ke, "J");
  monitors.set("rms_speed", std::sqrt(v2 / n), "m/s");
  monitors.set("contacts", static_cast<double>(contact_stats.pair_contacts), "-");
  monitors.set("wall_contacts", static_cast<double>(contact_stats.wall_contacts), "-");
  monitors.set("coordination_number", 2.0 * contact_stats.pair_contacts / n, "-");
  monitors.set("max_overlap_ratio", contact_stats.max_overlap_ratio, "-");
  monitors.set("max_overlap", contact_stats.max_overlap, "m");
  const double h = bed_height(state_.particles, state_.box.lo.z);
  monitors.set("bed_height", h, "m");
  const double eps = bed_porosity(state_.particles, state_.box, h);
  if (eps >= 0) monitors.set("porosity", eps, "-");
  for (const auto& ph : phases) monitors.set("wall_" + ph.name, ph.seconds, "s");  // cost so far
  if (fluid && state_.cells) {
    fluid->monitors(*state_.cells, monitors);
    // The bed's buoyant weight per floor area: the frictional pressure drop
    // of a fluidized bed, to which the fluid's pressure_drop is compared.
    const double w = buoyant_weight_per_area(state_.particles, scene_.gas.density, norm(scene_.gravity), state_.floor_area());
    monitors.set("bed_weight_per_area", w, "Pa");
    if (const Figure* dp = monitors.find("pressure_drop"))
      monitors.set("pressure_drop_per_weight", w > 0 ? dp->value / w : std::nan(""), "-");
    Vec3 total;
    for (std::size_t i = 0; i < state_.particles.size(); ++i) total += state_.particles.fluid_force[i];
    monitors.set("fluid_force_z", total.z, "N");
    monitors.set("porosity_clamps", static_cast<double>(coupling_stats.porosity_clamps), "-");
  }
}

}  // namespace ovoid
