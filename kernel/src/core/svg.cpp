#include "ovoid/svg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace ovoid {

namespace {
constexpr double margin_left = 74, margin_right = 16, margin_top = 30, margin_bottom = 44;
constexpr double legend_row = 16;  // px
constexpr double inf = std::numeric_limits<double>::infinity();

struct Axis {
  double lo = 0, hi = 1;       // data range shown (log10 of it on a log axis)
  std::vector<double> ticks;   // in the same space as lo, hi
  bool log = false;
  double to(double v) const { return log ? std::log10(v) : v; }
};

std::string px(double v) { return svg_fixed(v, 1); }

// Widens a zero-width range so a constant series still gets an axis.
void widen(double& lo, double& hi) {
  if (hi > lo) return;
  const double pad = lo == 0 ? 1 : 0.05 * std::fabs(lo);
  lo -= pad;
  hi += pad;
}

Axis linear_axis(double lo, double hi, int target) {
  widen(lo, hi);
  Axis a;
  const std::vector<double> t = nice_ticks(lo, hi, target);
  const double step = t.size() > 1 ? t[1] - t[0] : hi - lo;
  // Ends on ticks; a value past a tick by less than 0.1 % of a step (a run
  // ending at 2.00002 s) does not add a step of empty axis (it is clipped by
  // less than a pixel).
  a.lo = std::floor(lo / step + 1e-3) * step;
  a.hi = std::ceil(hi / step - 1e-3) * step;
  if (!(a.hi > a.lo)) a.hi = a.lo + step;
  a.ticks = nice_ticks(a.lo, a.hi, target);
  return a;
}

Axis log_axis(double lo, double hi) {
  Axis a;
  a.log = true;
  a.lo = std::floor(std::log10(lo) + 1e-12);
  a.hi = std::ceil(std::log10(hi) - 1e-12);
  if (a.hi <= a.lo) a.hi = a.lo + 1;
  const double step = std::ceil((a.hi - a.lo) / 8);
  for (double k = a.lo; k <= a.hi + 1e-9; k += step) a.ticks.push_back(k);
  return a;
}

Axis make_axis(bool log, double lo, double hi, int target) { return log ? log_axis(lo, hi) : linear_axis(lo, hi, target); }

// Decades from 0.01 to 1000 as plain numbers, the others as 1e-5, 1e6.
std::string tick_label(const Axis& a, double t) {
  if (!a.log) return short_number(t, 4);
  const long k = std::lround(t);
  return k >= -2 && k <= 3 ? short_number(std::pow(10.0, t), 3) : "1e" + std::to_string(k);
}

bool on_axis(double v, bool log) { return std::isfinite(v) && (!log || v > 0); }

struct PlotArea {  // the plot area in px and the two axes
  double left, top, w, h;
  Axis x, y;
  double sx(double v) const { return left + (x.to(v) - x.lo) / (x.hi - x.lo) * w; }
  double sy(double v) const { return top + h - (y.to(v) - y.lo) / (y.hi - y.lo) * h; }
};

std::string axes_and_ticks(const PlotArea& f) {
  std::string s;
  for (double t : f.x.ticks) {
    const double x = f.left + (t - f.x.lo) / (f.x.hi - f.x.lo) * f.w;
    s += "<line x1=\"" + px(x) + "\" y1=\"" + px(f.top) + "\" x2=\"" + px(x) + "\" y2=\"" + px(f.top + f.h + 4) +
         "\" stroke=\"#ddd\"/>\n<text class=\"tick\" x=\"" + px(x) + "\" y=\"" + px(f.top + f.h + 16) +
         "\" text-anchor=\"middle\">" + tick_label(f.x, t) + "</text>\n";
  }
  for (double t : f.y.ticks) {
    const double y = f.top + f.h - (t - f.y.lo) / (f.y.hi - f.y.lo) * f.h;
    s += "<line x1=\"" + px(f.left - 4) + "\" y1=\"" + px(y) + "\" x2=\"" + px(f.left + f.w) + "\" y2=\"" + px(y) +
         "\" stroke=\"#ddd\"/>\n<text class=\"tick\" x=\"" + px(f.left - 7) + "\" y=\"" + px(y + 4) +
         "\" text-anchor=\"end\">" + tick_label(f.y, t) + "</text>\n";
  }
  // Unlabelled ticks at 2..9 times each decade of a log axis of three decades or fewer.
  auto minor = [&](const Axis& a, bool horizontal) {
    if (!a.log || a.hi - a.lo > 3) return;
    for (double d = a.lo; d < a.hi - 1e-9; d += 1)
      for (int m = 2; m <= 9; ++m) {
        const double t = (d + std::log10(m) - a.lo) / (a.hi - a.lo);
        if (horizontal) {
          const double x = f.left + t * f.w;
          s += "<line class=\"minor-tick\" x1=\"" + px(x) + "\" y1=\"" + px(f.top + f.h) + "\" x2=\"" + px(x) +
               "\" y2=\"" + px(f.top + f.h + 3) + "\" stroke=\"#444\"/>\n";
        } else {
          const double y = f.top + f.h - t * f.h;
          s += "<line class=\"minor-tick\" x1=\"" + px(f.left - 3) + "\" y1=\"" + px(y) + "\" x2=\"" + px(f.left) +
               "\" y2=\"" + px(y) + "\" stroke=\"#444\"/>\n";
        }
      }
  };
  minor(f.x, true);
  minor(f.y, false);
  s += "<rect x=\"" + px(f.left) + "\" y=\"" + px(f.top) + "\" width=\"" + px(f.w) + "\" height=\"" + px(f.h) +
       "\" fill=\"none\" stroke=\"#444\"/>\n";
  return s;
}

std::string marker(Marker shape, double x, double y, const std::string& colour, double r,
                   const char* cls = "point") {
  switch (shape) {
    case Marker::square:
      return "<rect class=\"" + std::string(cls) + "\" x=\"" + px(x - r) + "\" y=\"" + px(y - r) + "\" width=\"" + px(2 * r) +
             "\" height=\"" + px(2 * r) + "\" fill=\"" + colour + "\"/>\n";
    case Marker::triangle:
      return "<polygon class=\"" + std::string(cls) + "\" points=\"" + px(x) + "," + px(y - 1.3 * r) + " " + px(x - 1.2 * r) + "," +
             px(y + 0.8 * r) + " " + px(x + 1.2 * r) + "," + px(y + 0.8 * r) + "\" fill=\"" + colour + "\"/>\n";
    default:
      return "<circle class=\"" + std::string(cls) + "\" cx=\"" + px(x) + "\" cy=\"" + px(y) + "\" r=\"" + px(r) + "\" fill=\"" +
             colour + "\"/>\n";
  }
}

double marker_radius(const PlotSeries& s) { return s.y_error.empty() && s.line ? 2.2 : 3.5; }

std::string series_marks(const PlotArea& f, const PlotSeries& s, const LinePlot& p) {
  std::string out, points, marks;
  std::size_t run = 0;
  auto close_run = [&] {
    if (run > 0 && s.line)
      out += "<polyline data-series=\"" + xml_escape(s.name) + "\" fill=\"none\" stroke=\"" + s.colour +
             "\" stroke-width=\"1.5\" stroke-linejoin=\"round\" points=\"" + points + "\"/>\n";
    points.clear();
    run = 0;
  };
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!on_axis(s.x[i], p.log_x) || !on_axis(s.y[i], p.log_y)) { close_run(); continue; }
    const double x = f.sx(s.x[i]), y = f.sy(s.y[i]);
    points += (run++ ? " " : "") + px(x) + "," + px(y);
    if (i < s.y_error.size() && std::isfinite(s.y_error[i]) && s.y_error[i] > 0) {
      const double lo = s.y[i] - s.y_error[i], hi = s.y[i] + s.y_error[i];
      const double y0 = on_axis(lo, p.log_y) ? f.sy(lo) : f.top + f.h, y1 = f.sy(hi);
      marks += "<path class=\"error-bar\" d=\"M" + px(x) + "," + px(y0) + "V" + px(y1) + "M" + px(x - 3) + "," +
               px(y0) + "H" + px(x + 3) + "M" + px(x - 3) + "," + px(y1) + "H" + px(x + 3) + "\" stroke=\"" +
               s.colour + "\" stroke-width=\"1\" fill=\"none\"/>\n";
    }
    if (s.markers) marks += marker(s.shape, x, y, s.colour, marker_radius(s));
  }
  close_run();
  return out + marks;
}

std::string reference_line(const PlotArea& f, const PlotReference& r, const LinePlot& p) {
  if (!on_axis(r.value, r.vertical ? p.log_x : p.log_y)) return "";
  std::string s = "<line class=\"reference\" ";
  if (r.vertical) {
    const double x = f.sx(r.value);
    s += "x1=\"" + px(x) + "\" y1=\"" + px(f.top) + "\" x2=\"" + px(x) + "\" y2=\"" + px(f.top + f.h) + "\"";
  } else {
    const double y = f.sy(r.value);
    s += "x1=\"" + px(f.left) + "\" y1=\"" + px(y) + "\" x2=\"" + px(f.left + f.w) + "\" y2=\"" + px(y) + "\"";
  }
  return s + " stroke=\"" + r.colour + "\" stroke-width=\"1.2\" stroke-dasharray=\"6,4\"/>\n";
}

bool wants_legend(const LinePlot& p) { return p.series.size() > 1 || !p.references.empty(); }

// Where each legend entry goes (series first, then references): left to
// right in rows below the axes, each entry as wide as its sample and its
// text (about 6.2 px per character at 11 px), a new row where the next would
// pass the right margin.
struct LegendSlot {
  double x;
  std::size_t row;
};
std::vector<LegendSlot> legend_layout(const LinePlot& p) {
  std::vector<LegendSlot> slots;
  if (!wants_legend(p)) return slots;
  std::vector<std::string> texts;
  for (const PlotSeries& s : p.series) texts.push_back(s.name);
  for (const PlotReference& r : p.references) texts.push_back(r.label);
  const double right = p.width - margin_right;
  double x = margin_left;
  std::size_t row = 0;
  for (const std::string& t : texts) {
    const double w = 26 + 6.2 * static_cast<double>(t.size()) + 14;
    if (x > margin_left && x + w > right) { x = margin_left; ++row; }
    slots.push_back({x, row});
    x += w;
  }
  return slots;
}

std::size_t legend_rows(const LinePlot& p) {
  const std::vector<LegendSlot> slots = legend_layout(p);
  return slots.empty() ? 0 : slots.back().row + 1;
}

// Entries in rows below the x-axis label, each a sample of its line or
// marker and its text.
std::string legend(const LinePlot& p, double top) {
  std::string s = "<g class=\"legend\">\n";
  const std::vector<LegendSlot> slots = legend_layout(p);
  std::size_t k = 0;
  auto place = [&](double& x, double& y) {
    x = slots[k].x;
    y = top + static_cast<double>(slots[k].row) * legend_row;
    ++k;
  };
  for (const PlotSeries& ps : p.series) {
    double x, y;
    place(x, y);
    if (ps.line)
      s += "<line x1=\"" + px(x) + "\" y1=\"" + px(y - 4) + "\" x2=\"" + px(x + 20) + "\" y2=\"" + px(y - 4) +
           "\" stroke=\"" + ps.colour + "\" stroke-width=\"2\"/>\n";
    if (ps.markers) s += marker(ps.shape, x + 10, y - 4, ps.colour, 3.5, "legend-point");
    s += "<text x=\"" + px(x + 26) + "\" y=\"" + px(y) + "\">" + xml_escape(ps.name) + "</text>\n";
  }
  for (const PlotReference& r : p.references) {
    double x, y;
    place(x, y);
    s += "<line x1=\"" + px(x) + "\" y1=\"" + px(y - 4) + "\" x2=\"" + px(x + 20) + "\" y2=\"" + px(y - 4) +
         "\" stroke=\"" + r.colour + "\" stroke-width=\"1.2\" stroke-dasharray=\"6,4\"/>\n<text x=\"" + px(x + 26) +
         "\" y=\"" + px(y) + "\">" + xml_escape(r.label) + "</text>\n";
  }
  return s + "</g>\n";
}

// The plot's inner elements, for an <svg> of width x height at the origin.
std::string plot_body(const LinePlot& plot) {
  double xlo = inf, xhi = -inf, ylo = inf, yhi = -inf;
  for (const PlotSeries& s : plot.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!on_axis(s.x[i], plot.log_x) || !on_axis(s.y[i], plot.log_y)) continue;
      const double e = i < s.y_error.size() && std::isfinite(s.y_error[i]) ? std::fabs(s.y_error[i]) : 0;
      xlo = std::min(xlo, s.x[i]); xhi = std::max(xhi, s.x[i]);
      ylo = std::min(ylo, on_axis(s.y[i] - e, plot.log_y) ? s.y[i] - e : s.y[i]);
      yhi = std::max(yhi, s.y[i] + e);
    }
  const bool has_data = xlo <= xhi;
  for (const PlotReference& r : plot.references) {
    if (!has_data || !on_axis(r.value, r.vertical ? plot.log_x : plot.log_y)) continue;
    if (r.vertical) { xlo = std::min(xlo, r.value); xhi = std::max(xhi, r.value); }
    else { ylo = std::min(ylo, r.value); yhi = std::max(yhi, r.value); }
  }
  if (!has_data) { xlo = plot.log_x ? 0.1 : 0; xhi = 1; ylo = plot.log_y ? 0.1 : 0; yhi = 1; }
  if (plot.y_from_zero && !plot.log_y) { ylo = std::min(ylo, 0.0); yhi = std::max(yhi, 0.0); }

  const double bottom = margin_bottom + legend_row * static_cast<double>(legend_rows(plot));
  PlotArea f{margin_left, margin_top, plot.width - margin_left - margin_right, plot.height - margin_top - bottom,
             make_axis(plot.log_x, xlo, xhi, 6), make_axis(plot.log_y, ylo, yhi, 5)};
  const std::string id = plot.id.empty() ? "plot" : plot.id;
  std::string s = "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + px(plot.width / 2) + "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\" "
       "font-weight=\"bold\">" + xml_escape(plot.title) + "</text>\n";
  s += axes_and_ticks(f);
  s += "<clipPath id=\"" + xml_escape(id) + "-area\"><rect x=\"" + px(f.left) + "\" y=\"" + px(f.top) +
       "\" width=\"" + px(f.w) + "\" height=\"" + px(f.h) + "\"/></clipPath>\n<g clip-path=\"url(#" +
       xml_escape(id) + "-area)\">\n";
  if (has_data) {
    for (const PlotReference& r : plot.references) s += reference_line(f, r, plot);
    for (const PlotSeries& ps : plot.series) s += series_marks(f, ps, plot);
  } else {
    s += "<text x=\"" + px(f.left + f.w / 2) + "\" y=\"" + px(f.top + f.h / 2) +
         "\" text-anchor=\"middle\" fill=\"#888\">no data</text>\n";
  }
  s += "</g>\n";
  const double x_label_y = f.top + f.h + 36;
  s += "<text x=\"" + px(f.left + f.w / 2) + "\" y=\"" + px(x_label_y) + "\" text-anchor=\"middle\">" +
       xml_escape(plot.x_label) + "</text>\n";
  const double yc = f.top + f.h / 2;
  s += "<text x=\"14\" y=\"" + px(yc) + "\" text-anchor=\"middle\" transform=\"rotate(-90 14 " + px(yc) + ")\">" +
       xml_escape(plot.y_label) + "</text>\n";
  if (wants_legend(plot)) s += legend(plot, x_label_y + legend_row + 2);
  return s;
}

std::string svg_open(const LinePlot& plot, const std::string& position) {
  const std::string id = plot.id.empty() ? "plot" : plot.id;
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"" + xml_escape(id) + "\" class=\"plot\"" + position +
         " width=\"" + px(plot.width) + "\" height=\"" + px(plot.height) + "\" viewBox=\"0 0 " + px(plot.width) +
         " " + px(plot.height) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
}
}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
  std::vector<double> ticks;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi) || target < 1) return ticks;
  const double raw = (hi - lo) / target;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  const double frac = raw / mag;
  const double step = (frac < 1.5 ? 1 : frac < 3 ? 2 : frac < 7 ? 5 : 10) * mag;
  for (double k = std::ceil(lo / step - 1e-9); k * step <= hi + 1e-9 * step; k += 1) {
    const double t = k * step;
    ticks.push_back(std::fabs(t) < 1e-12 * step ? 0.0 : t);
  }
  return ticks;
}

std::string svg_line_plot(const LinePlot& plot) { return svg_open(plot, "") + plot_body(plot) + "</svg>\n"; }

std::string svg_panels(const std::vector<LinePlot>& plots) {
  double width = 0, height = 0;
  for (const LinePlot& p : plots) { width += p.width; height = std::max(height, p.height); }
  std::string s = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" +
                  px(width) + "\" height=\"" + px(height) + "\" viewBox=\"0 0 " + px(width) + " " + px(height) +
                  "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  double x = 0;
  for (const LinePlot& p : plots) {
    s += svg_open(p, " x=\"" + px(x) + "\" y=\"0\"") + plot_body(p) + "</svg>\n";
    x += p.width;
  }
  return s + "</svg>\n";
}

std::string viridis(double t) {
  static const unsigned char map[9][3] = {{68, 1, 84},    {71, 45, 123},  {59, 82, 139},
                                          {44, 114, 142}, {33, 145, 140}, {40, 174, 128},
                                          {94, 201, 98},  {173, 220, 48}, {253, 231, 37}};
  if (!(t > 0)) t = 0;  // also NaN
  if (t > 1) t = 1;
  const double u = t * 8;
  const int k = std::min(7, static_cast<int>(u));
  const double w = u - k;
  char buf[8];
  int c[3];
  for (int i = 0; i < 3; ++i) c[i] = static_cast<int>(std::lround(map[k][i] * (1 - w) + map[k + 1][i] * w));
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

}  // namespace ovoid
