// The reports of a study: terminal table, study.csv and study.svg.
#include <algorithm>
#include <cstdio>
#include <sstream>

#include "ovoid/svg.hpp"
#include "study/study.hpp"

namespace ovoid::study {

namespace {
std::string fmt(const char* f, double v) {
  char b[48];
  std::snprintf(b, sizeof b, f, v);
  return b;
}
std::string opt(const char* f, const std::optional<double>& v, const std::string& none) {
  return v ? fmt(f, *v) : none;
}
std::string error_name(const StudyResult& r, std::size_t k) {
  return r.plan.quantities[k] + (r.absolute[k] ? "_abs_error" : "_rel_error");
}
std::vector<double> reference_values(const StudyResult& r) {
  if (r.plan.reference_kind == "finest" && r.plan.reference_row < r.rows.size())
    return r.rows[r.plan.reference_row].q;
  return r.plan.reference;
}
}  // namespace

std::string table_text(const StudyResult& r) {
  const StudyPlan& p = r.plan;
  std::vector<std::vector<std::string>> cells;
  std::vector<std::string> head = {"#", p.dotted(), "wall s"};
  for (std::size_t k = 0; k < p.quantities.size(); ++k) {
    head.push_back(p.quantities[k]);
    head.push_back(r.absolute[k] ? "abs error" : "rel error");
  }
  head.push_back("max error");
  head.push_back("order");
  cells.push_back(head);
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const StudyRow& row = r.rows[i];
    std::vector<std::string> c = {std::to_string(i), row.value_text, fmt("%.4g", row.wall_seconds)};
    const bool is_ref = p.reference_kind == "finest" && i == p.reference_row;
    for (std::size_t k = 0; k < p.quantities.size(); ++k) {
      c.push_back(fmt("%.8g", row.q[k]));
      c.push_back(opt("%.3e", row.error[k], is_ref ? "reference" : "-"));
    }
    c.push_back(opt("%.3e", row.max_error, is_ref ? "reference" : "-"));
    c.push_back(opt("%.2f", row.order, "-"));
    cells.push_back(c);
  }
  const std::vector<double> ref = reference_values(r);
  std::vector<std::string> c = {"ref", "", ""};
  for (std::size_t k = 0; k < p.quantities.size(); ++k) {
    c.push_back(k < ref.size() ? fmt("%.8g", ref[k]) : "");
    c.push_back("");
  }
  cells.push_back(c);
  std::vector<std::size_t> width(head.size(), 0);
  for (const auto& row : cells)
    for (std::size_t j = 0; j < row.size(); ++j) width[j] = std::max(width[j], row[j].size());
  std::ostringstream s;
  for (const auto& row : cells) {
    std::string line;
    for (std::size_t j = 0; j < row.size(); ++j)
      line += (j ? "  " : "") + row[j] + std::string(width[j] - row[j].size(), ' ');
    s << line.substr(0, line.find_last_not_of(' ') + 1) << "\n";
  }
  s << "reference: " << p.reference_note << "\n"
    << "error: |q - q_ref| / |q_ref| per quantity";
  bool any_abs = false;
  for (std::size_t k = 0; k < r.absolute.size(); ++k)
    if (r.absolute[k]) { s << (any_abs ? ", " : "; absolute |q - q_ref| for ") << p.quantities[k]; any_abs = true; }
  if (any_abs) s << " (reference 0)";
  s << "; max error: the largest over the quantities\n"
    << "wall s: Simulation::run only (the step loop and the scene's writers), minimum of " << p.repeat
    << " timed run" << (p.repeat > 1 ? "s" : "") << " after one warm-up; building the scene, error evaluation "
    << "and writing the study files are not timed\n"
    << "order: log(e_k-1/e_k) / log(h_k-1/h_k) of the max error against the previous row, h = " << p.dotted() << "\n";
  return s.str();
}

std::string csv_text(const StudyResult& r) {
  const StudyPlan& p = r.plan;
  std::ostringstream s;
  s << "index," << p.dotted() << ",wall_seconds";
  for (std::size_t k = 0; k < p.quantities.size(); ++k) s << "," << p.quantities[k] << "," << error_name(r, k);
  s << ",max_error,order\n";
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const StudyRow& row = r.rows[i];
    s << i << "," << row.value_text << "," << fmt("%.9g", row.wall_seconds);
    for (std::size_t k = 0; k < p.quantities.size(); ++k)
      s << "," << fmt("%.17g", row.q[k]) << "," << opt("%.9g", row.error[k], "");
    s << "," << opt("%.9g", row.max_error, "") << "," << opt("%.6g", row.order, "") << "\n";
  }
  return s.str();
}

// Two log-log panels: max error against wall time and against the varied value.
std::string svg_text(const StudyResult& r) {
  const bool any_abs = std::find(r.absolute.begin(), r.absolute.end(), true) != r.absolute.end();
  const std::string y = any_abs ? "max error (absolute where q_ref = 0)" : "max relative error";
  auto panel = [&](const char* id, const std::string& title, const std::string& x) {
    LinePlot p;
    p.id = id;
    p.title = title;
    p.x_label = x;
    p.y_label = y;
    p.log_x = p.log_y = true;
    p.width = 420;
    p.height = 320;
    p.series.push_back({"max error", "#1f77b4", {}, {}, true});
    return p;
  };
  LinePlot by_time = panel("study-time", "error against run time", "wall time of Simulation::run (s)");
  LinePlot by_h = panel("study-value", "error against " + r.plan.dotted(), r.plan.dotted());
  for (const auto& row : r.rows) {
    if (!row.max_error) continue;
    by_time.series[0].x.push_back(row.wall_seconds);
    by_time.series[0].y.push_back(*row.max_error);
    by_h.series[0].x.push_back(row.value);
    by_h.series[0].y.push_back(*row.max_error);
  }
  return svg_panels({by_time, by_h});
}

}  // namespace ovoid::study
