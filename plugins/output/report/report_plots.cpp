#include "report_plots.hpp"

#include <algorithm>
#include <cmath>

#include "ovoid/svg.hpp"

namespace ovoid::output {

namespace {
const char* const palette[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e"};

struct PlotSpec {
  const char* key;                // id "plot-KEY"
  const char* title;
  std::vector<const char*> y;     // monitors on y against time (the first one must be present)
  bool log_if_wide = false;       // log y when the values span more than 3 decades
  bool weight_reference = false;  // draw the bed weight per area
  const char* caption;
};

const std::vector<PlotSpec>& specs() {
  static const std::vector<PlotSpec> all = {
      {"kinetic_energy", "Kinetic energy", {"kinetic_energy"}, true, false,
       "Kinetic energy of the particles (translation and rotation) against time; a log axis when it spans more "
       "than three decades."},
      {"contacts", "Contacts", {"contacts", "wall_contacts"}, false, false,
       "Particle-particle (contacts) and particle-wall contacts (wall contacts) against time."},
      {"coordination_number", "Coordination number", {"coordination_number"}, false, false,
       "Mean number of contacts per particle, 2 x particle-particle contacts / particles, against time."},
      {"bed_height", "Bed height", {"bed_height"}, false, false,
       "Bed height, twice the mean height of the particle centres above the floor, against time."},
      {"porosity", "Bed porosity", {"porosity"}, false, false,
       "Bed porosity, the void fraction of the sampling box inside the bed (docs/output.md), against time."},
      {"rms_speed", "RMS particle speed", {"rms_speed"}, true, false,
       "Root mean square speed of the particles against time."},
      {"pressure_drop", "Pressure drop", {"pressure_drop"}, false, true,
       "Frictional pressure drop across the bed (inlet pressure less the gas's own hydrostatic head) against "
       "time; dashed: the bed's buoyant weight per floor area W, the pressure drop of a fluidized bed."},
      {"superficial_velocity", "Superficial gas velocity", {"superficial_velocity"}, false, false,
       "Superficial gas velocity at the inlet against time."},
  };
  return all;
}

std::string label(const MonitorHistory& h, const std::string& name, const std::string& text) {
  const std::string unit = h.unit(name);
  return text + " [" + (unit.empty() ? "-" : unit) + "]";
}
std::string spaced(std::string name) {
  std::replace(name.begin(), name.end(), '_', ' ');
  return name;
}

bool spans_decades(const std::vector<double>& v) {
  double lo = INFINITY, hi = 0;
  for (double x : v) {
    if (!std::isfinite(x)) continue;
    if (x <= 0) return false;
    lo = std::min(lo, x);
    hi = std::max(hi, x);
  }
  return hi > 0 && hi > 1e3 * lo;
}
}  // namespace

bool plotted_monitor(const std::string& name) {
  if (name == "pressure_drop_per_weight" || name == "bed_weight_per_area") return true;  // fluidization section
  for (const PlotSpec& spec : specs()) {
    for (const char* y : spec.y)
      if (name == y) return true;
  }
  return false;
}

std::string figure_html(const PlotFigure& f) {
  return "<figure class=\"plot-figure\">\n" + f.svg + "<figcaption>" + xml_escape(f.caption) +
         "</figcaption>\n</figure>\n";
}

std::vector<PlotFigure> report_plots(const MonitorHistory& h, double bed_weight_per_area) {
  std::vector<PlotFigure> out;
  const std::vector<double> time = h.times();
  for (const PlotSpec& spec : specs()) {
    if (!h.has(spec.y.front())) continue;
    LinePlot plot;
    plot.id = std::string("plot-") + spec.key;
    plot.title = spec.title;
    plot.x_label = "time [s]";
    plot.y_label = label(h, spec.y.front(), spec.y.size() > 1 ? spec.title : spaced(spec.y.front()));
    for (std::size_t k = 0; k < spec.y.size(); ++k) {
      if (!h.has(spec.y[k])) continue;
      plot.series.push_back({spaced(spec.y[k]), palette[k % 4], time, h.column(spec.y[k])});
    }
    plot.log_y = spec.log_if_wide && spans_decades(plot.series.front().y);
    if (spec.weight_reference && bed_weight_per_area > 0)
      plot.references.push_back(
          {bed_weight_per_area, "buoyant bed weight / area W = " + short_number(bed_weight_per_area, 4) + " Pa"});
    out.push_back({svg_line_plot(plot), spec.caption});
  }
  return out;
}

}  // namespace ovoid::output
