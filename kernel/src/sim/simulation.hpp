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
#include "sim/box.hpp"
#include "sim/fluidization_record.hpp"
#include "sim/contact_phase.hpp"
#include "sim/coupling.hpp"
#include "sim/guards.hpp"
#include "sim/neighbour.hpp"
#include "parallel/executor.hpp"

namespace ovoid {

class PluginRegistry;
class RankDomain;
struct RawRunFile;

struct PhaseInfo {
  std::string name;
  std::string bound;     // plugin or kernel routine bound to it
  std::string when;      // "every step", "every 10 steps", ...
  double seconds = 0;    // wall time spent
};

struct Insertion {
  std::string name;
  std::uint32_t type = 0;
  std::uint64_t count = 0;
  Vec3 lo, hi, velocity;
  double velocity_spread = 0;  // m/s, uniform in [-s, s] per component
  bool random_orientation = true;
  double time = 0;             // s
  bool done = false;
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

  // --- state (read by the summary, tests and writers) ---
  ParticleStore particles;
  std::optional<CellStore> cells;
  Box box;
  double dt = 0;               // s
  std::string dt_reason;       // how dt was chosen
  double end_time = 0;         // s
  std::uint64_t max_steps = 0; // 0: none
  double settle_speed = 0;     // m/s, 0: off
  std::uint64_t step = 0;
  double time = 0;             // s
  Vec3 gravity;
  GasProperties gas;
  int coupling_interval = 1;
  std::vector<PhaseInfo> phases;
  std::vector<std::string> left_out;   // phases / stores the scene does not need, and why
  std::vector<std::string> warnings;
  std::vector<std::pair<std::string, std::string>> plugin_names;  // kind -> name
  ContactStats contact_stats;
  CouplingStats coupling_stats;
  NeighbourList neighbours;
  Figures monitors;            // latest monitors
  std::string name;
  std::uint64_t seed = 0;             // [run] seed
  std::uint64_t scene_particles = 0;  // placed by [particle.*] sections
  // All the scene's particles: [particle.*] and every [insert.*] count.
  std::uint64_t planned_particles() const;
  std::string run_file;        // path of the run file it was built from, for messages
  std::string restart_from;    // [run] restart, resolved; "" when none
  // Time averages of the monitors from average_from (s; < 0: off), sampled
  // every average_interval steps: what converges in a chaotic fluidized bed.
  struct Mean {
    std::string name, unit;
    double sum = 0;
    std::uint64_t samples = 0;
  };
  double average_from = -1;
  std::uint64_t average_interval = 100;
  std::vector<Mean> means;
  void accumulate_means();
  // Scenes with gas: samples for summary.json's "fluidization" figures.
  FluidizationRecord fluidization;
  void sample_fluidization();
  bool all_inserted() const;  // no insertion is still to come
  double floor_area() const { return (box.hi.x - box.lo.x) * (box.hi.y - box.lo.y); }  // m^2
  double wall_seconds = 0;
  double overlap_stop_ratio = 0.5;
  std::uint64_t non_finite = 0;
  GuardState guards;           // run-time guards (sim/guards.hpp)

  // plugins (objects die before the registry that made them)
  std::unique_ptr<ContactModel> contact;
  std::unique_ptr<FluidSolver> fluid;
  std::unique_ptr<DragLaw> drag;
  std::vector<WriterSlot> writers;
  std::vector<Insertion> insertions;
  std::mt19937_64 rng;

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
  std::string plugin_of(const std::string& kind) const;
  // The run across MPI ranks (parallel/ranks); null on one rank.
  RankDomain* ranks() const { return ranks_.get(); }

 private:
  Simulation() = default;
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
