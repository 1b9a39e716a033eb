#include "sim/fluidization_record.hpp"

#include <cmath>

#include "ovoid/errors.hpp"
#include "core/binary_io.hpp"

#include "ovoid/fluidization.hpp"

namespace ovoid {

namespace {
double value_of(const Figures& f, const char* name) {
  const Figure* x = f.find(name);
  return x ? x->value : NAN;
}
// JSON null for what is not a number.
nlohmann::ordered_json finite_or_null(double v) { return std::isfinite(v) ? nlohmann::ordered_json(v) : nullptr; }

nlohmann::ordered_json fit_json(const MinimumFluidization& m) {
  nlohmann::ordered_json o;
  if (m.found) o["u_mf"] = m.u_mf;
  else o["u_mf_not_found"] = m.reason;
  if (m.fixed_bed_samples == 0) return o;
  o["fixed_bed_linear"] = m.fixed_bed_linear;
  o["fixed_bed_quadratic"] = m.fixed_bed_quadratic;
  o["fixed_bed_velocity_range"] = {m.fixed_bed_from, m.fixed_bed_to};
  o["fixed_bed_samples"] = m.fixed_bed_samples;
  o["plateau_pressure_drop_per_weight"] = m.plateau;
  o["plateau_pressure_drop_per_weight_std"] = m.plateau_std;
  o["plateau_velocity_range"] = {m.plateau_from, m.plateau_to};
  o["plateau_samples"] = m.plateau_samples;
  return o;
}
}  // namespace

void FluidizationRecord::sample(std::uint64_t step, double time, const Figures& monitors, bool all_inserted) {
  if (last_step_ && *last_step_ == step) return;
  last_step_ = step;
  const double u = value_of(monitors, "superficial_velocity");
  if (!gas_started_ && std::isfinite(u) && u > 0) gas_started_ = true;
  if (!gas_started_ && all_inserted) {
    const double eps = value_of(monitors, "porosity");
    packed_known_ = true;
    packed_time_ = time;
    packed_porosity_ = std::isfinite(eps) ? eps : -1;
    packed_height_ = value_of(monitors, "bed_height");
  }
  time_.push_back(time);
  velocity_.push_back(u);
  dp_per_weight_.push_back(value_of(monitors, "pressure_drop_per_weight"));
  bed_height_.push_back(value_of(monitors, "bed_height"));
}

nlohmann::ordered_json FluidizationRecord::summary(const Figures& latest, double floor_area) const {
  nlohmann::ordered_json j;
  j["bed_weight_per_area"] = finite_or_null(value_of(latest, "bed_weight_per_area"));
  j["weight"] = "buoyant: W = sum (m - rho_g V) g / A";
  j["floor_area"] = floor_area;
  j["pressure_drop_per_weight"] = finite_or_null(value_of(latest, "pressure_drop_per_weight"));
  j["samples"] = time_.size();
  j["sample_interval_steps"] = interval_steps;
  if (packed_known_) {
    nlohmann::ordered_json p;
    p["time"] = packed_time_;
    if (packed_porosity_ >= 0) p["porosity"] = packed_porosity_;
    p["bed_height"] = finite_or_null(packed_height_);
    j["packed"] = p;
  }
  const double width = velocity_bin_width(velocity_);
  j["bin_width"] = width;
  const double h0 = packed_known_ && packed_height_ > 0 ? packed_height_ : NAN;
  for (VelocityBranch b : {VelocityBranch::rising, VelocityBranch::falling}) {
    const BranchSamples s = branch_samples(velocity_, dp_per_weight_, bed_height_, b);
    if (s.velocity.empty()) continue;
    nlohmann::ordered_json o = fit_json(fit_minimum_fluidization(s.velocity, s.pressure_drop_per_weight));
    nlohmann::ordered_json bins = nlohmann::ordered_json::array();
    for (const VelocityBin& v : bin_by_velocity(s, width)) {
      nlohmann::ordered_json x;
      x["velocity"] = v.velocity;
      x["samples"] = v.samples;
      x["pressure_drop_per_weight"] = v.pressure_drop_per_weight;
      x["pressure_drop_per_weight_std"] = v.pressure_drop_per_weight_std;
      x["bed_height"] = finite_or_null(v.bed_height);
      x["bed_height_std"] = finite_or_null(v.bed_height_std);
      x["expansion"] = finite_or_null(v.bed_height / h0);
      bins.push_back(x);
    }
    o["bins"] = bins;
    j[branch_name(b)] = o;
  }
  if (j.contains("falling") && j["falling"].contains("u_mf")) {
    j["u_mf"] = j["falling"]["u_mf"];
    j["u_mf_branch"] = "falling";
  }
  return j;
}

void FluidizationRecord::save(std::ostream& out) const {
  io::put(out, time_); io::put(out, velocity_); io::put(out, dp_per_weight_); io::put(out, bed_height_);
  io::put(out, static_cast<std::uint8_t>(last_step_.has_value()));
  io::put(out, last_step_.value_or(0));
  io::put(out, static_cast<std::uint8_t>(gas_started_));
  io::put(out, static_cast<std::uint8_t>(packed_known_));
  io::put(out, packed_time_); io::put(out, packed_porosity_); io::put(out, packed_height_);
}

void FluidizationRecord::load(std::istream& in) {
  FluidizationRecord r;
  io::get(in, r.time_); io::get(in, r.velocity_); io::get(in, r.dp_per_weight_); io::get(in, r.bed_height_);
  const std::size_t n = r.time_.size();
  if (r.velocity_.size() != n || r.dp_per_weight_.size() != n || r.bed_height_.size() != n)
    throw InputError("checkpoint's fluidization samples are damaged (columns of unequal length)");
  std::uint8_t has_last = 0, started = 0, packed = 0;
  std::uint64_t last = 0;
  io::get(in, has_last); io::get(in, last);
  if (has_last) r.last_step_ = last;
  io::get(in, started); io::get(in, packed);
  r.gas_started_ = started;
  r.packed_known_ = packed;
  io::get(in, r.packed_time_); io::get(in, r.packed_porosity_); io::get(in, r.packed_height_);
  *this = std::move(r);
}

}  // namespace ovoid
