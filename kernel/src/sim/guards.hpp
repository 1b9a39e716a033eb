// Run-time guards: checks that stop a run with a message naming the cause and
// the setting to change, or add a warning to summary.json, instead of letting
// a run blow up or mislead silently.
//   - non-finite state: stops, naming the particle, the step and the phase
//     that produced the first non-finite value;
//   - elutriation: the terminal velocity of each particle type (isolated
//     particle, porosity 1, from the scene's drag law) is computed at scene
//     build; an inlet above it is a warning;
//   - porosity clamps: the first cell clamped up to [fluid] porosity_floor is
//     a warning (the count is in summary.json porosity_clamps);
//   - coupling lag: a particle that moves more than half a cell in one fluid
//     step (coupling_interval x dt) is a warning;
//   - fluid solver failures: the solver's RunError is given the phase, step
//     and coupling settings, and counted.
//   - overlap: an overlap above run.overlap_stop_ratio of the smallest
//     semi-axis stops the run (contacts too soft or dt too large).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ovoid {

class DragLaw;
class FluidSolver;
struct SimState;
struct SceneSettings;
struct RunRecord;

struct TerminalVelocity {
  std::string type;        // particle type name
  double slowest = 0;      // m/s, over the three body axes along gravity
  double fastest = 0;      // m/s
  bool warned = false;     // elutriation warning given
};

struct GuardState {
  std::vector<TerminalVelocity> terminal;  // one per particle type (scenes with gas)
  std::uint64_t fluid_failures = 0;        // fluid solver errors (the run stopped)
  bool clamp_warned = false;
  bool lag_warned = false;                 // particles crossed half a cell in one fluid step
  double worst_overlap_ratio = 0;          // largest overlap / smallest semi-axis seen
  bool outflow_warned = false;             // particles left through an open face (removed)
};

// The guards read the state and the scene, and write only their own
// findings into the record (guards, warnings, non_finite).

// A warning: logged, and kept for summary.json's warning_messages.
void warn(RunRecord& record, const std::string& message);

// Terminal velocity (m/s) of type index t falling through still gas at
// porosity 1 with body axis `axis` (0, 1, 2) along gravity, from the drag law:
// K(v) v = (m - rho_f V) g, by bisection. 0 if the particle does not sink.
double terminal_velocity(const SimState& state, const SceneSettings& scene, DragLaw& law, std::uint32_t t,
                         int axis);

// Scene build (after the drag law exists; null: no gas): terminal velocities per type.
GuardState prepare_guards(const SimState& state, const SceneSettings& scene, DragLaw* drag);
// After each step: throws RunError if any particle state or force is not
// finite, naming particle, step and the phase it came from.
void check_finite_state(const SimState& state, const SceneSettings& scene, RunRecord& record);
// After each step: throws RunError if an overlap exceeds run.overlap_stop_ratio.
void check_overlap(const SimState& state, const SceneSettings& scene, RunRecord& record);
// After each couple + fluid step: elutriation and porosity-clamp warnings.
void after_fluid_step(const SimState& state, const SceneSettings& scene, const FluidSolver& fluid,
                      RunRecord& record);
// The message of a couple or fluid phase failure (drag law or fluid solver)
// with the phase, step and coupling settings.
std::string fluid_failure_message(const SimState& state, const SceneSettings& scene, const std::string& phase,
                                  const std::string& what);

}  // namespace ovoid
