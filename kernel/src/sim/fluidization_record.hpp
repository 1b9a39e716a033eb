// The samples of a scene with gas from which summary.json's "fluidization"
// figures are made (ovoid/fluidization.hpp; docs/fluidization.md): every
// 200 steps the superficial velocity, dP/W, bed height, and the packed bed
// (porosity, height) as it stood before the gas first flowed.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ovoid/plugin.hpp"

namespace ovoid {

class FluidizationRecord {
 public:
  static constexpr unsigned interval_steps = 200;

  // One sample of step `step` from its monitors (a step sampled already is
  // not sampled again); `all_inserted`: no insertion is to come (a bed still
  // being poured is not the packed bed).
  void sample(std::uint64_t step, double time, const Figures& monitors, bool all_inserted);
  bool due(std::uint64_t step) const { return step % interval_steps == 0 && (!last_step_ || *last_step_ != step); }

  // The "fluidization" object of summary.json, from the samples and the
  // latest monitors (W and dP/W now); null when nothing was sampled.
  nlohmann::ordered_json summary(const Figures& latest, double floor_area) const;

  std::size_t samples() const { return time_.size(); }

  // The samples in a checkpoint, so that a continued run's figures cover
  // the whole run; load throws InputError on a damaged record.
  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  std::vector<double> time_, velocity_, dp_per_weight_, bed_height_;
  std::optional<std::uint64_t> last_step_;
  bool gas_started_ = false;
  bool packed_known_ = false;
  double packed_time_ = 0, packed_porosity_ = -1, packed_height_ = 0;
};

}  // namespace ovoid
