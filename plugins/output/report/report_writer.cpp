#include "report_writer.hpp"

#include <cmath>
#include <stdexcept>

#include "output_common/atomic_file.hpp"
#include "output_common/output_files.hpp"
#include "output_common/state_io.hpp"
#include "ovoid/fluidization.hpp"
#include "report_html.hpp"
#include "report_plots.hpp"

namespace ovoid::output {

namespace {
std::string prefix_of(const ParamSet& params) {
  const std::string prefix = params.has("prefix") ? params.text("prefix") : "";
  check_prefix(prefix);
  return prefix;
}
// The run's name: the output folder's last component.
std::string folder_name(std::string folder) {
  while (folder.size() > 1 && folder.back() == '/') folder.pop_back();
  const auto slash = folder.find_last_of('/');
  return slash == std::string::npos ? folder : folder.substr(slash + 1);
}
std::size_t even_capacity(const ParamSet& params) {
  const auto n = static_cast<std::size_t>(params.integer("max_points"));
  return n - n % 2;  // merging pairs needs an even count; rounding down keeps "at most"
}
// The monitors the page plots. The others are not collected: among them are
// the wall-clock costs (wall_<phase>), which differ between any two runs, and
// the history goes into checkpoints, which a continued run must reproduce.
Figures plotted_only(const Figures* monitors) {
  Figures kept;
  if (monitors)
    for (const Figure& f : monitors->all())
      if (plotted_monitor(f.name)) kept.set(f.name, f.value, f.unit);
  return kept;
}
constexpr std::uint32_t state_layout = 1;
}  // namespace

void ReportWriter::declare(ParamSpecs& specs) {
  specs.push_back(text("title", "", "heading of the page (default: the output folder's name)"));
  specs.push_back(integer("max_particles_drawn", "20000",
                          "at most this many particles in the side view, evenly picked by index; 0: no side view")
                      .at_least(0));
  specs.push_back(real("refresh", "10", "s",
                       "wall time between rewrites while the run goes (a running page also asks the browser "
                       "to reload this often); 0: rewrite at every frame")
                      .at_least(0));
  specs.push_back(integer("max_points", "2000",
                          "points kept per time series; beyond it neighbouring pairs are merged (odd: rounded down)")
                      .range(4, 1000000));
  specs.push_back(text("prefix", "", "prepended to the file name: <prefix>report.html"));
}

ReportWriter::ReportWriter(const ParamSet& params, const PluginContext& ctx)
    : max_particles_drawn_(static_cast<std::size_t>(params.integer("max_particles_drawn"))),
      refresh_(params.real("refresh")),
      ctx_(ctx),
      history_(even_capacity(params)),
      started_(Clock::now()) {
  const std::string folder = output_folder(ctx, "report");
  path_ = in_folder(folder, prefix_of(params) + "report.html");
  run_name_ = folder_name(folder);
  title_ = params.has("title") && !params.text("title").empty() ? params.text("title") : run_name_;
}

bool ReportWriter::record(const Frame& frame) {
  if (last_step_ && *last_step_ == frame.step) return false;
  const Figures plotted = plotted_only(frame.monitors);
  history_.add(frame.time, frame.monitors ? &plotted : nullptr);
  last_step_ = frame.step;
  return true;
}

void ReportWriter::write(const Frame& frame) {
  if (!record(frame)) return;
  const double since = std::chrono::duration<double>(Clock::now() - last_render_).count();
  if (rewrites_ == 0 || since >= refresh_) render(frame, "running", false);
}

void ReportWriter::finish(const Frame& last, const std::string& status) {
  record(last);  // the final state, when the interval skipped it
  render(last, status, true);
}

// The bed's buoyant weight per floor area (ovoid/fluidization.hpp): the
// frictional pressure drop across a fully fluidized bed. 0 when unknown.
double ReportWriter::bed_weight_per_area(const Frame& frame) const {
  if (!frame.particles) return 0;
  const double area = (ctx_.domain_hi.x - ctx_.domain_lo.x) * (ctx_.domain_hi.y - ctx_.domain_lo.y);
  return buoyant_weight_per_area(*frame.particles, ctx_.gas_density, norm(ctx_.gravity), area);
}

void ReportWriter::render(const Frame& frame, const std::string& status, bool final) {
  ReportPage page;
  page.title = title_;
  page.run_name = run_name_;
  page.status = status;
  page.final = final;
  page.refresh = refresh_;
  page.wall_seconds = std::chrono::duration<double>(Clock::now() - started_).count();
  page.frame = &frame;
  page.history = &history_;
  page.side_view.max_particles = max_particles_drawn_;
  page.side_view.lo = ctx_.domain_lo;
  page.side_view.hi = ctx_.domain_hi;
  page.bed_weight_per_area = bed_weight_per_area(frame);
  replace_file_atomically(path_, report_html(page));
  last_render_ = Clock::now();
  ++rewrites_;
}

void ReportWriter::save_state(std::ostream& out) const {
  state::put_layout(out, state_layout);
  state::put(out, last_step_);
  history_.save(out);
}

void ReportWriter::load_state(std::istream& in) {
  state::expect_layout(in, state_layout, "report");
  state::get(in, last_step_);
  history_.load(in);
}

void ReportWriter::report(Figures& figures) const {
  figures.set("rewrites", static_cast<double>(rewrites_), "-");
  figures.set("frames", static_cast<double>(history_.frames()), "-");
  figures.set("points_per_series", static_cast<double>(history_.times().size()), "-");
  figures.set("frames_per_point", static_cast<double>(history_.stride()), "-");
}

}  // namespace ovoid::output
