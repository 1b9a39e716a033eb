// A scene built from a validated run file, and the step loop that runs it.
// The step is a list of phases; a phase with nothing bound is left out:
//   integrate (first half kick + drift), neighbour, contact, couple,
//   fluid (every coupling_interval steps), fluid_forces, integrate (second
//   half kick), output. Each phase is timed.
#pragma once
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "ovoid/cells.hpp"
#include "ovoid/contact.hpp"
#include "ovoid/drag.hpp"
#include "ovoid/fluid.hpp"
#include "ovoid/particles.hpp"
#include "ovoid/writer.hpp"
#include "sim/fluidization_record.hpp"
#include "sim/contact_phase.hpp"
#include "sim/coupling.hpp"
#include "sim/guards.hpp"
#include "sim/scene_settings.hpp"
#include "sim/sim_state.hpp"
#include "parallel/executor.hpp"

namespace ovoid {

class PluginRegistry;
struct RawRunFile;

struct PhaseInfo {
  std::string name;
  std::string bound;     // plugin or kernel routine bound to it
  std::string when;      // "every step", "every 10 steps", ...
  double seconds = 0;    // wall time spent
};

struct WriterSlot {
  std::string label, name;
  std::uint64_t interval = 1000;
  std::unique_ptr<Writer> writer;
  // The writer's save_state from before it got the frame of step state_step:
  // what a checkpoint of that step holds (writer.hpp).
  std::string state_before_frame;
  std::optional<std::uint64_t> state_step;
};

struct RunOptions {
  std::string output_dir;
  int threads = 1;         // threads used
  int threads_asked = 1;   // --threads
  std::string threads_reason;  // why fewer were used than asked (threads_for_scene)
  std::vector<std::string> overrides;  // --set, for the summary
};

class Simulation : public StateSource {
 public:
  // Validates the whole run file (both passes) and builds the scene; throws
  // InputError for bad input. Nothing is written to disk here.
  static std::unique_ptr<Simulation> build(const RawRunFile& file, PluginRegistry& registry,
                                           const RunOptions& options);
  ~Simulation() override;

  // The phase plan and what the scene leaves out (for `ovoid check`).
  std::string plan() const;
  // "2000 steps": how many steps the run will take (logged before a run).
  std::string steps_text() const;
  // Runs to the end time (or settling). Calls progress(fraction, this) now and then.
  // Returns "completed", "settled", "interrupted" (stop_requested() turned
  // true: the run ends after the current step, with its final frame, as a
  // completed one does) or throws RunError after calling writers' finish.
  std::string run(const std::function<void(double)>& progress);
  // Polled once per step; empty: never stop early (set by `ovoid run` for
  // SIGINT, SIGTERM and SIGHUP).
  std::function<bool()> stop_requested;
  // Polled before each writer's final frame and finish; true skips what is
  // left of them (`ovoid run` on a later second signal, sim/stop_signals.hpp).
  std::function<bool()> skip_final_output;
  // Checkpoints: the whole state, binary (StateSource::save), and restoring it
  // into a scene built from the same run file. After restore(), run()
  // continues from the checkpoint's step: it calls the writers' resume and
  // hands them that step's frame again (writer.hpp).
  void save(std::ostream& out) const override;
  // Throws DamagedCheckpoint (sim/binary_io.hpp) for a file that is not whole
  // (`--restart DIR` then tries an older one; the Simulation must be built
  // anew), InputError for one the run file contradicts or whose state is
  // not one to go on from.
  void restore(std::istream& in);

  // The state a step changes and the scene as built, read-only.
  const SimState& state() const { return state_; }
  const SceneSettings& scene() const { return scene_; }
  // For tests that plant a state (a NaN, a particle pushed out of the box)
  // and see what the step, the guards or a checkpoint make of it.
  ParticleStore& particles_mut() { return state_.particles; }
  std::vector<double>& pair_history_mut() { return state_.neighbours.history; }

  // --- what the run tallies (read by the summary, tests and writers) ---
  std::vector<PhaseInfo> phases;
  std::vector<std::string> warnings;
  ContactStats contact_stats;
  CouplingStats coupling_stats;
  Figures monitors;            // latest monitors
  // Time averages of the monitors from SceneSettings::average_from.
  struct Mean {
    std::string name, unit;
    double sum = 0;
    std::uint64_t samples = 0;
  };
  std::vector<Mean> means;
  void accumulate_means();
  // Scenes with gas: samples for summary.json's "fluidization" figures.
  FluidizationRecord fluidization;
  void sample_fluidization();
  bool all_inserted() const;  // no insertion is still to come
  double wall_seconds = 0;
  std::uint64_t non_finite = 0;
  GuardState guards;           // run-time guards (sim/guards.hpp)

  // plugins (objects die before the registry that made them)
  std::unique_ptr<ContactModel> contact;
  std::unique_ptr<FluidSolver> fluid;
  std::unique_ptr<DragLaw> drag;
  std::vector<WriterSlot> writers;

  void compute_monitors();
  void insert_due();
  std::size_t memory_bytes() const;
  // One step, or `steps` steps in one parallel region (public for tests,
  // the study and the bench commands).
  void advance();
  void advance(std::uint64_t steps);
  const ParticleRanges& particle_ranges() const { return executor_.ranges(); }
  void initial_forces();  // phases, insertion at t = 0, forces of the first state
  void setup_phases();

 private:
  Simulation() = default;
  SimState state_;
  SceneSettings scene_;
  void timed(std::size_t phase, const std::function<void()>& work);
  // A new cut; `group`: then group each range's border particles at its ends.
  void balance_ranges(bool group = true);
  void after_list_build();
  void group_borders();
  bool list_outlasts(double steps) const;
  void renumber_others(const std::vector<std::uint32_t>& order);
  // What a step's first pass found, for the rest of the step (sim/step.cpp).
  struct StepFlags {
    std::atomic<bool> finite{true}, tail_finite{true}, moved{false};
    void clear() {
      finite.store(true, std::memory_order_relaxed);
      tail_finite.store(true, std::memory_order_relaxed);
      moved.store(false, std::memory_order_relaxed);
    }
  };
  void first_pass(std::size_t begin, std::size_t end, StepFlags& flags);
  bool last_pass(std::size_t begin, std::size_t end);
  void finish_step(Team& team, StepFlags& flags);
  bool step_on(Team& team);
  void step_books(StepFlags& flags, bool moved, bool couples_now);
  void prepare_contacts();
  void settle_books();
  void couple_on(Team& team);
  void lap(const Team& team, std::size_t phase);
  StepFlags step_flags_[2];
  std::atomic<bool> overlapped_{false};  // a sweep of this step overlapped beyond overlap_stop_ratio
  bool list_due_ = false;       // this step builds the list (step_books)
  bool books_pending_ = false;  // the last step's end is for the next step's books (settle_books)
  std::chrono::steady_clock::time_point lap_mark_;
  std::uint64_t steps_to_next_event() const;
  Frame frame(bool final) const;
  void write_frame(bool final);
  void resume_writers();
  void finish_writers(const std::string& status, bool failed);
  void keep_state_before_frame(WriterSlot& slot);
  std::string writer_state(const WriterSlot& slot) const;
  void save_writers(std::ostream& out) const;
  void load_writers(std::istream& in);
  // Removes the particles whose centres are beyond an open face (sim/outflow.cpp);
  // true when it removed any.
  bool remove_escaped();
  ContactPhase contact_phase_;
  Executor executor_;  // the threads, their ranges of particles (parallel/executor.hpp)
  Coupling coupling_;
  std::size_t ph_integrate_ = 0, ph_neighbour_ = 0, ph_contact_ = 0, ph_couple_ = 0, ph_fluid_ = 0,
              ph_fluid_forces_ = 0, ph_output_ = 0;
  bool has_fluid_phase_ = false;
  bool restored_ = false;
  // Particles were inserted since the last couple phase: their porosity
  // appeared without displacing gas (FluidSolver::reset_porosity_history).
  bool porosity_history_stale_ = false;
  friend struct SceneBuilder;
};

}  // namespace ovoid
