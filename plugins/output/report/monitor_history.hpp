// The report's time series: every monitor of every frame, in bounded memory.
// Rows hold the mean of `stride` consecutive frames (time and each monitor).
// When the rows reach the capacity, neighbouring pairs are merged and the
// stride doubles, so at most `capacity` rows (plus one filling row) are kept
// however long the run, and every row stands for the same number of frames.
#pragma once
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <string>
#include <vector>

#include "ovoid/plugin.hpp"

namespace ovoid::output {

class MonitorHistory {
 public:
  // capacity: even, at least 4. max_columns bounds the number of monitors kept.
  explicit MonitorHistory(std::size_t capacity, std::size_t max_columns = 64);

  // One frame; monitors may be null (only the time is kept).
  void add(double time, const Figures* monitors);

  std::size_t frames() const { return frames_; }        // frames added
  std::size_t stride() const { return stride_; }        // frames per full row
  std::size_t stored_rows() const { return times_.size(); }
  std::size_t capacity() const { return capacity_; }
  std::size_t ignored_monitors() const { return ignored_.size(); }
  bool has(const std::string& name) const { return index_of(name) >= 0; }
  std::string unit(const std::string& name) const;

  // The series to plot: the full rows and, when frames are waiting for their
  // row to fill, their mean as the last point. NaN where a monitor was absent.
  std::vector<double> times() const;
  std::vector<double> column(const std::string& name) const;

  // The whole history, binary, for a checkpoint; load replaces this history
  // with a saved one of the same capacity (throws std::runtime_error otherwise:
  // its rows could not be merged to another capacity exactly).
  void save(std::ostream& out) const;
  void load(std::istream& in);

 private:
  struct Column {
    std::string name, unit;
    std::vector<double> rows;
    double pending_sum = 0;
    std::size_t pending_count = 0;
  };
  int index_of(const std::string& name) const;
  void push_pending();
  void merge_pairs();

  std::size_t capacity_, max_columns_;
  std::vector<double> times_;
  std::vector<Column> columns_;
  std::vector<std::string> ignored_;
  double pending_time_ = 0;
  std::size_t pending_frames_ = 0;
  std::size_t stride_ = 1;
  std::size_t frames_ = 0;
};

}  // namespace ovoid::output
