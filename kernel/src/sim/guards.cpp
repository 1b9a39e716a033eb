#include "sim/guards.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <spdlog/spdlog.h>

#include "core/text.hpp"
#include "ovoid/errors.hpp"
#include "ovoid/fluid.hpp"
#include "sim/run_record.hpp"
#include "sim/scene_settings.hpp"
#include "sim/sim_state.hpp"
#include "sim/single_particle.hpp"

namespace ovoid {

namespace {
// Rotation taking unit vector a onto unit vector b.
Quat rotation_onto(Vec3 a, Vec3 b) {
  const double c = dot(a, b);
  if (c < -1 + 1e-12) {  // opposite: half a turn about any axis normal to a
    const Vec3 n = std::fabs(a.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    return axis_angle(normalized(cross(a, n)), M_PI);
  }
  const Vec3 x = cross(a, b);
  return normalized(Quat{1 + c, x.x, x.y, x.z});
}

}  // namespace

void warn(RunRecord& record, const std::string& message) {
  spdlog::warn("{}", message);
  record.warnings.push_back(message);
}

double terminal_velocity(const SimState& state, const SceneSettings& scene, DragLaw& law, std::uint32_t t,
                         int axis) {
  const double g = norm(scene.gravity);
  if (!(g > 0)) return 0;
  const Vec3 down = scene.gravity * (1 / g);
  Vec3 body;
  body[axis] = 1;
  return terminal_speed(law, state.particles, t, rotation_onto(body, down), down, g, 1.0, scene.gas);
}

GuardState prepare_guards(const SimState& state, const SceneSettings& scene, DragLaw* drag) {
  GuardState guards;
  if (!drag) return guards;
  for (std::uint32_t t = 0; t < state.particles.types.size(); ++t) {
    TerminalVelocity v;
    v.type = state.particles.types[t].name;
    v.slowest = 1e300;
    for (int axis = 0; axis < 3; ++axis) {
      const double u = terminal_velocity(state, scene, *drag, t, axis);
      v.slowest = std::min(v.slowest, u);
      v.fastest = std::max(v.fastest, u);
    }
    guards.terminal.push_back(v);
  }
  return guards;
}

void check_finite_state(const SimState& state, const SceneSettings& scene, RunRecord& record) {
  const ParticleStore& p = state.particles;
  const bool fluid = p.has_fluid();
  for (std::size_t i = 0; i < p.owned(); ++i) {
    const Quat& q = p.orientation[i];
    const bool moved = all_finite(p.position[i]) && std::isfinite(q.w + q.x + q.y + q.z);
    const bool contact = all_finite(p.contact_force[i]) && all_finite(p.torque[i]);
    const bool gas = !fluid || (std::isfinite(p.drag_coefficient[i]) && all_finite(p.gas_velocity[i]) &&
                                all_finite(p.fluid_force[i]));
    const bool force = all_finite(p.force[i]);
    const bool kicked = all_finite(p.velocity[i]) && all_finite(p.angular_velocity[i]);
    if (moved && contact && gas && force && kicked) continue;
    ++record.non_finite;
    // Positions change only in the drift; the step's forces are computed from
    // them, then the kick: the first array in that order that is not finite
    // names the phase.
    std::string what, phase, fix;
    const std::string dt = "the time step " + num(state.dt) + " s";
    if (!moved) {
      what = "position or orientation";
      phase = "integrate (drift)";
      fix = dt + " is too large for its speed: use run.dt = auto (with run.impact_speed) or a smaller run.dt";
    } else if (!contact) {
      what = "contact force or torque";
      phase = "contact (plugin " + scene.plugin_of("contact") + ")";
      fix = "check the material keys of [type.*] and the walls (ovoid describe " + scene.plugin_of("contact") +
            " lists them) and use run.dt = auto";
    } else if (!gas) {
      what = "drag coefficient, gas velocity or fluid force";
      phase = "couple/fluid (drag law " + scene.plugin_of("drag") + ", fluid " + scene.plugin_of("fluid") + ")";
      fix = "check [gas] density and viscosity, lower [fluid] coupling_interval (now " +
            std::to_string(scene.coupling_interval) + ") or raise [fluid] porosity_floor";
    } else if (!force) {
      what = "force (pressure gradient)";
      phase = "fluid_forces";
      fix = "lower [fluid] coupling_interval (now " + std::to_string(scene.coupling_interval) +
            ") or refine the gas grid";
    } else {
      what = "velocity or angular velocity";
      phase = "integrate (kick)";
      fix = dt + " is too large for its forces: use run.dt = auto or a smaller run.dt";
    }
    throw RunError("particle " + std::to_string(p.id[i]) + " has a non-finite " + what + " at step " +
                   std::to_string(state.step) + " (t = " + num(state.time) + " s), from the " + phase +
                   " phase; " + fix);
  }
}

void check_overlap(const SimState& state, const SceneSettings& scene, RunRecord& record) {
  const double r = record.contact_stats.max_overlap_ratio;
  record.guards.worst_overlap_ratio = std::max(record.guards.worst_overlap_ratio, r);
  if (!(r > scene.overlap_stop_ratio)) return;
  throw RunError("an overlap reached " + num(r) + " of the smallest semi-axis of the pair (" +
                 num(record.contact_stats.max_overlap) + " m) at step " + std::to_string(state.step) + " (t = " +
                 num(state.time) + " s; limit run.overlap_stop_ratio = " + num(scene.overlap_stop_ratio) +
                 "): the contacts are too soft for the impact speed or dt (" + num(state.dt) + " s) is too large; "
                 "use run.dt = auto with run.impact_speed at least the real impact speed, a smaller run.dt, "
                 "or a stiffer youngs_modulus");
}

void after_fluid_step(const SimState& state, const SceneSettings& scene, const FluidSolver& fluid,
                      RunRecord& record) {
  if (!state.cells) return;
  Figures f;
  fluid.monitors(*state.cells, f);
  const Figure* u = f.find("superficial_velocity");
  if (u && std::isfinite(u->value)) {
    const double U = std::fabs(u->value);
    for (auto& t : record.guards.terminal) {
      if (t.warned || !(t.slowest > 0) || U <= t.slowest) continue;
      t.warned = true;
      std::string range;
      if (U < t.fastest)
        range = " (in its slowest-falling orientation; up to " + num(t.fastest) + " m/s in others)";
      warn(record, "superficial velocity " + num(U) + " m/s exceeds the terminal velocity " + num(t.slowest) +
                    " m/s of type " + t.type + range + " at t = " + num(state.time) + " s (isolated particle, "
                    "porosity 1, drag law " + scene.plugin_of("drag") + "): particles will be carried out; "
                    "lower [fluid] superficial_velocity or close the top ([domain] walls with z+)");
    }
  }
  if (!record.guards.lag_warned) {
    double v2 = 0;
    for (const auto& v : state.particles.velocity) v2 = std::max(v2, norm2(v));
    const CellStore& c = *state.cells;
    const double cell = std::min({c.spacing.x, c.spacing.z, c.ny > 1 ? c.spacing.y : 1e300});
    const double fluid_dt = state.dt * scene.coupling_interval, travel = std::sqrt(v2) * fluid_dt;
    if (travel > 0.5 * cell) {
      record.guards.lag_warned = true;
      warn(record, "a particle moves " + num(travel) + " m in one fluid step ([fluid] coupling_interval = " +
                    std::to_string(scene.coupling_interval) + " x dt = " + num(fluid_dt) + " s) at t = " +
                    num(state.time) + " s, more than half of the smallest cell (" + num(cell) + " m): the gas lags the "
                    "particles; lower [fluid] coupling_interval");
    }
  }
  if (!record.guards.clamp_warned && record.coupling_stats.porosity_clamps > 0) {
    record.guards.clamp_warned = true;
    warn(record, "porosity fell to " + num(record.coupling_stats.min_porosity) + " at t = " + num(state.time) +
                  " s and was clamped up to [fluid] porosity_floor (counted in porosity_clamps): the cells "
                  "are too small for the particles or the bed is packed against a wall; use larger cells "
                  "or set [fluid] smoothing_width to about 2 d_v");
  }
}

std::string fluid_failure_message(const SimState& state, const SceneSettings& scene, const std::string& phase,
                                  const std::string& what) {
  return phase + " phase at step " + std::to_string(state.step) + " (t = " + num(state.time) + " s, [fluid] "
         "coupling_interval = " + std::to_string(scene.coupling_interval) + ", fluid dt = " +
         num(state.dt * scene.coupling_interval) + " s): " + what;
}

}  // namespace ovoid
