// The run loop: the batches of steps between events (frames, samples of
// the means and of the fluidization figures, the progress and settle check,
// the end), the writers' frames, and the stop requests of `ovoid run`.
#include <algorithm>
#include <chrono>

#include "sim/scene_checks.hpp"
#include "parallel/ranks/rank_domain.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}
}  // namespace

void Simulation::set_stop_checks(std::function<bool()> stop_requested, std::function<bool()> skip_final_output) {
  stop_requested_ = std::move(stop_requested);
  skip_final_output_ = std::move(skip_final_output);
}

void Simulation::timed(std::size_t phase, const std::function<void()>& work) {
  const auto t0 = Clock::now();
  work();
  record_.phases[phase].seconds += seconds_since(t0);
}

Frame Simulation::frame(bool final) const {
  const CellStore* cells = state_.cells ? &*state_.cells : nullptr;
  return Frame{state_.step, state_.time, &state_.particles, cells, &record_.monitors, final, this};
}

void Simulation::write_frame(bool final) {
  if (plugins_.writers.empty()) return;
  timed(ph_output_, [&] {
    compute_monitors();
    const Frame f = frame(final);
    for (auto& w : plugins_.writers) {
      if (final && skip_final_output_ && skip_final_output_()) break;
      if (w.writer && (final || state_.step % w.interval == 0)) {
        keep_state_before_frame(w);
        w.writer->write(f);
      }
    }
  });
}

void Simulation::resume_writers() {
  compute_monitors();
  const Frame at = frame(false);
  for (auto& w : plugins_.writers)
    if (w.writer) w.writer->resume(at);
}

// After a failure (failed) a writer's own error must not hide the run's, nor
// keep the other writers from saving what they hold.
void Simulation::finish_writers(const std::string& status, bool failed) {
  compute_monitors();
  const Frame last = frame(true);
  for (auto& w : plugins_.writers) {
    if (!w.writer) continue;
    if (skip_final_output_ && skip_final_output_()) break;
    try {
      keep_state_before_frame(w);
      w.writer->finish(last, status);
    } catch (...) {
      if (!failed) throw;
    }
  }
}

std::string Simulation::run(const std::function<void(double)>& progress) {
  const auto t0 = Clock::now();
  std::string status = "completed";
  try {
    if (restored_) resume_writers();
    else initial_forces();
    // A checkpoint of a sampling step was written before that step's sample
    // (the frames come first): the continued run takes it, as the
    // uninterrupted one did.
    if (restored_ && state_.cells && record_.fluidization.due(state_.step)) sample_fluidization();
    // After a restart this is the checkpoint's own step once more: the
    // writers' restored states are from before its frame (writer.hpp), and a
    // writer whose files already hold it skips it.
    write_frame(false);
    auto done = [&] {
      return (scene_.max_steps > 0 && state_.step >= scene_.max_steps) ||
             (scene_.end_time > 0 && state_.time >= scene_.end_time - 0.5 * state_.dt);
    };
    const auto total = static_cast<std::uint64_t>(planned_steps(state_, scene_));
    while (!done()) {
      advance(steps_to_next_event());
      bool stopping = stop_requested_ && stop_requested_();
      if (ranks_) stopping = ranks_->any(stopping);  // a signal reaches the ranks at different steps
      if (stopping) status = "interrupted";  // the final frame below is this step's
      if (!plugins_.writers.empty() && !stopping) {
        bool due = false;
        for (const auto& w : plugins_.writers) due = due || state_.step % w.interval == 0;
        if (due) write_frame(false);
      }
      if (scene_.average_from >= 0 && state_.time >= scene_.average_from - 0.5 * state_.dt &&
          state_.step % scene_.average_interval == 0)
        accumulate_means();
      if (stopping) break;
      if (state_.step % 200 == 0) {
        progress(total ? static_cast<double>(state_.step) / total : 0);
        static_assert(FluidizationRecord::interval_steps == 200, "sampled with the progress check");
        if (state_.cells) sample_fluidization();
        if (scene_.settle_speed > 0) {
          if (!state_.cells) compute_monitors();  // else just computed for the sample
          const Figure* rms = record_.monitors.find("rms_speed");
          if (all_inserted() && rms && rms->value < scene_.settle_speed) { status = "settled"; break; }
        }
      }
    }
  } catch (const std::exception& e) {
    record_.wall_seconds = seconds_since(t0);
    if (ranks_) ranks_->fail(e);  // the other ranks end at their next exchange
    finish_writers(e.what(), true);
    throw;
  }
  write_frame(true);
  finish_writers(status, false);
  if (ranks_) ranks_->gather_figures(*this);
  record_.wall_seconds = seconds_since(t0);
  progress(1.0);
  return status;
}

// Steps until the run loop has work between steps: a frame, a sample of the
// means, the progress and settle check, the end of the run; at most
// kBatch, so that a stop request is seen within that many steps.
std::uint64_t Simulation::steps_to_next_event() const {
  constexpr std::uint64_t kBatch = 25, kCheck = 200;
  const auto to_multiple = [this](std::uint64_t m) { return m - state_.step % m; };
  std::uint64_t k = std::min(kBatch, to_multiple(kCheck));
  for (const auto& w : plugins_.writers) k = std::min(k, to_multiple(w.interval));
  if (scene_.average_from >= 0) k = std::min(k, to_multiple(scene_.average_interval));
  if (scene_.max_steps > 0) k = std::min(k, scene_.max_steps > state_.step ? scene_.max_steps - state_.step : 1);
  if (scene_.end_time > 0) {
    // done() at time >= end_time - dt/2; stop two steps short of it (time
    // sums dt step by step) and go on one step at a time
    const double left = (scene_.end_time - 0.5 * state_.dt - state_.time) / state_.dt;
    k = std::min(k, left > 3 ? static_cast<std::uint64_t>(left) - 2 : 1);
  }
  return std::max<std::uint64_t>(k, 1);
}

void Simulation::sample_fluidization() {
  compute_monitors();
  record_.fluidization.sample(state_.step, state_.time, record_.monitors, all_inserted());
}

void Simulation::accumulate_means() {
  compute_monitors();
  std::vector<RunRecord::Mean>& means = record_.means;
  for (const auto& f : record_.monitors.all()) {
    auto it = std::find_if(means.begin(), means.end(), [&](const RunRecord::Mean& m) { return m.name == f.name; });
    if (it == means.end()) it = means.insert(means.end(), RunRecord::Mean{f.name, f.unit, 0, 0});
    it->sum += f.value;
    ++it->samples;
  }
}

}  // namespace ovoid
