#include "ovoid/schedule.hpp"

#include <stdexcept>

#include "core/text.hpp"

namespace ovoid {

TimeSchedule TimeSchedule::parse(const std::string& text) {
  TimeSchedule s;
  double constant = 0;
  if (parse_double(trim(text), constant)) return TimeSchedule(constant);
  for (const auto& item : split(text, ',')) {
    const auto parts = split(item, ':');
    double t = 0, v = 0;
    if (parts.size() != 2 || !parse_double(parts[0], t) || !parse_double(parts[1], v))
      throw std::invalid_argument("'" + item + "' is not time:value (e.g. 0:0.5, 2:1.5)");
    if (!s.points_.empty() && t <= s.points_.back().first)
      throw std::invalid_argument("times must increase, but " + parts[0] + " follows " +
                                  std::to_string(s.points_.back().first));
    s.points_.emplace_back(t, v);
  }
  if (s.points_.empty()) throw std::invalid_argument("empty schedule");
  return s;
}

double TimeSchedule::at(double t) const {
  if (points_.empty()) return 0;
  if (t <= points_.front().first) return points_.front().second;
  for (std::size_t k = 1; k < points_.size(); ++k) {
    const auto& [t1, v1] = points_[k];
    if (t <= t1) {
      const auto& [t0, v0] = points_[k - 1];
      return v0 + (v1 - v0) * (t - t0) / (t1 - t0);
    }
  }
  return points_.back().second;
}

}  // namespace ovoid
