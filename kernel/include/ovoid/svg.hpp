// SVG of ovoid's figures, one helper for all of them: the report writer's
// plots, the orientation roses and side view, and `ovoid study`'s log-log
// panels. Text helpers (numbers, escaping), line plots with labelled linear
// or log axes, markers, error bars, reference lines and a legend below the
// axes (so that no label covers the data or another label), panels side by
// side in one document, and a colour map. Each plot is one <svg> element
// with presentation attributes only (no <style>), so it renders the same as
// a file of its own and inside an HTML page.
#pragma once
#include <cstdio>
#include <string>
#include <vector>

namespace ovoid {

// Fixed-point text, e.g. a screen coordinate: svg_fixed(12.3456) == "12.35".
inline std::string svg_fixed(double v, int decimals = 2) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

// A number for a reader (tick labels, tables): `digits` significant digits.
inline std::string short_number(double v, int digits = 4) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// Escapes text for element content and quoted attribute values of XML and
// HTML: & < > " '.
std::string xml_escape(const std::string& text);

enum class Marker { circle, square, triangle };

struct PlotSeries {
  std::string name;          // legend text (a legend is drawn for two series or more, or with references)
  std::string colour;        // CSS colour, e.g. "#1f77b4"
  std::vector<double> x, y;  // same length; pairs with a non-finite value are gaps
  bool markers = false;      // a marker (class "point") at every point
  Marker shape = Marker::circle;
  bool line = true;          // a line through the points
  std::vector<double> y_error{};  // empty, or per point: a bar from y - e to y + e
};

// A reference line across the plot: horizontal at y = value, or vertical at
// x = value. Its label goes into the legend.
struct PlotReference {
  double value = 0;
  std::string label;
  bool vertical = false;
  std::string colour = "#777";
};

struct LinePlot {
  std::string id;       // id attribute of the <svg>
  std::string title;
  std::string x_label;  // with the unit: "time [s]"
  std::string y_label;
  std::vector<PlotSeries> series;
  std::vector<PlotReference> references;
  bool log_x = false, log_y = false;  // decades; points with a value <= 0 on a log axis are left out
  bool y_from_zero = false;           // the y axis includes 0 (linear axes)
  double width = 560, height = 300;   // px, the legend rows below the axes included
};

// "Nice" tick values (1, 2 or 5 times a power of ten) covering [lo, hi],
// about `target` of them; lo < hi.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);

// The plot. Each series with `line` becomes one <polyline> per unbroken run
// of finite points (one point per data pair). A plot without any finite
// point shows "no data" inside its axes.
std::string svg_line_plot(const LinePlot& plot);

// Plots side by side in one standalone SVG document (with the XML prolog).
std::string svg_panels(const std::vector<LinePlot>& plots);

// Colour of t in [0, 1] (clamped) on the viridis map (dark blue - green -
// yellow), as "#rrggbb".
std::string viridis(double t);

}  // namespace ovoid
