#include "output_common/orientation_svg.hpp"

#include <algorithm>
#include <cmath>

#include "ovoid/svg.hpp"


namespace ovoid::output {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double panel_w = 320, radius = 115, top = 60;

std::string fmt(double v) { return svg_fixed(v, 2); }

struct Point {
  double x, y;
};
// Screen point at longitude alpha (deg, counter-clockwise from the right) and
// distance r from the centre (SVG y grows downwards).
Point at(double cx, double cy, double alpha_deg, double r) {
  const double t = alpha_deg * pi / 180;
  return {cx + r * std::cos(t), cy - r * std::sin(t)};
}
std::string point(double cx, double cy, double alpha_deg, double r) {
  const Point q = at(cx, cy, alpha_deg, r);
  return fmt(q.x) + "," + fmt(q.y);
}
// ` NAME_X="x" NAME_Y="y"` attributes of a point.
std::string xy(const char* name_x, const char* name_y, Point q) {
  return std::string(" ") + name_x + "=\"" + fmt(q.x) + "\" " + name_y + "=\"" + fmt(q.y) + "\"";
}

// One bar of the rose: the sector [a0, a1] deg out to r.
std::string wedge(double cx, double cy, double a0, double a1, double r) {
  return "<path class=\"bin\" d=\"M" + fmt(cx) + "," + fmt(cy) + " L" + point(cx, cy, a0, r) + " A" +
         fmt(r) + "," + fmt(r) + " 0 0 0 " + point(cx, cy, a1, r) + " Z\"/>\n";
}

std::string grid(double cx, double cy) {
  std::string s;
  for (int ring = 1; ring <= 4; ++ring)
    s += "<circle class=\"grid\" cx=\"" + fmt(cx) + "\" cy=\"" + fmt(cy) + "\" r=\"" +
         fmt(radius * ring / 4) + "\"/>\n";
  for (int a = 0; a < 360; a += 30) {
    s += "<line class=\"grid\"" + xy("x1", "y1", {cx, cy}) + xy("x2", "y2", at(cx, cy, a, radius)) + "/>\n";
    s += "<text class=\"tick\"" + xy("x", "y", at(cx, cy, a, radius + 14)) + ">" + std::to_string(a) +
         "&#176;</text>\n";
  }
  return s;
}

std::string panel(const OrientationStats& stats, Plane p, double cx, double cy, std::uint64_t max_count) {
  std::string s = "<g class=\"rose\" id=\"" + std::string(plane_column(p)) + "\">\n";
  s += "<text class=\"title\" x=\"" + fmt(cx) + "\" y=\"" + fmt(top - 34) + "\">" + plane_name(p) +
       " (0&#176; at " + plane_zero_axis(p) + ", 90&#176; at " + plane_quarter_axis(p) + ")</text>\n";
  s += grid(cx, cy);
  const auto& counts = stats.counts(p);
  const double w = stats.bin_degrees();
  for (std::size_t k = 0; k < counts.size(); ++k) {
    if (counts[k] == 0) continue;
    const double r = radius * static_cast<double>(counts[k]) / static_cast<double>(max_count);
    const double a0 = static_cast<double>(k) * w;
    s += wedge(cx, cy, a0, a0 + w, r);              // alpha
    s += wedge(cx, cy, a0 + 180, a0 + 180 + w, r);  // the same orientation, -a
  }
  s += "<text class=\"note\" x=\"" + fmt(cx) + "\" y=\"" + fmt(cy + radius + 34) + "\">outer ring: " +
       std::to_string(max_count) + " particles; normal to plane: " + std::to_string(stats.normal_to(p)) +
       "</text>\n";
  return s + "</g>\n";
}

}  // namespace

std::string orientation_svg_element(const OrientationStats& stats, const std::string& caption) {
  std::uint64_t max_count = 1;  // one radial scale for all three plots, so they compare
  for (Plane p : all_planes)
    for (std::uint64_t c : stats.counts(p)) max_count = std::max(max_count, c);
  const double height = top + 2 * radius + 80;
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"ovoid-roses\" width=\"" +
                  fmt(3 * panel_w) + "\" height=\"" + fmt(height) + "\" viewBox=\"0 0 " + fmt(3 * panel_w) +
                  " " + fmt(height) + "\">\n";
  // Selectors are scoped to this plot: the element may sit inside an HTML page.
  s += "<style>.ovoid-roses .grid{fill:none;stroke:#bbb;stroke-width:0.7}.ovoid-roses .bin{fill:#3a6fb0;"
       "fill-opacity:0.85;stroke:#1d3d66;stroke-width:0.3}.ovoid-roses text{font-family:sans-serif;"
       "font-size:11px;text-anchor:middle;dominant-baseline:middle}.ovoid-roses .title{font-size:14px;"
       "font-weight:bold}</style>\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  for (Plane p : all_planes)
    s += panel(stats, p, panel_w * (static_cast<int>(p) + 0.5), top + radius, max_count);
  s += "<text class=\"caption\" x=\"" + fmt(1.5 * panel_w) + "\" y=\"" + fmt(height - 12) + "\">" +
       xml_escape(caption) + "</text>\n</svg>\n";
  return s;
}

std::string orientation_svg(const OrientationStats& stats, const std::string& caption) {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n" + orientation_svg_element(stats, caption);
}

}  // namespace ovoid::output
