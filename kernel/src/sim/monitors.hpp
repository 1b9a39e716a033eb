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
// whole_bed: false on one of several ranks, whose particles are only its
// brick's: the bed's porosity is then RankDomain's, over all of them.
Figures run_monitors(const SimState& state, const SceneSettings& scene, const RunRecord& record,
                     const FluidSolver* fluid, bool whole_bed = true);

}  // namespace ovoid
