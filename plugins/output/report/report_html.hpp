// The report page: HTML that is also well-formed XML (every element closed),
// with inline CSS and SVG only.
#pragma once
#include <string>

#include "monitor_history.hpp"
#include "ovoid/writer.hpp"
#include "side_view.hpp"

namespace ovoid::output {

struct ReportPage {
  std::string title, run_name;
  std::string status;          // "running" until finish(), then the run's status
  bool final = false;
  double refresh = 0;          // s: a running page asks the browser to reload this often (0: never)
  double wall_seconds = 0;     // since the writer was created
  const Frame* frame = nullptr;
  const MonitorHistory* history = nullptr;
  SideViewOptions side_view;   // max_particles = 0: no side view
  double bed_weight_per_area = 0;  // Pa; 0: unknown
};

std::string report_html(const ReportPage& page);

}  // namespace ovoid::output
