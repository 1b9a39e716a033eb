// A piecewise-linear function of time, e.g. an inlet velocity that steps or
// ramps up and down so one run traces pressure drop against velocity.
// Text form: "t0:v0, t1:v1, ..." (s : value); constant before t0 and after tn.
#pragma once
#include <string>
#include <utility>
#include <vector>

namespace ovoid {

class TimeSchedule {
 public:
  TimeSchedule() = default;
  explicit TimeSchedule(double constant) : points_{{0.0, constant}} {}
  // Throws std::invalid_argument naming what is wrong (order, format).
  static TimeSchedule parse(const std::string& text);
  double at(double t) const;
  bool constant() const { return points_.size() <= 1; }
  const std::vector<std::pair<double, double>>& points() const { return points_; }
 private:
  std::vector<std::pair<double, double>> points_;
};

}  // namespace ovoid
