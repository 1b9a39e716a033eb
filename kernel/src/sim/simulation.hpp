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
#include <string>
#include <vector>

#include "ovoid/writer.hpp"
#include "sim/contact_phase.hpp"
#include "sim/coupling.hpp"
#include "sim/run_record.hpp"
#include "sim/scene_plugins.hpp"
#include "sim/scene_settings.hpp"
#include "sim/sim_state.hpp"
#include "parallel/executor.hpp"

namespace ovoid {

class PluginRegistry;
class RankDomain;
struct RawRunFile;

struct RunOptions {
  std::string output_dir;
  int threads = 1;         // threads used
  int threads_asked = 1;   // --threads
  std::string threads_reason;  // why fewer were used than asked (threads_for_scene)
  std::vector<std::string> overrides;  // --set, for the summary
};

// Holds the parts of a run, each with one job: the state a step changes
// (SimState), the scene as built (SceneSettings, filled by SceneBuilder),
// what the run tallies (RunRecord) and the plugins (ScenePlugins). Readers
// get them const; the run loop (sim/run_loop.cpp), the step (sim/step.cpp)
// and checkpoints (sim/checkpoint.cpp) are the ones that change them.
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
  // stop_requested is polled once per step; empty: never stop early (set
  // by `ovoid run` for SIGINT, SIGTERM and SIGHUP). skip_final_output is
  // polled before each writer's final frame and finish; true skips what is
  // left of them (`ovoid run` on a later second signal, sim/stop_signals.hpp).
  void set_stop_checks(std::function<bool()> stop_requested, std::function<bool()> skip_final_output);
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

  // The parts, read-only.
  const SimState& state() const { return state_; }
  const SceneSettings& scene() const { return scene_; }
  const RunRecord& record() const { return record_; }
  const ScenePlugins& plugins() const { return plugins_; }

  // For tests that plant a state (a NaN, a particle pushed out of the box)
  // and see what the step, the guards or a checkpoint make of it.
  ParticleStore& particles_mut() { return state_.particles; }
  std::vector<double>& pair_history_mut() { return state_.neighbours.history; }
  // A warning found outside the run (a restart that passed over a damaged
  // checkpoint), for summary.json's warning_messages.
  void add_warning(const std::string& message) { record_.warnings.push_back(message); }
  // Phase times from zero again (a bench that times only later steps).
  void reset_phase_times();

  // The monitors of the state now into record().monitors (run_monitors),
  // each particle's contacts counted first.
  void compute_monitors();
  std::size_t memory_bytes() const;
  // One step, or `steps` steps in one parallel region (public for tests,
  // the study and the bench commands).
  void advance();
  void advance(std::uint64_t steps);
  const ParticleRanges& particle_ranges() const { return executor_.ranges(); }
  const TeamGovernor& team_governor() const { return executor_.governor(); }
  // 0: the executor chooses each region's team size; n: always n threads (tests).
  void fix_team_size(int threads) { executor_.fix_team_size(threads); }
  void initial_forces();  // phases, insertion at t = 0, forces of the first state
  // The run across MPI ranks (parallel/ranks); null on one rank.
  RankDomain* ranks() const { return ranks_.get(); }

 private:
  Simulation() = default;
  SimState state_;
  SceneSettings scene_;
  RunRecord record_;
  ScenePlugins plugins_;
  std::function<bool()> stop_requested_, skip_final_output_;
  void setup_phases();
  void insert_due();
  bool all_inserted() const;  // no insertion is still to come
  void accumulate_means();
  void sample_fluidization();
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
  std::unique_ptr<RankDomain> ranks_;
  friend struct SceneBuilder;
  friend class RankDomain;
};

}  // namespace ovoid
