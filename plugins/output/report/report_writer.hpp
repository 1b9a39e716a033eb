// report: one self-contained HTML page per run, <prefix>report.html in the
// output folder (inline SVG and CSS, nothing fetched). It holds the run's
// status and latest monitors, line plots of the monitors against time (and
// pressure drop against superficial velocity), a side view of the particles
// coloured by speed and the orientation roses of axis a. Every frame's
// monitors are collected (in bounded memory, MonitorHistory); the page is
// rewritten atomically at most every `refresh` s of wall time while the run
// goes, and always at finish() with the final status. The history is the
// writer's state in a checkpoint, so a continued run's page (in the same
// folder or another) shows the whole run.
#pragma once
#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "monitor_history.hpp"
#include "ovoid/writer.hpp"

namespace ovoid::output {

class ReportWriter final : public Writer {
 public:
  static void declare(ParamSpecs& specs);
  ReportWriter(const ParamSet& params, const PluginContext& ctx);

  void write(const Frame& frame) override;
  void finish(const Frame& last, const std::string& status) override;
  void report(Figures& figures) const override;
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;

  const MonitorHistory& history() const { return history_; }
  const std::string& path() const { return path_; }
  std::uint64_t rewrites() const { return rewrites_; }

 private:
  bool record(const Frame& frame);  // false: this step was recorded already
  void render(const Frame& frame, const std::string& status, bool final);
  double bed_weight_per_area(const Frame& frame) const;

  using Clock = std::chrono::steady_clock;
  std::string path_, title_, run_name_;
  std::size_t max_particles_drawn_;
  double refresh_;
  PluginContext ctx_;
  MonitorHistory history_;
  std::optional<std::uint64_t> last_step_;
  Clock::time_point started_, last_render_;
  std::uint64_t rewrites_ = 0;
};

}  // namespace ovoid::output
