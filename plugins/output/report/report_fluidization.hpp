// The report's fluidization section (scenes whose monitors have
// pressure_drop_per_weight, i.e. with gas): bed weight, dP/W, the packed bed
// before the gas, U_mf of each branch, and the plots of dP/W and of the bed
// expansion against superficial velocity, binned per branch. Made from the
// page's own history with the functions of summary.json (ovoid/fluidization.hpp).
#pragma once
#include <string>
#include <vector>

#include "monitor_history.hpp"
#include "ovoid/fluidization.hpp"
#include "report_plots.hpp"

namespace ovoid::output {

struct FluidizationView {
  bool has_gas = false;                 // the history has the velocity and dP/W
  double weight_per_area = 0;           // Pa, latest
  double pressure_drop_per_weight = 0;  // latest
  bool packed_known = false;
  double packed_time = 0, packed_height = 0, packed_porosity = -1;
  double bin_width = 0;
  struct Branch {
    VelocityBranch which;
    BranchSamples samples;
    std::vector<VelocityBin> bins;
    MinimumFluidization fit;
  };
  std::vector<Branch> branches;  // rising, falling, held (those with samples)
};

FluidizationView fluidization_view(const MonitorHistory& h, double weight_per_area);

// The table (id "fluidization"), "" without gas.
std::string fluidization_table(const FluidizationView& v);

// dP/W against U (id plot-pressure_drop_per_weight_vs_velocity) and bed
// expansion against U (id plot-bed_expansion_vs_velocity), with captions.
std::vector<PlotFigure> fluidization_plots(const FluidizationView& v);

}  // namespace ovoid::output
