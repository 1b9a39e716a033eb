// The report's time-series plots, made from the collected monitor history.
#pragma once
#include <string>
#include <vector>

#include "monitor_history.hpp"

namespace ovoid::output {

// One plot and the caption saying what it shows.
struct PlotFigure {
  std::string svg, caption;
};

// One <svg id="plot-KEY"> per plot whose monitors occur in the history:
// kinetic energy, contacts, coordination number, bed height, porosity, rms
// speed, pressure drop and superficial velocity against time. A positive
// bed_weight_per_area (Pa) is drawn as a reference line in the pressure-drop
// plot: the frictional pressure drop of a fluidized bed.
std::vector<PlotFigure> report_plots(const MonitorHistory& history, double bed_weight_per_area);

// <figure> with the plot and its caption.
std::string figure_html(const PlotFigure& f);

// Whether a monitor is kept in the history (drawn in a plot or used by the
// fluidization section).
bool plotted_monitor(const std::string& name);

}  // namespace ovoid::output
