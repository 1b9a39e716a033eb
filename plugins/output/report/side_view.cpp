#include "side_view.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "ovoid/svg.hpp"

namespace ovoid::output {

namespace {
constexpr double pi = 3.14159265358979323846;
constexpr double max_w = 520, max_h = 760;  // px of the drawing area
constexpr double left = 64, top = 34, right = 96, bottom = 46;
constexpr double mm = 1e3;                  // user unit of the particle layer

std::string px(double v) { return svg_fixed(v, 1); }

struct Extent {
  double x0, x1, z0, z1;  // m
  bool cropped = false;   // z1 below the box's top
};
// The box in x and from its floor up; above the particles only 10% of the
// bed's height is kept, so a settled bed in a tall box fills the view.
Extent extent_of(const ParticleStore& p, const SideViewOptions& o) {
  double x0 = 1e300, x1 = -1e300, z0 = 1e300, z1 = -1e300;
  for (std::size_t i = 0; i < p.owned(); ++i) {
    const double r = p.type_of(i).bounding_radius;
    x0 = std::min(x0, p.position[i].x - r); x1 = std::max(x1, p.position[i].x + r);
    z0 = std::min(z0, p.position[i].z - r); z1 = std::max(z1, p.position[i].z + r);
  }
  if (o.hi.x > o.lo.x && o.hi.z > o.lo.z) {
    Extent e{o.lo.x, o.hi.x, o.lo.z, o.hi.z};
    const double top = z1 + 0.1 * (z1 - o.lo.z);
    if (z1 > o.lo.z && top < o.hi.z) { e.z1 = top; e.cropped = true; }
    return e;
  }
  if (!(x1 > x0)) { x0 = 0; x1 = 1e-3; }
  if (!(z1 > z0)) { z0 = 0; z1 = 1e-3; }
  return {x0, x1, z0, z1};
}

// Indices drawn: all, or max_particles evenly spread over the index range;
// then far (large y) to near.
std::vector<std::size_t> drawn(const ParticleStore& p, std::size_t max_particles) {
  const std::size_t n = p.owned();
  const std::size_t m = std::min(n, max_particles);
  std::vector<std::size_t> idx(m);
  for (std::size_t k = 0; k < m; ++k) idx[k] = m == n ? k : static_cast<std::size_t>(double(k) * n / m);
  std::stable_sort(idx.begin(), idx.end(),
                   [&](std::size_t a, std::size_t b) { return p.position[a].y > p.position[b].y; });
  return idx;
}

// Upper end of the colour scale: the next "nice" value at or above vmax.
double scale_top(double vmax) {
  if (!(vmax > 0) || !std::isfinite(vmax)) return 1;
  const auto t = nice_ticks(0, vmax, 4);
  const double step = t.size() > 1 ? t[1] - t[0] : vmax;
  return t.back() >= vmax * (1 - 1e-12) ? t.back() : t.back() + step;
}

std::string axis_ticks(const Extent& e, double scale, double w, double h) {
  std::string s;
  for (double t : nice_ticks(e.x0 * mm, e.x1 * mm, 5)) {
    const double x = left + (t - e.x0 * mm) * scale;
    s += "<line x1=\"" + px(x) + "\" y1=\"" + px(top + h) + "\" x2=\"" + px(x) + "\" y2=\"" + px(top + h + 5) +
         "\" stroke=\"#444\"/>\n<text x=\"" + px(x) + "\" y=\"" + px(top + h + 17) +
         "\" text-anchor=\"middle\">" + short_number(t, 4) + "</text>\n";
  }
  for (double t : nice_ticks(e.z0 * mm, e.z1 * mm, 8)) {
    const double y = top + h - (t - e.z0 * mm) * scale;
    s += "<line x1=\"" + px(left - 5) + "\" y1=\"" + px(y) + "\" x2=\"" + px(left) + "\" y2=\"" + px(y) +
         "\" stroke=\"#444\"/>\n<text x=\"" + px(left - 8) + "\" y=\"" + px(y + 4) + "\" text-anchor=\"end\">" +
         short_number(t, 4) + "</text>\n";
  }
  s += "<rect x=\"" + px(left) + "\" y=\"" + px(top) + "\" width=\"" + px(w) + "\" height=\"" + px(h) +
       "\" fill=\"none\" stroke=\"#444\"/>\n";
  s += "<text x=\"" + px(left + w / 2) + "\" y=\"" + px(top + h + 36) + "\" text-anchor=\"middle\">x [mm]</text>\n";
  const double yc = top + h / 2;
  s += "<text x=\"14\" y=\"" + px(yc) + "\" text-anchor=\"middle\" transform=\"rotate(-90 14 " + px(yc) +
       ")\">z [mm]</text>\n";
  return s;
}

std::string colour_bar(double vtop, double x, double h) {
  const double bar_h = std::min(h, 300.0), y0 = top + h - bar_h;
  std::string s = "<defs><linearGradient id=\"speed-scale\" x1=\"0\" y1=\"1\" x2=\"0\" y2=\"0\">";
  for (int k = 0; k <= 8; ++k)
    s += "<stop offset=\"" + svg_fixed(k / 8.0, 3) + "\" stop-color=\"" + viridis(k / 8.0) + "\"/>";
  s += "</linearGradient></defs>\n<rect id=\"colour-bar\" x=\"" + px(x) + "\" y=\"" + px(y0) +
       "\" width=\"14\" height=\"" + px(bar_h) + "\" fill=\"url(#speed-scale)\" stroke=\"#444\"/>\n";
  for (double t : nice_ticks(0, vtop, 4)) {
    const double y = y0 + bar_h - t / vtop * bar_h;
    s += "<line x1=\"" + px(x + 14) + "\" y1=\"" + px(y) + "\" x2=\"" + px(x + 18) + "\" y2=\"" + px(y) +
         "\" stroke=\"#444\"/>\n<text x=\"" + px(x + 21) + "\" y=\"" + px(y + 4) + "\">" + short_number(t, 3) +
         "</text>\n";
  }
  const double yc = y0 + bar_h / 2;
  s += "<text x=\"" + px(x + 76) + "\" y=\"" + px(yc) + "\" text-anchor=\"middle\" transform=\"rotate(-90 " +
       px(x + 76) + " " + px(yc) + ")\">speed [m/s]</text>\n";
  return s;
}
}  // namespace

ProjectedEllipse project_on_xz(const ParticleType& type, Quat orientation) {
  double R[9];
  rotation_matrix(orientation, R);
  const double d[3] = {type.a * type.a, type.b * type.b, type.c * type.c};
  double mxx = 0, mzz = 0, mxz = 0;  // M = R diag(d) R^T, rows/columns x and z
  for (int k = 0; k < 3; ++k) {
    mxx += R[k] * R[k] * d[k];
    mzz += R[6 + k] * R[6 + k] * d[k];
    mxz += R[k] * R[6 + k] * d[k];
  }
  double theta = 0.5 * std::atan2(2 * mxz, mxx - mzz);  // an eigenvector's direction
  if (theta > pi / 4) theta -= pi / 2;                 // the other one, nearer to x
  if (theta < -pi / 4) theta += pi / 2;
  const double c = std::cos(theta), s = std::sin(theta);
  ProjectedEllipse e;
  e.rx = std::sqrt(std::max(0.0, mxx * c * c + 2 * mxz * s * c + mzz * s * s));
  e.rz = std::sqrt(std::max(0.0, mxx * s * s - 2 * mxz * s * c + mzz * c * c));
  e.angle_deg = theta * 180 / pi;
  return e;
}

std::string side_view_svg(const ParticleStore& p, const SideViewOptions& o) {
  const Extent e = extent_of(p, o);
  const double wmm = (e.x1 - e.x0) * mm, hmm = (e.z1 - e.z0) * mm;
  const double scale = std::min(max_w / wmm, max_h / hmm);  // px per mm
  const double w = wmm * scale, h = hmm * scale;
  const double width = left + w + right, height = top + h + bottom;
  const std::vector<std::size_t> idx = drawn(p, o.max_particles);
  double vmax = 0;
  for (std::size_t i : idx) vmax = std::max(vmax, norm(p.velocity[i]));
  const double vtop = scale_top(vmax);

  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" id=\"side-view\" width=\"" + px(width) +
                  "\" height=\"" + px(height) + "\" viewBox=\"0 0 " + px(width) + " " + px(height) +
                  "\" font-family=\"sans-serif\" font-size=\"11\">\n<rect width=\"100%\" height=\"100%\" "
                  "fill=\"white\"/>\n";
  s += "<text x=\"" + px(width / 2) + "\" y=\"18\" text-anchor=\"middle\" font-size=\"13\" font-weight=\"bold\">"
       "Side view (x-z, seen from -y): " + std::to_string(idx.size()) + " of " + std::to_string(p.owned()) +
       " particles" + (e.cropped ? "; top of the box cut off" : "") + "</text>\n";
  s += "<svg id=\"side-view-particles\" x=\"" + px(left) + "\" y=\"" + px(top) + "\" width=\"" + px(w) +
       "\" height=\"" + px(h) + "\" viewBox=\"" + svg_fixed(e.x0 * mm, 4) + " " + svg_fixed(-e.z1 * mm, 4) + " " +
       svg_fixed(wmm, 4) + " " + svg_fixed(hmm, 4) + "\" preserveAspectRatio=\"none\">\n";
  s += "<rect x=\"" + svg_fixed(e.x0 * mm, 4) + "\" y=\"" + svg_fixed(-e.z1 * mm, 4) + "\" width=\"" +
       svg_fixed(wmm, 4) + "\" height=\"" + svg_fixed(hmm, 4) + "\" fill=\"#f4f4f4\"/>\n";
  s += "<g stroke=\"#000\" stroke-opacity=\"0.45\" stroke-width=\"" + short_number(0.6 / scale, 3) + "\">\n";
  for (std::size_t i : idx) {
    const ProjectedEllipse pe = project_on_xz(p.type_of(i), p.orientation[i]);
    const std::string cx = svg_fixed(p.position[i].x * mm, 4), cy = svg_fixed(-p.position[i].z * mm, 4);
    s += "<ellipse cx=\"" + cx + "\" cy=\"" + cy + "\" rx=\"" + short_number(pe.rx * mm, 6) + "\" ry=\"" +
         short_number(pe.rz * mm, 6) + "\" fill=\"" + viridis(norm(p.velocity[i]) / vtop) + "\"";
    // SVG y points down (-z): a turn from +x towards +z is a negative SVG angle.
    if (std::fabs(pe.angle_deg) > 1e-9)
      s += " transform=\"rotate(" + short_number(-pe.angle_deg, 6) + " " + cx + " " + cy + ")\"";
    s += "/>\n";
  }
  s += "</g>\n</svg>\n";
  s += axis_ticks(e, scale, w, h);
  s += colour_bar(vtop, left + w + 18, h);
  return s + "</svg>\n";
}

}  // namespace ovoid::output
