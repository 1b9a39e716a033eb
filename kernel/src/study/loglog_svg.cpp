#include "study/loglog_svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace ovoid::study {

namespace {
constexpr double kWidth = 420, kHeight = 320;                        // one panel
constexpr double kLeft = 80, kRight = 400, kTop = 40, kBottom = 260;  // plot area inside a panel

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.2f", v);
  return b;
}

std::string decade_label(int d) {
  if (d == 0) return "1";
  if (d == 1) return "10";
  return "1e" + std::to_string(d);
}

// Whole decades [lo, hi] covering the positive values (at least one decade).
void decades(const std::vector<double>& v, int& lo, int& hi) {
  double a = HUGE_VAL, b = -HUGE_VAL;
  for (double x : v)
    if (x > 0 && std::isfinite(x)) { a = std::min(a, std::log10(x)); b = std::max(b, std::log10(x)); }
  if (a > b) { lo = 0; hi = 1; return; }
  lo = static_cast<int>(std::floor(a + 1e-12));
  hi = static_cast<int>(std::ceil(b - 1e-12));
  if (hi <= lo) hi = lo + 1;
}

struct Axis {
  int lo, hi;
  double p0, p1;  // pixel positions of 10^lo and 10^hi
  double at(double v) const { return p0 + (std::log10(v) - lo) / (hi - lo) * (p1 - p0); }
};

void ticks(std::ostringstream& s, const Axis& a, bool horizontal, double other0, double other1) {
  const bool minor = a.hi - a.lo <= 3;
  for (int d = a.lo; d <= a.hi; ++d) {
    const double p = a.at(std::pow(10.0, d));
    if (horizontal) {
      s << "<line class=\"grid\" x1=\"" << num(p) << "\" y1=\"" << num(other0) << "\" x2=\"" << num(p) << "\" y2=\""
        << num(other1) << "\"/>\n<line class=\"tick\" x1=\"" << num(p) << "\" y1=\"" << num(other1) << "\" x2=\""
        << num(p) << "\" y2=\"" << num(other1 + 6) << "\"/>\n<text class=\"ticklabel\" x=\"" << num(p) << "\" y=\""
        << num(other1 + 20) << "\" text-anchor=\"middle\">" << decade_label(d) << "</text>\n";
    } else {
      s << "<line class=\"grid\" x1=\"" << num(other0) << "\" y1=\"" << num(p) << "\" x2=\"" << num(other1)
        << "\" y2=\"" << num(p) << "\"/>\n<line class=\"tick\" x1=\"" << num(other0 - 6) << "\" y1=\"" << num(p)
        << "\" x2=\"" << num(other0) << "\" y2=\"" << num(p) << "\"/>\n<text class=\"ticklabel\" x=\""
        << num(other0 - 9) << "\" y=\"" << num(p + 4) << "\" text-anchor=\"end\">" << decade_label(d) << "</text>\n";
    }
    if (!minor || d == a.hi) continue;
    for (int m = 2; m <= 9; ++m) {
      const double q = a.at(m * std::pow(10.0, d));
      if (horizontal)
        s << "<line class=\"tick\" x1=\"" << num(q) << "\" y1=\"" << num(other1) << "\" x2=\"" << num(q)
          << "\" y2=\"" << num(other1 + 3) << "\"/>\n";
      else
        s << "<line class=\"tick\" x1=\"" << num(other0 - 3) << "\" y1=\"" << num(q) << "\" x2=\"" << num(other0)
          << "\" y2=\"" << num(q) << "\"/>\n";
    }
  }
}

void panel(std::ostringstream& s, const LogLogPanel& p, double dx) {
  std::vector<double> xs, ys;
  for (const auto& ser : p.series)
    for (std::size_t i = 0; i < ser.x.size() && i < ser.y.size(); ++i)
      if (ser.x[i] > 0 && ser.y[i] > 0) { xs.push_back(ser.x[i]); ys.push_back(ser.y[i]); }
  Axis ax{0, 1, kLeft, kRight}, ay{0, 1, kBottom, kTop};
  decades(xs, ax.lo, ax.hi);
  decades(ys, ay.lo, ay.hi);
  s << "<g transform=\"translate(" << num(dx) << ",0)\">\n<text class=\"title\" x=\"" << num((kLeft + kRight) / 2)
    << "\" y=\"22\" text-anchor=\"middle\">" << xml_escape(p.title) << "</text>\n";
  ticks(s, ax, true, kTop, kBottom);
  ticks(s, ay, false, kLeft, kRight);
  s << "<rect class=\"frame\" x=\"" << num(kLeft) << "\" y=\"" << num(kTop) << "\" width=\"" << num(kRight - kLeft)
    << "\" height=\"" << num(kBottom - kTop) << "\"/>\n<text class=\"label\" x=\"" << num((kLeft + kRight) / 2)
    << "\" y=\"" << num(kBottom + 44) << "\" text-anchor=\"middle\">" << xml_escape(p.x_label)
    << "</text>\n<text class=\"label\" x=\"18\" y=\"" << num((kTop + kBottom) / 2) << "\" text-anchor=\"middle\" "
    << "transform=\"rotate(-90 18 " << num((kTop + kBottom) / 2) << ")\">" << xml_escape(p.y_label) << "</text>\n";
  if (xs.empty())
    s << "<text class=\"label\" x=\"" << num((kLeft + kRight) / 2) << "\" y=\"" << num((kTop + kBottom) / 2)
      << "\" text-anchor=\"middle\">no positive points</text>\n";
  for (const auto& ser : p.series) {
    std::ostringstream line, dots;
    for (std::size_t i = 0; i < ser.x.size() && i < ser.y.size(); ++i) {
      if (!(ser.x[i] > 0 && ser.y[i] > 0)) continue;
      const double px = ax.at(ser.x[i]), py = ay.at(ser.y[i]);
      line << num(px) << "," << num(py) << " ";
      dots << "<circle class=\"point\" cx=\"" << num(px) << "\" cy=\"" << num(py) << "\" r=\"3.5\" fill=\""
           << ser.colour << "\"/>\n";
    }
    s << "<polyline fill=\"none\" stroke=\"" << ser.colour << "\" stroke-width=\"1.5\" points=\"" << line.str()
      << "\"/>\n" << dots.str();
  }
  s << "</g>\n";
}
}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string loglog_svg(const std::vector<LogLogPanel>& panels) {
  std::ostringstream s;
  const double width = kWidth * static_cast<double>(std::max<std::size_t>(1, panels.size()));
  s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width)
    << "\" height=\"" << num(kHeight) << "\" viewBox=\"0 0 " << num(width) << " " << num(kHeight) << "\">\n"
    << "<style>text{font-family:sans-serif;font-size:12px}.title{font-size:13px;font-weight:bold}"
       ".frame{fill:none;stroke:#000}.tick{stroke:#000}.grid{stroke:#ddd}</style>\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << num(width) << "\" height=\"" << num(kHeight) << "\" fill=\"#fff\"/>\n";
  for (std::size_t i = 0; i < panels.size(); ++i) panel(s, panels[i], kWidth * static_cast<double>(i));
  s << "</svg>\n";
  return s.str();
}

}  // namespace ovoid::study
