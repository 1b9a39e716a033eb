// Writers: output plugins called at their own interval with a read-only frame.
// They stream (nothing grows with the number of frames) and write only below
// PluginContext::output_dir.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <string>

#include "ovoid/cells.hpp"
#include "ovoid/particles.hpp"
#include "ovoid/plugin.hpp"

namespace ovoid {

// The kernel's whole state (particles, contact history, cells, fluid, time,
// random numbers), written by the checkpoint writer; `ovoid run --restart`
// reads it back.
class StateSource {
 public:
  virtual ~StateSource() = default;
  virtual void save(std::ostream& out) const = 0;
};

struct Frame {
  std::uint64_t step = 0;
  double time = 0;                        // s
  const ParticleStore* particles = nullptr;
  const CellStore* cells = nullptr;       // null when the scene has no fluid
  const Figures* monitors = nullptr;      // kinetic_energy, contacts, pressure_drop, ...
  bool final = false;                     // the last frame of the run
  const StateSource* state = nullptr;     // for checkpoints
};

class Writer : public Plugin {
 public:
  virtual void write(const Frame& frame) = 0;
  // Called once at the end, also after a failed run (so nothing written is lost).
  virtual void finish(const Frame& last, const std::string& status) = 0;
};

}  // namespace ovoid
