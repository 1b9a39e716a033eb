#include "report_html.hpp"

#include <cmath>
#include <cstdio>
#include <ctime>

#include "output_common/orientation_svg.hpp"
#include "ovoid/svg.hpp"
#include "report_fluidization.hpp"
#include "report_plots.hpp"

namespace ovoid::output {

namespace {
constexpr double rose_bin_degrees = 3;  // the seed's Figure 5

const char* const css =
    "body{font-family:sans-serif;font-size:14px;color:#222;background:#fafafa;margin:16px auto;"
    "max-width:1180px;padding:0 12px}"
    "h1{font-size:22px;margin:4px 0}h2{font-size:17px;margin:18px 0 8px;border-bottom:1px solid #ccc}"
    ".status{display:inline-block;padding:3px 10px;border-radius:4px;color:white;font-weight:bold}"
    ".status-running{background:#1f77b4}.status-ok{background:#2ca02c}.status-failed{background:#d62728}"
    ".status-stopped{background:#ff7f0e}"
    ".message{white-space:pre-wrap;color:#a00;font-family:monospace}"
    "table{border-collapse:collapse;background:white;margin:4px 0}"
    "td,th{border:1px solid #ccc;padding:2px 8px;text-align:left}td.num{text-align:right;"
    "font-family:monospace}th{background:#eee}"
    ".row{display:flex;flex-wrap:wrap;gap:16px;align-items:flex-start}"
    ".grid{display:flex;flex-wrap:wrap;gap:10px}svg{background:white;border:1px solid #ddd}"
    ".note{color:#666;font-size:12px}"
    "figure{margin:0;background:white;border:1px solid #ddd;padding:4px}figure svg{border:none}"
    "figcaption{max-width:552px;font-size:12px;color:#444;padding:2px 4px}";

std::string number(double v) { return short_number(v, 6); }

std::string row(const std::string& name, const std::string& value, bool numeric = false) {
  return "<tr><th>" + xml_escape(name) + "</th><td" + (numeric ? " class=\"num\"" : "") + ">" +
         xml_escape(value) + "</td></tr>\n";
}

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M:%S UTC", &tm);
  return buf;
}

// "running", "ok" (completed, settled), "stopped" (interrupted by a signal:
// its last state is good) or "failed" (the status is the error).
const char* status_class(const ReportPage& p) {
  if (!p.final) return "running";
  if (p.status == "interrupted") return "stopped";
  return p.status == "completed" || p.status == "settled" ? "ok" : "failed";
}

std::string summary(const ReportPage& p) {
  const Frame& f = *p.frame;
  std::string s = "<section id=\"summary\"><h2>Run</h2>\n<table>\n";
  s += row("run", p.run_name);
  s += row("status", std::string(status_class(p)) == "failed" ? "failed" : p.status);
  s += row("step", std::to_string(f.step), true);
  s += row("simulated time [s]", number(f.time), true);
  if (f.particles) s += row("particles", std::to_string(f.particles->owned()), true);
  if (f.cells) s += row("gas cells", std::to_string(f.cells->nx) + " x " + std::to_string(f.cells->ny) +
                        " x " + std::to_string(f.cells->nz));
  s += row("frames collected", std::to_string(p.history->frames()), true);
  s += row("wall time since the writer started [s]", number(p.wall_seconds), true);
  if (p.wall_seconds > 0) s += row("simulated s per wall s", number(f.time / p.wall_seconds), true);
  s += "</table>\n";
  if (std::string(status_class(p)) == "failed")
    s += "<p class=\"message\">" + xml_escape(p.status) + "</p>\n";
  return s + "</section>\n";
}

std::string monitors(const ReportPage& p) {
  std::string s = "<section id=\"monitors\"><h2>Monitors at step " + std::to_string(p.frame->step) + "</h2>\n";
  if (!p.frame->monitors || p.frame->monitors->all().empty()) return s + "<p class=\"note\">none</p></section>\n";
  s += "<table>\n<thead><tr><th>name</th><th>value</th><th>unit</th></tr></thead>\n<tbody>\n";
  for (const Figure& m : p.frame->monitors->all())
    s += "<tr><td>" + xml_escape(m.name) + "</td><td class=\"num\">" + number(m.value) + "</td><td>" +
         xml_escape(m.unit) + "</td></tr>\n";
  return s + "</tbody>\n</table>\n</section>\n";
}

std::string plots(const ReportPage& p) {
  const MonitorHistory& h = *p.history;
  std::string s = "<section id=\"plots\"><h2>Time series</h2>\n<div class=\"grid\">\n";
  for (const PlotFigure& f : report_plots(h, p.bed_weight_per_area)) s += figure_html(f);
  s += "</div>\n<p class=\"note\">" + std::to_string(h.frames()) + " frames; each point is the mean of " +
       std::to_string(h.stride()) + (h.stride() == 1 ? " frame" : " consecutive frames") + " (at most " +
       std::to_string(h.capacity()) + " points per series are kept; pairs are merged beyond that)";
  if (h.ignored_monitors() > 0) s += "; " + std::to_string(h.ignored_monitors()) + " monitors not collected";
  return s + ".</p>\n</section>\n";
}

// Bed weight, dP/W, the packed bed, U_mf and the dP/W and expansion plots.
std::string fluidization(const ReportPage& p) {
  const FluidizationView v = fluidization_view(*p.history, p.bed_weight_per_area);
  if (!v.has_gas) return "";
  std::string s = "<section id=\"fluidization-section\"><h2>Fluidization</h2>\n" + fluidization_table(v);
  s += "<div class=\"grid\">\n";
  for (const PlotFigure& f : fluidization_plots(v)) s += figure_html(f);
  return s + "</div>\n<p class=\"note\">From this page's rows (the series above); summary.json's "
             "\"fluidization\" gives the same figures from samples every 200 steps.</p>\n</section>\n";
}

std::string side_view(const ReportPage& p) {
  std::string s = "<section id=\"particles\"><h2>Particles</h2>\n";
  if (!p.frame->particles) return s + "<p class=\"note\">no particle data in this frame</p></section>\n";
  if (p.side_view.max_particles == 0) return s + "<p class=\"note\">side view off (max_particles_drawn = 0)</p></section>\n";
  return s + figure_html({side_view_svg(*p.frame->particles, p.side_view),
                          "The particles at t = " + number(p.frame->time) +
                              " s seen from -y: each ellipsoid drawn as its exact projection on the x-z plane, "
                              "filled by its speed on the colour bar (m/s); far particles drawn first."}) +
         "</section>\n";
}

std::string roses(const ReportPage& p) {
  std::string s = "<section id=\"orientation\"><h2>Orientation of axis a</h2>\n";
  if (!p.frame->particles) return s + "<p class=\"note\">no particle data in this frame</p></section>\n";
  const ParticleStore& ps = *p.frame->particles;
  OrientationStats stats(rose_bin_degrees);
  for (std::size_t i = 0; i < ps.owned(); ++i) stats.add(rotate(ps.orientation[i], Vec3{1, 0, 0}));
  char order[48];
  std::snprintf(order, sizeof order, "; S = %.4f", stats.q_eigenvalues()[0]);
  const std::string caption = "axis a of " + std::to_string(stats.samples()) + " particles at t = " +
                              short_number(p.frame->time, 6) + " s; bins of 3 deg" +
                              (stats.samples() ? order : "");
  return s + figure_html({orientation_svg_element(stats, caption),
                          "Roses of the direction of each particle's axis a projected on the X-O-Y, X-O-Z and "
                          "Y-O-Z planes: the length of each 3-degree sector is the number of particles in it "
                          "(the outer ring's count is written under each rose, with the particles whose axis "
                          "is normal to the plane); S is the order parameter (near 0 random, 1 all aligned; "
                          "docs/output.md)."}) +
         "</section>\n";
}
}  // namespace

std::string report_html(const ReportPage& p) {
  const std::string cls = status_class(p);
  std::string s = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\"/>\n";
  if (!p.final && p.refresh > 0)
    s += "<meta http-equiv=\"refresh\" content=\"" + std::to_string(static_cast<long>(std::ceil(p.refresh))) +
         "\"/>\n";
  s += "<title>" + xml_escape(p.title) + " - ovoid report</title>\n<style>" + css + "</style>\n</head>\n<body>\n";
  s += "<h1>" + xml_escape(p.title) + "</h1>\n<p><span class=\"status status-" + cls + "\">" +
       (cls == "failed" ? std::string("failed") : xml_escape(p.status)) + "</span> step " +
       std::to_string(p.frame->step) + ", t = " + number(p.frame->time) + " s</p>\n";
  s += "<div class=\"row\">\n<div>\n" + summary(p) + monitors(p) + "</div>\n<div>\n" + side_view(p) +
       "</div>\n</div>\n";
  s += fluidization(p);
  s += plots(p);
  s += roses(p);
  s += "<p class=\"note\">Written by the ovoid report writer at " + utc_now() +
       (p.final ? "; final." : "; the run is going on, this page is rewritten as it goes.") +
       " Wall time per phase is in summary.json.</p>\n</body>\n</html>\n";
  return s;
}

}  // namespace ovoid::output
