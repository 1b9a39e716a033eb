// summary.json: what a run did, what it cost and where the time went.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace ovoid {
class RankDomain;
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
  std::uint64_t steps_on_one_thread = 0;   // one thread ran all ranges (TeamGovernor)
  std::string threads_note;                // why the run went on one thread, "" if it did not
  const RankDomain* ranks = nullptr;       // several MPI ranks: their totals and figures
};

// Returns the JSON text. status: "completed", "settled", "interrupted", or the error message.
std::string summary_json(const SimState& state, const SceneSettings& scene, const RunRecord& record,
                         const ScenePlugins& plugins, const RunCost& cost, const std::string& status,
                         const RunOptions& options);
// The same, from a Simulation's parts.
std::string summary_json(const Simulation& sim, const std::string& status, const RunOptions& options);
}  // namespace ovoid
