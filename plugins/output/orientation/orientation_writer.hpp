// orientation: angular distributions of body axis a on the X-O-Y, X-O-Z and
// Y-O-Z planes (the seed's Figure 5) in <prefix>orientation.csv and
// <prefix>orientation.svg, and the orientation tensor's order parameter in
// report(). Both files are rewritten (atomically) after every frame, so they
// always hold the result so far; at the end they hold the final frame, or
// every frame with accumulate = true. The counts are the writer's state in a
// checkpoint, so an accumulating count goes on over a restart.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "output_common/orientation_stats.hpp"
#include "ovoid/writer.hpp"

namespace ovoid::output {

class OrientationWriter final : public Writer {
 public:
  static void declare(ParamSpecs& specs);
  OrientationWriter(const ParamSet& params, const PluginContext& ctx);

  void write(const Frame& frame) override;
  void finish(const Frame& last, const std::string& status) override;
  void report(Figures& figures) const override;
  void save_state(std::ostream& out) const override;
  void load_state(std::istream& in) override;

  const OrientationStats& stats() const { return stats_; }

 private:
  void save() const;
  std::string csv() const;
  std::string caption() const;

  std::string csv_path_, svg_path_;
  bool accumulate_ = false;
  OrientationStats stats_;
  std::optional<std::uint64_t> last_step_;
  double last_time_ = 0;
  std::uint64_t frames_ = 0;
};

}  // namespace ovoid::output
