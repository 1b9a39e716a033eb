#include "monitor_history.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "output_common/state_io.hpp"

namespace ovoid::output {

namespace {
constexpr double missing = std::numeric_limits<double>::quiet_NaN();

// Mean of two row values where a missing one (NaN) does not count.
double merged(double a, double b) {
  if (std::isnan(a)) return b;
  if (std::isnan(b)) return a;
  return 0.5 * (a + b);
}
}  // namespace

MonitorHistory::MonitorHistory(std::size_t capacity, std::size_t max_columns)
    : capacity_(capacity), max_columns_(max_columns) {
  if (capacity < 4 || capacity % 2 != 0)
    throw std::invalid_argument("monitor history: capacity must be even and at least 4, got " +
                                std::to_string(capacity));
  times_.reserve(capacity);
}

int MonitorHistory::index_of(const std::string& name) const {
  for (std::size_t k = 0; k < columns_.size(); ++k)
    if (columns_[k].name == name) return static_cast<int>(k);
  return -1;
}

std::string MonitorHistory::unit(const std::string& name) const {
  const int k = index_of(name);
  return k < 0 ? std::string() : columns_[k].unit;
}

void MonitorHistory::add(double time, const Figures* monitors) {
  if (monitors)
    for (const Figure& f : monitors->all()) {
      int k = index_of(f.name);
      if (k < 0) {
        if (columns_.size() >= max_columns_) {
          bool known = false;
          for (const auto& n : ignored_) known = known || n == f.name;
          if (!known) ignored_.push_back(f.name);
          continue;
        }
        columns_.push_back({f.name, f.unit, std::vector<double>(times_.size(), missing), 0, 0});
        columns_.back().rows.reserve(capacity_);
        k = static_cast<int>(columns_.size()) - 1;
      }
      if (!std::isfinite(f.value)) continue;
      columns_[k].pending_sum += f.value;
      ++columns_[k].pending_count;
    }
  pending_time_ += time;
  ++pending_frames_;
  ++frames_;
  if (pending_frames_ < stride_) return;
  push_pending();
  if (times_.size() >= capacity_) merge_pairs();
}

void MonitorHistory::push_pending() {
  times_.push_back(pending_time_ / static_cast<double>(pending_frames_));
  for (Column& c : columns_) {
    c.rows.push_back(c.pending_count ? c.pending_sum / static_cast<double>(c.pending_count) : missing);
    c.pending_sum = 0;
    c.pending_count = 0;
  }
  pending_time_ = 0;
  pending_frames_ = 0;
}

void MonitorHistory::merge_pairs() {
  const std::size_t half = times_.size() / 2;
  for (std::size_t i = 0; i < half; ++i) times_[i] = 0.5 * (times_[2 * i] + times_[2 * i + 1]);
  times_.resize(half);
  for (Column& c : columns_) {
    for (std::size_t i = 0; i < half; ++i) c.rows[i] = merged(c.rows[2 * i], c.rows[2 * i + 1]);
    c.rows.resize(half);
  }
  stride_ *= 2;
}

std::vector<double> MonitorHistory::times() const {
  std::vector<double> t = times_;
  if (pending_frames_ > 0) t.push_back(pending_time_ / static_cast<double>(pending_frames_));
  return t;
}

std::vector<double> MonitorHistory::column(const std::string& name) const {
  const int k = index_of(name);
  const std::size_t n = times_.size() + (pending_frames_ > 0 ? 1 : 0);
  if (k < 0) return std::vector<double>(n, missing);
  const Column& c = columns_[k];
  std::vector<double> v = c.rows;
  if (pending_frames_ > 0)
    v.push_back(c.pending_count ? c.pending_sum / static_cast<double>(c.pending_count) : missing);
  return v;
}

void MonitorHistory::save(std::ostream& out) const {
  using namespace state;
  put(out, static_cast<std::uint64_t>(capacity_));
  put(out, static_cast<std::uint64_t>(columns_.size()));
  for (const Column& c : columns_) {
    put(out, c.name); put(out, c.unit); put(out, c.rows);
    put(out, c.pending_sum); put(out, static_cast<std::uint64_t>(c.pending_count));
  }
  put(out, times_); put(out, ignored_); put(out, pending_time_);
  put(out, static_cast<std::uint64_t>(pending_frames_));
  put(out, static_cast<std::uint64_t>(stride_));
  put(out, static_cast<std::uint64_t>(frames_));
}

void MonitorHistory::load(std::istream& in) {
  using namespace state;
  std::uint64_t capacity = 0, n = 0, count = 0;
  get(in, capacity);
  if (capacity != capacity_)
    throw std::runtime_error("the saved history keeps " + std::to_string(capacity) + " points per series, the run file " +
                             std::to_string(capacity_) + " (max_points): restart with the same max_points");
  n = get_size(in, 1);
  std::vector<Column> columns(n);
  for (Column& c : columns) {
    get(in, c.name); get(in, c.unit); get(in, c.rows); get(in, c.pending_sum); get(in, count);
    c.pending_count = count;
  }
  get(in, times_); get(in, ignored_); get(in, pending_time_);
  get(in, count); pending_frames_ = count;
  get(in, count); stride_ = count;
  get(in, count); frames_ = count;
  for (const Column& c : columns)
    if (c.rows.size() != times_.size()) throw std::runtime_error("the saved history is damaged (rows of unequal length)");
  if (stride_ == 0 || times_.size() >= capacity_) throw std::runtime_error("the saved history is damaged");
  columns_ = std::move(columns);
}

}  // namespace ovoid::output
