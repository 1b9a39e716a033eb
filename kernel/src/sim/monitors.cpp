// Monitors of a run: the figures of the time series and summary.json.
#include <algorithm>
#include <cmath>

#include "ovoid/fluidization.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

namespace {
// Bed height: twice the mean centre height above the floor. For a bed of
// uniform density the mean centre height is half the bed height; it does not
// hinge on the few loose particles on top.
double bed_height(const ParticleStore& p, double floor) {
  if (p.size() == 0) return 0;
  double sum = 0;
  for (const auto& x : p.position) sum += x.z - floor;
  return 2 * sum / static_cast<double>(p.size());
}

// Bed porosity in a box one d_v (largest type) away from the walls and the
// floor and one d_v below bed_height: solid volume from 7^3-point sampling of
// each particle inside the box. Returns -1 when the bed is too shallow for it.
double bed_porosity(const ParticleStore& p, const Box& box, double height, double& box_volume) {
  double dmax = 0;
  for (const auto& t : p.types) dmax = std::max(dmax, t.d_v);
  const double m = dmax;
  Vec3 lo = box.lo, hi = box.hi;
  for (int k = 0; k < 2; ++k) {
    if (box.periodic[k]) continue;
    lo[k] += m;
    hi[k] -= m;
  }
  lo.z = box.lo.z + m;
  hi.z = box.lo.z + height - m;
  box_volume = 1;
  for (int k = 0; k < 3; ++k) {
    if (hi[k] <= lo[k]) return -1;
    box_volume *= hi[k] - lo[k];
  }
  const int n = 7;
  double solid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const ParticleType& t = p.types[p.type[i]];
    const Vec3 x = p.position[i];
    const double r = t.bounding_radius;
    if (x.x + r < lo.x || x.x - r > hi.x || x.y + r < lo.y || x.y - r > hi.y || x.z + r < lo.z || x.z - r > hi.z)
      continue;
    int inside = 0, total = 0;
    for (int a = 0; a < n; ++a)
      for (int b = 0; b < n; ++b)
        for (int c = 0; c < n; ++c) {
          const Vec3 u{-1 + (2 * a + 1.0) / n, -1 + (2 * b + 1.0) / n, -1 + (2 * c + 1.0) / n};
          if (norm2(u) > 1) continue;
          ++total;
          const Vec3 s = x + rotate(p.orientation[i], Vec3{u.x * t.a, u.y * t.b, u.z * t.c});
          if (s.x >= lo.x && s.x <= hi.x && s.y >= lo.y && s.y <= hi.y && s.z >= lo.z && s.z <= hi.z) ++inside;
        }
    solid += t.volume * inside / total;
  }
  return 1 - solid / box_volume;
}
}  // namespace

void Simulation::compute_monitors() {
  complete_step();  // whole-step forces and velocities, for the monitors and every frame
  double ke = 0, v2 = 0;
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const ParticleType& t = particles.types[particles.type[i]];
    const Vec3 wb = rotate_inverse(particles.orientation[i], particles.angular_velocity[i]);
    ke += 0.5 * t.mass * norm2(particles.velocity[i]) +
          0.5 * (t.inertia.x * wb.x * wb.x + t.inertia.y * wb.y * wb.y + t.inertia.z * wb.z * wb.z);
    v2 += norm2(particles.velocity[i]);
  }
  const double n = static_cast<double>(std::max<std::size_t>(1, particles.size()));
  if (contact) contact_phase_.count_contacts(particles, neighbours);
  monitors = Figures();  // a monitor that no longer applies must not linger
  monitors.set("particles", static_cast<double>(particles.size()), "-");
  monitors.set("kinetic_energy", ke, "J");
  monitors.set("rms_speed", std::sqrt(v2 / n), "m/s");
  monitors.set("contacts", static_cast<double>(contact_stats.pair_contacts), "-");
  monitors.set("wall_contacts", static_cast<double>(contact_stats.wall_contacts), "-");
  monitors.set("coordination_number", 2.0 * contact_stats.pair_contacts / n, "-");
  monitors.set("max_overlap_ratio", contact_stats.max_overlap_ratio, "-");
  monitors.set("max_overlap", contact_stats.max_overlap, "m");
  const double h = bed_height(particles, box.lo.z);
  monitors.set("bed_height", h, "m");
  double vol = 0;
  const double eps = bed_porosity(particles, box, h, vol);
  if (eps >= 0) monitors.set("porosity", eps, "-");
  for (const auto& ph : phases) monitors.set("wall_" + ph.name, ph.seconds, "s");  // cost so far
  if (fluid && cells) {
    fluid->monitors(*cells, monitors);
    // The bed's buoyant weight per floor area: the frictional pressure drop
    // of a fluidized bed, to which the fluid's pressure_drop is compared.
    const double w = buoyant_weight_per_area(particles, gas.density, norm(gravity), floor_area());
    monitors.set("bed_weight_per_area", w, "Pa");
    if (const Figure* dp = monitors.find("pressure_drop"))
      monitors.set("pressure_drop_per_weight", w > 0 ? dp->value / w : std::nan(""), "-");
    Vec3 total;
    for (std::size_t i = 0; i < particles.size(); ++i) total += particles.fluid_force[i];
    monitors.set("fluid_force_z", total.z, "N");
    monitors.set("porosity_clamps", static_cast<double>(coupling_stats.porosity_clamps), "-");
  }
}

}  // namespace ovoid
