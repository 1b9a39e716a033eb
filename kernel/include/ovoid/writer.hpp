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

// A writer creates or truncates its files at its first write (or in resume),
// never in its constructor: a restarted run is built before it is known to
// continue, and must not lose the files of the run it continues.
//
// Checkpoints hold each writer's save_state from just before the frame of the
// checkpoint's step S reached it (the kernel keeps a copy as it hands the
// frame over), whatever the order of the writers and whether S was the last
// frame of the run. A continued run restores those states (by the writer's
// run-file section, [output.LABEL]; a writer with none saved starts empty),
// calls resume(frame S) and then hands frame S again to the writers due at S.
// A writer's save_state is thus called before every frame it gets: keep it
// small (a history of bounded size, counters), never the files it wrote.
class Writer : public Plugin {
 public:
  virtual void write(const Frame& frame) = 0;
  // Called once at the end, also after a failed run (so nothing written is lost).
  virtual void finish(const Frame& last, const std::string& status) = 0;
  // Called once after a checkpoint of step at.step was restored, before any
  // write: the run continues from at.step in this writer's output folder,
  // which may hold the files of the earlier run, also of steps past at.step
  // when that run went on after its checkpoint. Keep what belongs to steps up
  // to at.step and drop the rest, so the files end as an uninterrupted run's.
  // A writer may see frame at.step again right after (see above).
  virtual void resume(const Frame& /*at*/) {}
};

}  // namespace ovoid
