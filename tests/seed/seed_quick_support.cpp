#include "seed_quick_support.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "ovoid_testing.hpp"

namespace seed_test {

using namespace ovoid::testing;

int Series::column(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<int>(i);
  return -1;
}

double Series::at(std::size_t row, const std::string& name) const {
  const int c = column(name);
  if (c < 0) throw std::runtime_error("series has no column " + name);
  return rows.at(row).at(static_cast<std::size_t>(c));
}

std::size_t Series::nearest(const std::string& name, double value, double t0, double t1) const {
  std::size_t best = rows.size();
  double gap = std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const double t = at(r, "time");
    if (t < t0 || t > t1) continue;
    const double g = std::fabs(at(r, name) - value);
    if (g < gap) { gap = g; best = r; }
  }
  if (best == rows.size()) throw std::runtime_error("no series row in the time window");
  return best;
}

namespace {
Series read_series(const std::string& path) {
  Series s;
  std::istringstream in(read_file(path));
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    if (header) {
      for (auto c : cells) s.names.push_back(c.substr(0, c.find(" [")));
      header = false;
      continue;
    }
    std::vector<double> row;
    for (const auto& c : cells) row.push_back(c.empty() ? std::nan("") : std::stod(c));
    row.resize(s.names.size(), std::nan(""));
    s.rows.push_back(row);
  }
  return s;
}
}  // namespace

QuickRun run_quick(const std::string& stem) {
  QuickRun r;
  r.dir = temp_dir("seed-" + stem);
  const auto res = run_ovoid({"run", source_dir() + "/sims/quick/" + stem + ".ini", "--out", r.dir, "--force",
                              "--threads", "1", "--quiet"});
  r.status = res.status;
  r.err = res.err;
  if (r.status != 0) return r;
  r.series = read_series(r.dir + "/series.csv");
  r.summary = nlohmann::json::parse(read_file(r.dir + "/summary.json"));
  r.report = read_file(r.dir + "/report.html");
  return r;
}

std::vector<double> vtp_axis_a(const std::string& path) {
  const std::string x = read_file(path);
  const auto name = x.find("Name=\"axis_a\"");
  if (name == std::string::npos) throw std::runtime_error(path + " has no axis_a array");
  const auto start = x.find('>', name) + 1;
  const auto end = x.find('<', start);
  std::istringstream in(x.substr(start, end - start));
  std::vector<double> v;
  double d;
  while (in >> d) v.push_back(d);
  return v;
}

}  // namespace seed_test
