#include "orientation_writer.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "output_common/orientation_svg.hpp"
#include "output_common/atomic_file.hpp"
#include "output_common/number_text.hpp"
#include "output_common/output_files.hpp"
#include "output_common/state_io.hpp"

namespace ovoid::output {

namespace {
double checked_bin_degrees(const ParamSet& params) {
  const double w = params.real("bin_degrees");
  const double bins = 180.0 / w;
  if (!(w > 0) || std::fabs(bins - std::round(bins)) > 1e-9 * bins)
    throw std::invalid_argument("[" + params.section() + "] bin_degrees = " + number_text(w) +
                                " does not divide 180 deg into whole bins (e.g. 1, 1.5, 2, 3, 5, 10)");
  return w;
}
constexpr std::uint32_t state_layout = 1;
std::string prefix_of(const ParamSet& params) {
  const std::string prefix = params.has("prefix") ? params.text("prefix") : "";
  check_prefix(prefix);
  return prefix;
}
}  // namespace

void OrientationWriter::declare(ParamSpecs& specs) {
  specs.push_back(real("bin_degrees", "3", "deg", "width of a longitude bin; must divide 180")
                      .positive()
                      .range(0, 90));
  specs.push_back(boolean("accumulate", "false",
                          "count every written frame; false: only the latest (at the end the final) frame"));
  specs.push_back(text("prefix", "", "prepended to the file names: <prefix>orientation.csv/.svg"));
}

OrientationWriter::OrientationWriter(const ParamSet& params, const PluginContext& ctx)
    : accumulate_(params.boolean("accumulate")), stats_(checked_bin_degrees(params)) {
  const std::string folder = output_folder(ctx, "orientation");
  const std::string prefix = prefix_of(params);
  csv_path_ = in_folder(folder, prefix + "orientation.csv");
  svg_path_ = in_folder(folder, prefix + "orientation.svg");
}

void OrientationWriter::write(const Frame& frame) {
  if (!frame.particles || (last_step_ && *last_step_ == frame.step)) return;
  if (!accumulate_) { stats_.clear(); frames_ = 0; }
  const ParticleStore& p = *frame.particles;
  for (std::size_t i = 0; i < p.owned(); ++i) stats_.add(rotate(p.orientation[i], Vec3{1, 0, 0}));
  ++frames_;
  last_step_ = frame.step;
  last_time_ = frame.time;
  save();
}

void OrientationWriter::finish(const Frame& last, const std::string& /*status*/) {
  write(last);  // the final frame, when the interval skipped it
  save();       // also when no frame had particles: empty but valid files
}

std::string OrientationWriter::csv() const {
  std::string out = "bin_start_deg,xoy,xoz,yoz\n";
  for (std::size_t k = 0; k < stats_.bins(); ++k) {
    append_number(out, static_cast<double>(k) * stats_.bin_degrees());
    for (Plane p : all_planes) {
      out += ',';
      append_number(out, stats_.counts(p)[k]);
    }
    out += '\n';
  }
  return out;
}

std::string OrientationWriter::caption() const {
  char figures[96];  // a caption reads best with a few significant digits
  std::snprintf(figures, sizeof figures, " (last t = %.6g s); bins of %g deg; ", last_time_,
                stats_.bin_degrees());
  char order[32];
  std::snprintf(order, sizeof order, "; S = %.4f", stats_.q_eigenvalues()[0]);
  return "axis a of " + std::to_string(stats_.samples()) + " particle samples over " +
         std::to_string(frames_) + (frames_ == 1 ? " frame" : " frames") + figures +
         "a and -a are one orientation, drawn at alpha and alpha + 180" + order;
}

void OrientationWriter::save() const {
  replace_file_atomically(csv_path_, csv());
  replace_file_atomically(svg_path_, orientation_svg(stats_, caption()));
}

void OrientationWriter::save_state(std::ostream& out) const {
  state::put_layout(out, state_layout);
  state::put(out, last_step_); state::put(out, last_time_); state::put(out, frames_);
  stats_.save(out);
}

void OrientationWriter::load_state(std::istream& in) {
  state::expect_layout(in, state_layout, "orientation");
  state::get(in, last_step_); state::get(in, last_time_); state::get(in, frames_);
  stats_.load(in);
}

void OrientationWriter::report(Figures& figures) const {
  figures.set("frames", static_cast<double>(frames_), "-");
  figures.set("samples", static_cast<double>(stats_.samples()), "-");
  for (Plane p : all_planes)
    figures.set(std::string("normal_to_") + plane_column(p), static_cast<double>(stats_.normal_to(p)), "-");
  if (stats_.samples() == 0) return;  // no orientation to describe
  const auto ev = stats_.q_eigenvalues();
  figures.set("order_parameter", ev[0], "-");
  for (int k = 0; k < 3; ++k) figures.set("q_eigenvalue_" + std::to_string(k + 1), ev[k], "-");
  const Vec3 m = stats_.mean_abs_axis();
  figures.set("mean_abs_ax", m.x, "-");
  figures.set("mean_abs_ay", m.y, "-");
  figures.set("mean_abs_az", m.z, "-");
}

}  // namespace ovoid::output
