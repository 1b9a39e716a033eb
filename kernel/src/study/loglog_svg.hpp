// Hand-written SVG of log-log plots: panels side by side, each with a frame,
// decade ticks labelled 1e-k (unlabelled ticks at 2..9 when the axis spans
// three decades or fewer), axis labels, a title, and its series as a line
// through circles (class "point", one per positive point).
#pragma once
#include <string>
#include <vector>

namespace ovoid::study {

struct PlotSeries {
  std::vector<double> x, y;  // points with x <= 0 or y <= 0 are left out
  std::string colour = "#1f77b4";
};

struct LogLogPanel {
  std::string title, x_label, y_label;
  std::vector<PlotSeries> series;
};

std::string loglog_svg(const std::vector<LogLogPanel>& panels);

// Text safe inside an XML element or attribute.
std::string xml_escape(const std::string& text);

}  // namespace ovoid::study
