// What a run tallies as it goes: the phases' wall time, the warnings, the
// contact and coupling figures, the monitors and their means, the
// fluidization samples and the guards' findings. Written by the Simulation
// (the guards through it), read by the summary and the writers.
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "ovoid/plugin.hpp"
#include "sim/contact_phase.hpp"
#include "sim/coupling.hpp"
#include "sim/fluidization_record.hpp"
#include "sim/guards.hpp"

namespace ovoid {

struct PhaseInfo {
  std::string name;
  std::string bound;     // plugin or kernel routine bound to it
  std::string when;      // "every step", "every 10 steps", ...
  double seconds = 0;    // wall time spent
};

struct RunRecord {
  // A time average of one monitor (SceneSettings::average_from).
  struct Mean {
    std::string name, unit;
    double sum = 0;
    std::uint64_t samples = 0;
  };
  std::vector<PhaseInfo> phases;
  std::vector<std::string> warnings;
  ContactStats contact_stats;
  CouplingStats coupling_stats;
  std::vector<WallLoad> wall_loads;  // the particles' load on each wall, the last step
  DragTally drag;  // the drag law's batches since the run (or its restart) began
  Figures monitors;              // latest monitors
  std::vector<Mean> means;
  FluidizationRecord fluidization;  // scenes with gas: samples for summary.json
  GuardState guards;             // run-time guards (sim/guards.hpp)
  std::uint64_t non_finite = 0;  // particles found with a non-finite state
  double wall_seconds = 0;       // of Simulation::run
};

}  // namespace ovoid
