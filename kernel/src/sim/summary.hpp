// summary.json: what a run did, what it cost and where the time went.
#pragma once
#include <string>

namespace ovoid {
class Simulation;
struct RunOptions;
// Returns the JSON text. status: "completed", "settled", "interrupted", or the error message.
std::string summary_json(const Simulation& sim, const std::string& status, const RunOptions& options);
}  // namespace ovoid
