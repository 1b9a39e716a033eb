#include "report_fluidization.hpp"

#include <cmath>

#include "ovoid/svg.hpp"

namespace ovoid::output {

namespace {
struct Style {
  const char* name;
  const char* colour;
  Marker shape;
};
Style style_of(VelocityBranch b) {
  switch (b) {
    case VelocityBranch::rising: return {"rising U", "#1f77b4", Marker::circle};
    case VelocityBranch::falling: return {"falling U", "#d62728", Marker::triangle};
    default: return {"U held", "#7f7f7f", Marker::square};
  }
}

std::string number(double v, int digits = 4) { return short_number(v, digits); }

std::string row(const std::string& name, const std::string& value) {
  return "<tr><th>" + xml_escape(name) + "</th><td class=\"num\">" + xml_escape(value) + "</td></tr>\n";
}

// Rows of one branch's U_mf and its two fits.
std::string fit_rows(const std::string& branch, const MinimumFluidization* f, const std::string& absent) {
  if (!f) return row("U_mf, " + branch + " branch [m/s]", absent);
  std::string s = row("U_mf, " + branch + " branch [m/s]", f->found ? number(f->u_mf) : "not found: " + f->reason);
  if (f->fixed_bed_samples == 0) return s;
  s += row("plateau dP/W, " + branch,
           number(f->plateau, 3) + " +- " + number(f->plateau_std, 2) + " over U = " + number(f->plateau_from, 3) +
               " to " + number(f->plateau_to, 3) + " m/s (" + std::to_string(f->plateau_samples) + " rows)");
  s += row("fixed-bed fit, " + branch,
           number(f->fixed_bed_linear, 3) + " U + " + number(f->fixed_bed_quadratic, 3) + " U^2 over U = " +
               number(f->fixed_bed_from, 3) + " to " + number(f->fixed_bed_to, 3) + " m/s (" +
               std::to_string(f->fixed_bed_samples) + " rows)");
  return s;
}

const FluidizationView::Branch* branch(const FluidizationView& v, VelocityBranch b) {
  for (const auto& x : v.branches)
    if (x.which == b) return &x;
  return nullptr;
}

// The fit drawn by the branch's colour: its fixed-bed line from 0 to U_mf,
// its plateau from U_mf on, and U_mf as a vertical line.
void add_fit(LinePlot& p, const FluidizationView::Branch& b) {
  if (!b.fit.found) return;
  const Style st = style_of(b.which);
  const MinimumFluidization& f = b.fit;
  PlotSeries line{std::string("fit, ") + st.name, st.colour, {}, {}};
  for (int k = 0; k <= 24; ++k) {  // the fixed-bed curve up to U_mf
    const double u = f.u_mf * k / 24;
    line.x.push_back(u);
    line.y.push_back(f.fixed_bed_linear * u + f.fixed_bed_quadratic * u * u);
  }
  line.x.push_back(std::max(f.u_mf, f.plateau_to));
  line.y.push_back(f.plateau);
  p.series.push_back(line);
  p.references.push_back({f.u_mf, "U_mf = " + number(f.u_mf, 3) + " m/s (" + st.name + ")", true, st.colour});
}
// Leaves out the samples without gas flow.
void drop_no_gas(BranchSamples& s) {
  BranchSamples kept;
  for (std::size_t i = 0; i < s.velocity.size(); ++i) {
    if (!(s.velocity[i] > 0)) continue;
    kept.velocity.push_back(s.velocity[i]);
    kept.pressure_drop_per_weight.push_back(s.pressure_drop_per_weight[i]);
    kept.bed_height.push_back(s.bed_height[i]);
  }
  s = std::move(kept);
}
}  // namespace

FluidizationView fluidization_view(const MonitorHistory& h, double weight_per_area) {
  FluidizationView v;
  if (!h.has("superficial_velocity") || !h.has("pressure_drop_per_weight")) return v;
  v.has_gas = true;
  const std::vector<double> u = h.column("superficial_velocity"), dpw = h.column("pressure_drop_per_weight"),
                            height = h.column("bed_height"), eps = h.column("porosity"), t = h.times();
  v.weight_per_area = weight_per_area;
  for (std::size_t i = dpw.size(); i-- > 0;)
    if (std::isfinite(dpw[i])) { v.pressure_drop_per_weight = dpw[i]; break; }
  // The packed bed: the last row before the gas first flows.
  for (std::size_t i = 0; i < u.size(); ++i) {
    if (!(u[i] > 0)) continue;
    if (i > 0 && std::isfinite(height[i - 1])) {
      v.packed_known = true;
      v.packed_time = t[i - 1];
      v.packed_height = height[i - 1];
      v.packed_porosity = std::isfinite(eps[i - 1]) ? eps[i - 1] : -1;
    }
    break;
  }
  v.bin_width = velocity_bin_width(u);
  for (VelocityBranch b : {VelocityBranch::rising, VelocityBranch::falling, VelocityBranch::held}) {
    FluidizationView::Branch br{b, branch_samples(u, dpw, height, b), {}, {}};
    if (b == VelocityBranch::held) drop_no_gas(br.samples);  // the pour and the packed bed before the gas
    if (br.samples.velocity.empty()) continue;
    br.bins = bin_by_velocity(br.samples, v.bin_width);
    if (b != VelocityBranch::held) br.fit = fit_minimum_fluidization(br.samples.velocity, br.samples.pressure_drop_per_weight);
    v.branches.push_back(std::move(br));
  }
  return v;
}

std::string fluidization_table(const FluidizationView& v) {
  if (!v.has_gas) return "";
  std::string s = "<table id=\"fluidization\">\n";
  s += row("bed weight per floor area W (buoyancy subtracted) [Pa]", number(v.weight_per_area, 5));
  s += row("dP/W now", number(v.pressure_drop_per_weight, 4));
  if (v.packed_known) {
    s += row("packed bed before the gas: t [s]", number(v.packed_time, 4));
    s += row("packed bed height [m]", number(v.packed_height, 4));
    if (v.packed_porosity >= 0) s += row("packed bed porosity", number(v.packed_porosity, 4));
  } else {
    s += row("packed bed before the gas", "not seen (the gas flowed from the first row)");
  }
  const FluidizationView::Branch* fall = branch(v, VelocityBranch::falling);
  const FluidizationView::Branch* rise = branch(v, VelocityBranch::rising);
  s += fit_rows("falling", fall ? &fall->fit : nullptr, "no falling branch (the inlet never slowed)");
  if (rise) s += fit_rows("rising", &rise->fit, "");
  return s + "</table>\n";
}

std::vector<PlotFigure> fluidization_plots(const FluidizationView& v) {
  std::vector<PlotFigure> out;
  if (!v.has_gas || v.branches.empty()) return out;
  LinePlot dp;
  dp.id = "plot-pressure_drop_per_weight_vs_velocity";
  dp.title = "Pressure drop / bed weight against superficial velocity";
  dp.x_label = "superficial velocity U [m/s]";
  dp.y_label = "dP / W [-]";
  dp.y_from_zero = true;
  LinePlot ex = dp;
  ex.id = "plot-bed_expansion_vs_velocity";
  ex.title = v.packed_known ? "Bed expansion against superficial velocity" : "Bed height against superficial velocity";
  ex.y_label = v.packed_known ? "bed height / packed bed height [-]" : "bed height [m]";
  ex.y_from_zero = false;
  const double h0 = v.packed_known && v.packed_height > 0 ? v.packed_height : 1;
  for (const auto& b : v.branches) {
    const Style st = style_of(b.which);
    PlotSeries p{st.name, st.colour, {}, {}, true, st.shape, false, {}};  // the fit is the line here
    PlotSeries e{st.name, st.colour, {}, {}, true, st.shape, b.which != VelocityBranch::held, {}};
    for (const VelocityBin& bin : b.bins) {
      p.x.push_back(bin.velocity);
      p.y.push_back(bin.pressure_drop_per_weight);
      p.y_error.push_back(bin.pressure_drop_per_weight_std);
      e.x.push_back(bin.velocity);
      e.y.push_back(bin.bed_height / h0);
      e.y_error.push_back(bin.bed_height_std / h0);
    }
    dp.series.push_back(p);
    ex.series.push_back(e);
  }
  dp.references.push_back({1, "dP = W", false, "#444"});
  for (const auto& b : v.branches) add_fit(dp, b);
  const std::string bins = "Each point is the mean over a velocity bin of " + number(v.bin_width, 3) +
                           " m/s of one branch (rising U: the inlet speeding up; falling: slowing down; held: "
                           "constant), the bar +- one standard deviation of the rows in the bin.";
  out.push_back({svg_line_plot(dp),
                 "Frictional pressure drop divided by the buoyant bed weight per floor area W = " +
                     number(v.weight_per_area, 4) + " Pa, against superficial velocity. " + bins +
                     " Solid lines: the fit of each branch, the fixed-bed curve a U + b U^2 "
                     "up to U_mf and the plateau above it; dashed verticals: U_mf (docs/fluidization.md)."});
  out.push_back({svg_line_plot(ex),
                 (v.packed_known ? "Bed height (twice the mean particle centre height) over the packed bed height " +
                                       number(v.packed_height, 4) + " m before the gas flowed, "
                                 : std::string("Bed height (twice the mean particle centre height), ")) +
                     "against superficial velocity. " + bins});
  return out;
}

}  // namespace ovoid::output
