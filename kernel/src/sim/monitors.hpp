// Monitors of a run: the figures of the time series and summary.json, from
// the state, the scene and the run's tallies alone.
#pragma once
#include "ovoid/fluid.hpp"
#include "ovoid/plugin.hpp"

namespace ovoid {

struct SimState;
struct SceneSettings;
struct RunRecord;

// The monitors of the state now; each particle's contacts must be counted
// first (ContactPhase::count_contacts). fluid: null in a scene without gas.
Figures run_monitors(const SimState& state, const SceneSettings& scene, const RunRecord& record,
                     const FluidSolver* fluid);

}  // namespace ovoid
