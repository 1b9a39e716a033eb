// The samples of a scene with gas from which summary.json's "fluidization"
// figures are made (ovoid/fluidization.hpp; docs/fluidization.md): every
// 200 steps the superficial velocity, dP/W, bed height, and the packed bed
// (porosity, height) as it stood before the gas first flowed.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "ovoid/plugin.hpp"

namespace ovoid {

class FluidizationRecord {
 public:
  static constexpr unsigned interval_steps = 200;

  // One sample from the step's monitors; `all_inserted`: no insertion is to
  // come (a bed still being poured is not the packed bed).
  void sample(double time, const Figures& monitors, bool all_inserted);

  // The "fluidization" object of summary.json, from the samples and the
  // latest monitors (W and dP/W now); null when nothing was sampled.
  nlohmann::ordered_json summary(const Figures& latest, double floor_area) const;

  std::size_t samples() const { return time_.size(); }

 private:
  std::vector<double> time_, velocity_, dp_per_weight_, bed_height_;
  bool gas_started_ = false;
  bool packed_known_ = false;
  double packed_time_ = 0, packed_porosity_ = -1, packed_height_ = 0;
};

}  // namespace ovoid
