#include "parallel/team_governor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ovoid {

void TeamGovernor::reset(int ranges, int fixed) {
  *this = TeamGovernor{};
  ranges_ = std::max(ranges, 1);
  fixed_ = std::clamp(fixed, 0, ranges_);
}

int TeamGovernor::team_size() const {
  if (fixed_ > 0) return fixed_;
  if (ranges_ == 1) return 1;
  return running() == 1 ? ranges_ : 1;
}

std::uint64_t TeamGovernor::chunk_steps() const {
  if (fixed_ > 0 || ranges_ == 1) return UINT64_MAX;  // nothing to measure: one region
  double estimate = seconds_per_step_[running()];
  if (estimate <= 0) estimate = seconds_per_step_[current_];
  if (estimate <= 0) return 8;  // the first chunk: a guess, measured
  return 1 + static_cast<std::uint64_t>(std::clamp((kChunkSeconds - window_seconds_) / estimate, 0.0, 1e5));
}

void TeamGovernor::record(std::uint64_t steps, double seconds) {
  if (steps == 0) return;
  const int ran = running();
  steps_[ran] += steps;
  if (ran == 0 && !probing_) chosen_alone_ += steps;
  if (fixed_ > 0 || ranges_ == 1) return;
  // A window of kChunkSeconds at one size, over as many regions as it
  // takes (a run's regions end at its frames), is one measurement.
  window_steps_ += steps;
  window_seconds_ += seconds;
  if (window_seconds_ < kChunkSeconds) return;
  const double per_step = window_seconds_ / static_cast<double>(window_steps_);
  window_steps_ = 0;
  window_seconds_ = 0;
  if (probing_) {
    probing_ = false;
    seconds_per_step_[ran] = per_step;
    if (per_step < (1 - kMargin) * seconds_per_step_[current_]) {
      current_ = ran;  // the other size is faster now: keep it, and watch the old one closely
      probe_gap_ = kFirstProbeGap;
    } else {
      probe_gap_ = std::min(2 * probe_gap_, kMaxProbeGap);
    }
    chunks_to_probe_ = probe_gap_;
    return;
  }
  // The current size: the newer windows count more (the load and the bed change).
  double& estimate = seconds_per_step_[ran];
  estimate = estimate > 0 ? 0.5 * (estimate + per_step) : per_step;
  if (--chunks_to_probe_ <= 0) probing_ = true;
}

std::string TeamGovernor::note() const {
  if (chosen_alone_ == 0 || ranges_ == 1 || fixed_ > 0) return "";
  const double total = static_cast<double>(steps_[0] + steps_[1]);
  std::ostringstream s;
  s << std::lround(100.0 * static_cast<double>(chosen_alone_) / total) << " % of the steps ran on one thread, where "
    << ranges_ << " threads were slower (another process shared the CPUs); the results do not depend on it";
  return s.str();
}

}  // namespace ovoid
