#include "output_common/svg_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "output_common/svg_text.hpp"

namespace ovoid::output {

namespace {
constexpr double margin_left = 74, margin_right = 16, margin_top = 30, margin_bottom = 44;
constexpr double inf = std::numeric_limits<double>::infinity();

struct Axis {
  double lo = 0, hi = 1;       // data range shown (log10 of it on a log axis)
  std::vector<double> ticks;   // in the same space as lo, hi
  bool log = false;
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
  a.lo = std::floor(lo / step + 1e-9) * step;
  a.hi = std::ceil(hi / step - 1e-9) * step;
  if (!(a.hi > a.lo)) a.hi = a.lo + step;
  a.ticks = nice_ticks(a.lo, a.hi, target);
  return a;
}

Axis log_axis(double lo, double hi) {
  Axis a;
  a.log = true;
  a.lo = std::floor(std::log10(lo));
  a.hi = std::ceil(std::log10(hi));
  if (a.hi <= a.lo) a.hi = a.lo + 1;
  const double step = std::ceil((a.hi - a.lo) / 8);
  for (double k = a.lo; k <= a.hi + 1e-9; k += step) a.ticks.push_back(k);
  return a;
}

std::string tick_label(const Axis& a, double t) {
  return a.log ? short_number(std::pow(10.0, t), 3) : short_number(t, 4);
}

bool usable(double x, double y, bool log_y) { return std::isfinite(x) && std::isfinite(y) && (!log_y || y > 0); }

struct PlotArea {  // the plot area in px and the two axes
  double left, top, w, h;
  Axis x, y;
  double sx(double v) const { return left + (v - x.lo) / (x.hi - x.lo) * w; }
  double sy(double v) const {
    const double t = y.log ? std::log10(v) : v;
    return top + h - (t - y.lo) / (y.hi - y.lo) * h;
  }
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
  s += "<rect x=\"" + px(f.left) + "\" y=\"" + px(f.top) + "\" width=\"" + px(f.w) + "\" height=\"" + px(f.h) +
       "\" fill=\"none\" stroke=\"#444\"/>\n";
  return s;
}

std::string series_marks(const PlotArea& f, const PlotSeries& s, bool log_y) {
  std::string out, points, circles;
  std::size_t run = 0;
  auto close_run = [&] {
    if (run > 0)
      out += "<polyline data-series=\"" + xml_escape(s.name) + "\" fill=\"none\" stroke=\"" + s.colour +
             "\" stroke-width=\"1.5\" stroke-linejoin=\"round\" points=\"" + points + "\"/>\n";
    points.clear();
    run = 0;
  };
  const std::size_t n = std::min(s.x.size(), s.y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!usable(s.x[i], s.y[i], log_y)) { close_run(); continue; }
    const std::string xy = px(f.sx(s.x[i])) + "," + px(f.sy(s.y[i]));
    points += (run++ ? " " : "") + xy;
    if (s.markers)
      circles += "<circle cx=\"" + px(f.sx(s.x[i])) + "\" cy=\"" + px(f.sy(s.y[i])) + "\" r=\"2.2\" fill=\"" +
                 s.colour + "\"/>\n";
  }
  close_run();
  return out + circles;
}

std::string legend(const PlotArea& f, const std::vector<PlotSeries>& series) {
  std::string s;
  double y = f.top + 14;
  for (const PlotSeries& ps : series) {
    const double x = f.left + f.w - 130;
    s += "<line x1=\"" + px(x) + "\" y1=\"" + px(y - 4) + "\" x2=\"" + px(x + 18) + "\" y2=\"" + px(y - 4) +
         "\" stroke=\"" + ps.colour + "\" stroke-width=\"2\"/>\n<text x=\"" + px(x + 24) + "\" y=\"" + px(y) +
         "\">" + xml_escape(ps.name) + "</text>\n";
    y += 15;
  }
  return s;
}
}  // namespace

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

std::string svg_line_plot(const LinePlot& plot) {
  double xlo = inf, xhi = -inf, ylo = inf, yhi = -inf;
  for (const PlotSeries& s : plot.series)
    for (std::size_t i = 0; i < std::min(s.x.size(), s.y.size()); ++i) {
      if (!usable(s.x[i], s.y[i], plot.log_y)) continue;
      xlo = std::min(xlo, s.x[i]); xhi = std::max(xhi, s.x[i]);
      ylo = std::min(ylo, s.y[i]); yhi = std::max(yhi, s.y[i]);
    }
  const bool has_data = xlo <= xhi;
  for (const PlotReference& r : plot.references)
    if (has_data && usable(0, r.y, plot.log_y)) { ylo = std::min(ylo, r.y); yhi = std::max(yhi, r.y); }
  if (!has_data) { xlo = 0; xhi = 1; ylo = plot.log_y ? 0.1 : 0; yhi = 1; }

  PlotArea f{margin_left, margin_top, plot.width - margin_left - margin_right,
          plot.height - margin_top - margin_bottom, linear_axis(xlo, xhi, 6),
          plot.log_y ? log_axis(ylo, yhi) : linear_axis(ylo, yhi, 5)};
  const std::string id = plot.id.empty() ? "plot" : plot.id;
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"" + xml_escape(id) + "\" class=\"plot\" width=\"" +
                  px(plot.width) + "\" height=\"" + px(plot.height) + "\" viewBox=\"0 0 " + px(plot.width) + " " +
                  px(plot.height) + "\" font-family=\"sans-serif\" font-size=\"11\">\n";
  s += "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s += "<text x=\"" + px(plot.width / 2) + "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\" "
       "font-weight=\"bold\">" + xml_escape(plot.title) + "</text>\n";
  s += axes_and_ticks(f);
  s += "<clipPath id=\"" + xml_escape(id) + "-area\"><rect x=\"" + px(f.left) + "\" y=\"" + px(f.top) +
       "\" width=\"" + px(f.w) + "\" height=\"" + px(f.h) + "\"/></clipPath>\n<g clip-path=\"url(#" +
       xml_escape(id) + "-area)\">\n";
  if (has_data) {
    for (const PlotReference& r : plot.references) {
      if (!usable(0, r.y, plot.log_y)) continue;
      const double y = f.sy(r.y);
      s += "<line class=\"reference\" x1=\"" + px(f.left) + "\" y1=\"" + px(y) + "\" x2=\"" + px(f.left + f.w) +
           "\" y2=\"" + px(y) + "\" stroke=\"#888\" stroke-dasharray=\"6,4\"/>\n<text x=\"" + px(f.left + 6) +
           "\" y=\"" + px(y - 5) + "\" fill=\"#555\">" + xml_escape(r.label) + "</text>\n";
    }
    for (const PlotSeries& ps : plot.series) s += series_marks(f, ps, plot.log_y);
  } else {
    s += "<text x=\"" + px(f.left + f.w / 2) + "\" y=\"" + px(f.top + f.h / 2) +
         "\" text-anchor=\"middle\" fill=\"#888\">no data</text>\n";
  }
  s += "</g>\n";
  if (plot.series.size() > 1) s += legend(f, plot.series);
  s += "<text x=\"" + px(f.left + f.w / 2) + "\" y=\"" + px(plot.height - 8) + "\" text-anchor=\"middle\">" +
       xml_escape(plot.x_label) + "</text>\n";
  const double yc = f.top + f.h / 2;
  s += "<text x=\"14\" y=\"" + px(yc) + "\" text-anchor=\"middle\" transform=\"rotate(-90 14 " + px(yc) + ")\">" +
       xml_escape(plot.y_label) + "</text>\n";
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

}  // namespace ovoid::output
