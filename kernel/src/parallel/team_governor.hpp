// How many threads run a region's ranges: all of them (one thread per
// range) or one thread alone, whichever the machine is faster at now.
//
// Why: the stages of a step meet several times a step, so a team is as
// fast as its slowest thread. When another process shares a core, the OS
// takes that core's thread away for whole time slices while the other
// thread waits; two threads then run a step slower than one. The governor
// measures the seconds per step of each team size as the run goes (the
// sizes are tried in turn, the loser less and less often) and keeps the
// faster one.
//
// The ranges stay as they are: one thread then runs every range in turn,
// with the same spills in the same order, so a run's results do not depend
// on what the governor chose (test_team_governor checks this bit for bit).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

namespace ovoid {

class TeamGovernor {
 public:
  // A measurement (a window of chunks at one size) lasts this wall time:
  // long against an OS time slice (a few ms), short against a run.
  static constexpr double kChunkSeconds = 0.04;
  // The loser is tried again after this many chunks, doubled each time it
  // loses again up to kMaxProbeGap (its cost: at most a 1/kMaxProbeGap
  // share of the run at the slower size).
  static constexpr int kFirstProbeGap = 4, kMaxProbeGap = 64;
  // The other size must be this much faster to be taken.
  static constexpr double kMargin = 0.03;

  // `ranges`: the threads asked for (one range each). fixed > 0: always
  // that many threads (tests); 0: the governor chooses.
  void reset(int ranges, int fixed = 0);
  // The team size and the step count of the next chunk (a trial of the
  // other size, now and then), and the size it keeps.
  int team_size() const;
  int chosen_size() const { return fixed_ > 0 ? fixed_ : (current_ == 1 ? ranges_ : 1); }
  int ranges() const { return ranges_; }
  std::uint64_t chunk_steps() const;
  // The chunk just run: `steps` steps at team_size() in `seconds`.
  void record(std::uint64_t steps, double seconds);
  // Steps run on one thread and on all (trials of the slower size
  // included), for the summary.
  std::uint64_t steps_alone() const { return steps_[0]; }
  std::uint64_t steps_full() const { return steps_[1]; }
  // "" when every step ran on all threads; else why some ran on one.
  std::string note() const;

 private:
  int ranges_ = 1, fixed_ = 0;
  int current_ = 1;       // 1: all threads, 0: one
  bool probing_ = false;  // the next chunk runs the other size
  int chunks_to_probe_ = kFirstProbeGap, probe_gap_ = kFirstProbeGap;
  double seconds_per_step_[2] = {0, 0};  // latest estimate of each size; 0: none yet
  std::uint64_t window_steps_ = 0;       // the measurement under way
  double window_seconds_ = 0;
  std::uint64_t steps_[2] = {0, 0};  // by size run, trials included
  std::uint64_t chosen_alone_ = 0;    // steps on one thread because it was faster
  int running() const { return probing_ ? 1 - current_ : current_; }
};

}  // namespace ovoid
