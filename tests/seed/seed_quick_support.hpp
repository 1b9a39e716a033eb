// Helpers of the seed quick-variant tests: run a sims/quick file with the
// build's ovoid, read its series.csv, summary.json and an ascii .vtp frame.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace seed_test {

struct Series {
  std::vector<std::string> names;          // monitor names without the unit
  std::vector<std::vector<double>> rows;   // NaN for an empty field
  int column(const std::string& name) const;  // -1 when absent
  double at(std::size_t row, const std::string& name) const;
  // Row whose value of `name` is nearest `value` among rows with time in [t0, t1].
  std::size_t nearest(const std::string& name, double value, double t0, double t1) const;
};

struct QuickRun {
  int status = -1;
  std::string dir, err;
  Series series;
  nlohmann::json summary;
  std::string report;  // report.html
};

// Runs sims/quick/<stem>.ini (one thread) into a fresh temporary folder.
QuickRun run_quick(const std::string& stem);

// The axis_a point data (3 per particle) of an ascii .vtp file.
std::vector<double> vtp_axis_a(const std::string& path);

}  // namespace seed_test
