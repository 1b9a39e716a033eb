// SVG line plots with labelled axes, and a colour map: the plots of the
// report writer, usable by any writer. Each function returns one <svg>
// element with presentation attributes only (no <style>), so it renders the
// same as a file of its own and inside an HTML page.
#pragma once
#include <string>
#include <vector>

namespace ovoid::output {

struct PlotSeries {
  std::string name;          // legend text (shown when a plot has more than one series)
  std::string colour;        // CSS colour, e.g. "#1f77b4"
  std::vector<double> x, y;  // same length; pairs with a non-finite value are gaps
  bool markers = false;      // a small circle at every point as well as the line
};

// A horizontal reference line (e.g. the bed weight per area in a pressure-drop plot).
struct PlotReference {
  double y = 0;
  std::string label;
};

struct LinePlot {
  std::string id;       // id attribute of the <svg>
  std::string title;
  std::string x_label;  // with the unit: "time [s]"
  std::string y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotReference> references;
  bool log_y = false;   // decades on y; points with y <= 0 are left out
  double width = 560, height = 300;  // px
};

// "Nice" tick values (1, 2 or 5 times a power of ten) covering [lo, hi],
// about `target` of them; lo < hi.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

// The plot. Each series becomes one <polyline> per unbroken run of finite
// points (one point per data pair). A plot without any finite point shows
// "no data" inside its axes.
std::string svg_line_plot(const LinePlot& plot);

// Colour of t in [0, 1] (clamped) on the viridis map (dark blue - green -
// yellow), as "#rrggbb".
std::string viridis(double t);

}  // namespace ovoid::output
