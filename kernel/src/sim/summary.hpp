// summary.json: what a run did, what it cost and where the time went.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

namespace ovoid {
class Simulation;
struct RunOptions;
struct SimState;
struct SceneSettings;
struct RunRecord;
struct ScenePlugins;

// What the summary reports of the machinery rather than of the run.
struct RunCost {
  std::vector<double> thread_work_shares;  // per thread, at the last cut
  std::size_t memory_bytes = 0;            // the kernel's stores
};

// Returns the JSON text. status: "completed", "settled", "interrupted", or the error message.
std::string summary_json(const SimState& state, const SceneSettings& scene, const RunRecord& record,
                         const ScenePlugins& plugins, const RunCost& cost, const std::string& status,
                         const RunOptions& options);
// The same, from a Simulation's parts.
std::string summary_json(const Simulation& sim, const std::string& status, const RunOptions& options);
}  // namespace ovoid
