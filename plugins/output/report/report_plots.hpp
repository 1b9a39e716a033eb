// The report's time-series plots, made from the collected monitor history.
#pragma once
#include <string>
#include <vector>

#include "monitor_history.hpp"

namespace ovoid::output {

// One <svg id="plot-KEY"> per plot whose monitors occur in the history:
// kinetic energy, contacts, coordination number, bed height, porosity, rms
// speed, pressure drop and superficial velocity against time, and pressure
// drop against superficial velocity (seed Figures 2 and 6). A positive
// bed_weight_per_area (Pa) is drawn as a reference line in the pressure-drop
// plots: the frictional pressure drop of a fluidized bed.
std::vector<std::string> report_plots(const MonitorHistory& history, double bed_weight_per_area);

// Whether a monitor is drawn in one of those plots.
bool plotted_monitor(const std::string& name);

}  // namespace ovoid::output
