// Unit tests of the report writer: a well-formed, self-contained page with
// one plot point per frame, the side view's projected ellipses for known
// orientations, the bounded history over 100,000 frames, rewrites, a failed
// run, loading by name.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "monitor_history.hpp"
#include "output_common/testing.hpp"
#include "ovoid/svg.hpp"
#include "ovoid_testing.hpp"
#include "report_test_support.hpp"
#include "report_writer.hpp"
#include "side_view.hpp"

using namespace ovoid::output::testing;
using ovoid::Figures;
using ovoid::Quat;
using ovoid::Vec3;
using ovoid::output::MonitorHistory;
using ovoid::output::ReportWriter;

namespace {
constexpr double pi = 3.14159265358979323846;

ovoid::ParticleStore rods(const std::vector<Quat>& orientations) {
  ovoid::ParticleStore p;
  p.types = {ovoid::ParticleType::make("prolate", 3e-3, 1e-3, 1e-3, 1000),
             ovoid::ParticleType::make("oblate", 1e-3, 3e-3, 3e-3, 1000)};
  for (std::size_t i = 0; i < orientations.size(); ++i)
    p.add(0, {0.01 + 0.002 * double(i), 0.005, 0.02 + 0.001 * double(i)}, orientations[i], {0.1 * double(i), 0, 0});
  return p;
}

ovoid::PluginContext box_context(const std::string& dir) {
  ovoid::PluginContext ctx = context_in(dir);
  ctx.domain_lo = {0, 0, 0};
  ctx.domain_hi = {0.04, 0.01, 0.08};
  ctx.gravity = {0, 0, -9.81};
  ctx.gas_density = 1.2;
  return ctx;
}
}  // namespace

// 37 frames with a bed's monitors: every plot has 37 points, the pressure
// drop against velocity plot 37 markers too; every <svg> is closed; the page
// fetches nothing; the tables hold status, step and each monitor with unit.
TEST(OutputReport, PageIsWellFormedSelfContainedWithOnePointPerFrame) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-report");
  const auto p = rods({Quat{}, Quat{}, Quat{}});
  auto w = make_writer<ReportWriter>({{"refresh", "0"}}, box_context(dir));
  const std::size_t frames = 37;
  Figures m;
  for (std::size_t k = 0; k < frames; ++k) {
    m = bed_monitors(k, frames);
    w->write(frame_at(100 * k, 1e-3 * double(k), &p, &m));
  }
  EXPECT_EQ(w->rewrites(), frames) << "refresh = 0 rewrites at every frame";
  const std::string running = ovoid::testing::read_file(dir + "/report.html");
  EXPECT_NE(running.find("status status-running"), std::string::npos);
  EXPECT_EQ(running.find("http-equiv"), std::string::npos) << "refresh = 0: the browser is not asked to reload";
  w->finish(frame_at(100 * (frames - 1), 1e-3 * double(frames - 1), &p, &m), "completed");

  const std::string html = ovoid::testing::read_file(dir + "/report.html");
  EXPECT_EQ(html.find("http-equiv"), std::string::npos) << "the final page stays";
  EXPECT_EQ(count_of(html, "<svg"), count_of(html, "</svg>"));
  for (const char* external : {"<script", "<link", "src=", "href=", "@import", "<img"})
    EXPECT_EQ(html.find(external), std::string::npos) << external;
  EXPECT_EQ(count_of(html, "http"), count_of(html, "xmlns=\"http://www.w3.org/2000/svg\""))
      << "no address but the SVG namespace";
  const ptree doc = parse_page(html);
  const ptree& body = doc.get_child("html.body");

  for (const char* id : {"plot-kinetic_energy", "plot-coordination_number", "plot-bed_height", "plot-porosity",
                         "plot-pressure_drop", "plot-superficial_velocity"}) {
    const ptree* plot = find_id(body, id);
    ASSERT_NE(plot, nullptr) << id;
    EXPECT_EQ(polyline_points(*plot), frames) << id;
  }
  EXPECT_EQ(polyline_points(*find_id(body, "plot-contacts")), 2 * frames) << "pair and wall contacts";
  // dP/W against U: one marker per velocity bin of the rising branch (frames
  // 1..36; frame 0 is no branch), bins of U_max / 20; the fit is a line.
  const ptree* dpw = find_id(body, "plot-pressure_drop_per_weight_vs_velocity");
  ASSERT_NE(dpw, nullptr);
  std::set<long> bins;
  const double u_max = 1.5 * double(frames - 1) / double(frames);
  for (std::size_t k = 1; k < frames; ++k) bins.insert(long(std::floor(1.5 * double(k) / double(frames) / (u_max / 20))));
  std::size_t points = 0;
  for (const ptree* c : find_tag(*dpw, "circle")) points += attr(*c, "class") == "point";
  EXPECT_EQ(points, bins.size());
  EXPECT_NE(find_id(body, "plot-bed_expansion_vs_velocity"), nullptr);
  EXPECT_EQ(find_id(body, "plot-rms_speed"), nullptr) << "no rms_speed monitor, no plot";
  EXPECT_NE(html.find("superficial velocity U [m/s]"), std::string::npos) << "x axis of the dP/W-U plot";
  EXPECT_NE(html.find("pressure drop [Pa]"), std::string::npos);
  EXPECT_NE(html.find("time [s]"), std::string::npos);
  // bed weight: 3 particles of 1000 kg/m^3 on a 0.04 x 0.01 m floor
  const double v = 4.0 / 3.0 * pi * 3e-9;
  const double weight = 3 * (1000 - 1.2) * v * 9.81 / (0.04 * 0.01);
  EXPECT_NE(html.find("buoyant bed weight / area W = " + ovoid::short_number(weight, 4) + " Pa"),
            std::string::npos);
  // Every plot is a <figure> with a caption.
  EXPECT_EQ(count_of(html, "<figure"), count_of(html, "class=\"plot\"") + 2) << "plots, side view, roses";
  EXPECT_EQ(count_of(html, "<figcaption>"), count_of(html, "<figure"));
  // The fluidization table: U rose only, so no falling branch; the rising
  // branch's U_mf is where 1500 U / 1.5 / 900 meets 1: U = 0.9 m/s.
  const ptree* table = find_id(body, "fluidization");
  ASSERT_NE(table, nullptr);
  EXPECT_NE(html.find("no falling branch"), std::string::npos);
  std::map<std::string, std::string> fl;
  for (const ptree* tr : find_tag(*table, "tr")) fl[tr->get<std::string>("th")] = tr->get<std::string>("td");
  EXPECT_EQ(fl["U_mf, rising branch [m/s]"], "0.9");
  EXPECT_EQ(fl["bed weight per floor area W (buoyancy subtracted) [Pa]"], ovoid::short_number(weight, 5))
      << "the writer's own W of the frame's particles";

  EXPECT_EQ(attr(*find_tag(body, "span").front(), "class"), "status status-ok");
  EXPECT_EQ(find_tag(body, "span").front()->data(), "completed");
  const std::string name = dir.substr(dir.find_last_of('/') + 1);
  EXPECT_EQ(doc.get<std::string>("html.body.h1"), name) << "title: the output folder's name";
  std::map<std::string, std::string> monitor_units;
  for (const ptree* tr : find_tag(*find_id(body, "monitors"), "tr")) {
    std::vector<std::string> cells;
    for (const auto& [t, td] : *tr) if (t == "td") cells.push_back(td.data());
    if (cells.size() == 3) monitor_units[cells[0]] = cells[2];
  }
  EXPECT_EQ(monitor_units.size(), m.all().size());
  EXPECT_EQ(monitor_units["pressure_drop"], "Pa");
  EXPECT_EQ(monitor_units["kinetic_energy"], "J");
  EXPECT_NE(html.find("<td class=\"num\">3600</td>"), std::string::npos) << "the step in the summary";
  EXPECT_EQ(find_tag(*find_id(body, "orientation"), "g").size(), 3u) << "three roses";
}

// The projection of R diag(a^2, b^2, c^2) R^T on x-z for known orientations.
TEST(OutputReport, SideViewEllipsesAreTheProjectedShapes) {
  const Vec3 y{0, 1, 0}, z{0, 0, 1};
  // prolate a = 3 mm along x; a along z; a along y; a tilted 30 deg from x towards z; oblate (thin along x)
  auto p = rods({Quat{}, ovoid::axis_angle(y, pi / 2), ovoid::axis_angle(z, pi / 2),
                 ovoid::axis_angle(y, -pi / 6), Quat{}});
  p.type[4] = 1;
  const std::string dir = ovoid::testing::temp_dir("ovoid-report");
  auto w = make_writer<ReportWriter>({}, box_context(dir));
  w->finish(frame_at(5, 0.01, &p, nullptr), "completed");
  const ptree doc = parse_page(ovoid::testing::read_file(dir + "/report.html"));
  const ptree* layer = find_id(doc.get_child("html.body"), "side-view-particles");
  ASSERT_NE(layer, nullptr);
  // highest particle top: z = 24 mm + 3 mm; the view ends 10% of that above it
  EXPECT_EQ(attr(*layer, "viewBox"), "0.0000 -29.7000 40.0000 29.7000") << "1 mm per unit, y = -z";
  const auto ellipses = find_tag(*layer, "ellipse");
  ASSERT_EQ(ellipses.size(), 5u);
  struct Expected { double rx, ry; std::string rotate; };
  const Expected expected[] = {{3, 1, ""}, {1, 3, ""}, {1, 1, ""}, {3, 1, "rotate(-30 "}, {1, 3, ""}};
  // drawn far (large y) first: all share y, so in index order
  for (std::size_t i = 0; i < 5; ++i) {
    const ptree& e = *ellipses[i];
    EXPECT_NEAR(std::stod(attr(e, "rx")), expected[i].rx, 1e-5) << i;
    EXPECT_NEAR(std::stod(attr(e, "ry")), expected[i].ry, 1e-5) << i;
    EXPECT_EQ(attr(e, "transform").substr(0, expected[i].rotate.size()), expected[i].rotate) << i;
    EXPECT_NEAR(std::stod(attr(e, "cx")), 10 + 2 * double(i), 1e-4) << i;
    EXPECT_NEAR(std::stod(attr(e, "cy")), -(20 + double(i)), 1e-4) << i;
  }
  EXPECT_EQ(attr(*ellipses[0], "fill"), "#440154") << "at rest: the low end of the colour scale";
  EXPECT_NE(find_id(doc.get_child("html.body"), "colour-bar"), nullptr);
}

// Against the ellipsoid itself: for random orientations the ellipse's extent
// along any x-z direction u equals the largest u . s over surface points s.
TEST(OutputReport, ProjectionMatchesTheEllipsoidsSilhouette) {
  const auto t = ovoid::ParticleType::make("t", 2.0, 1.0, 0.5, 1000);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  for (int trial = 0; trial < 5; ++trial) {
    const Quat q = ovoid::normalized(Quat{g(rng), g(rng), g(rng), g(rng)});
    const auto e = ovoid::output::project_on_xz(t, q);
    EXPECT_LE(std::fabs(e.angle_deg), 45.0);
    const double th = e.angle_deg * pi / 180;
    for (int k = 0; k < 12; ++k) {
      const double phi = k * pi / 12;
      const double ux = std::cos(phi), uz = std::sin(phi);
      const double along = ux * std::cos(th) + uz * std::sin(th), across = -ux * std::sin(th) + uz * std::cos(th);
      const double ellipse = std::sqrt(e.rx * e.rx * along * along + e.rz * e.rz * across * across);
      double surface = 0;
      for (int i = 0; i <= 400; ++i)
        for (int j = 0; j < 800; ++j) {
          const double v = pi * i / 400, w = 2 * pi * j / 800;
          const Vec3 s = ovoid::rotate(q, {2.0 * std::sin(v) * std::cos(w), std::sin(v) * std::sin(w), 0.5 * std::cos(v)});
          surface = std::max(surface, ux * s.x + uz * s.z);
        }
      EXPECT_NEAR(ellipse, surface, 2e-4 * ellipse) << "trial " << trial << " direction " << k;
    }
  }
}

TEST(OutputReport, MaxParticlesDrawnCapsTheSideView) {
  const auto p = rods(std::vector<Quat>(50, Quat{}));
  for (const auto& [cap, drawn] : std::vector<std::pair<std::string, std::size_t>>{{"10", 10}, {"50", 50}, {"80", 50}}) {
    const std::string dir = ovoid::testing::temp_dir("ovoid-report");
    auto w = make_writer<ReportWriter>({{"max_particles_drawn", cap}}, box_context(dir));
    w->finish(frame_at(1, 0, &p, nullptr), "completed");
    const std::string html = ovoid::testing::read_file(dir + "/report.html");
    EXPECT_EQ(count_of(html, "<ellipse"), drawn) << cap;
    EXPECT_NE(html.find(std::to_string(drawn) + " of 50 particles"), std::string::npos) << cap;
  }
  const std::string dir = ovoid::testing::temp_dir("ovoid-report");
  auto w = make_writer<ReportWriter>({{"max_particles_drawn", "0"}}, box_context(dir));
  w->finish(frame_at(1, 0, &p, nullptr), "completed");
  EXPECT_EQ(count_of(ovoid::testing::read_file(dir + "/report.html"), "<ellipse"), 0u);
}

// 100,000 frames: at most 2,000 points per series, each the mean of `stride`
// consecutive frames (exact for a linear signal), and one rewrite (refresh).
TEST(OutputReport, HistoryStaysBoundedOver100000Frames) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-report");
  auto w = make_writer<ReportWriter>({{"refresh", "1e9"}}, box_context(dir));
  const std::size_t frames = 100000;
  Figures m;
  for (std::size_t k = 0; k < frames; ++k) {
    m.set("kinetic_energy", double(k), "J");
    w->write(frame_at(k, 1e-3 * double(k), nullptr, &m));
    ASSERT_LT(w->history().stored_rows(), 2000u) << "frame " << k << ": plus the filling row, at most 2000";
  }
  const MonitorHistory& h = w->history();
  EXPECT_EQ(h.frames(), frames);
  EXPECT_EQ(h.stride(), 64u);
  EXPECT_GE(h.stored_rows(), 1000u);
  const auto ke = h.column("kinetic_energy");
  const auto t = h.times();
  ASSERT_EQ(ke.size(), t.size());
  for (std::size_t i = 0; i < h.stored_rows(); ++i) {
    const double mean = double(i * h.stride()) + 0.5 * double(h.stride() - 1);
    ASSERT_NEAR(ke[i], mean, 1e-9 * mean + 1e-12) << i;
    ASSERT_NEAR(t[i], 1e-3 * mean, 1e-12 * mean + 1e-15) << i;
  }
  EXPECT_DOUBLE_EQ(ke.back(), 0.5 * (double(h.stored_rows() * h.stride()) + double(frames - 1)))
      << "the frames waiting for a full row are the last point";
  EXPECT_EQ(w->rewrites(), 1u);
  w->finish(frame_at(frames - 1, 1e-3 * double(frames - 1), nullptr, &m), "completed");
  EXPECT_EQ(w->rewrites(), 2u);
  const ptree doc = parse_page(ovoid::testing::read_file(dir + "/report.html"));
  EXPECT_EQ(polyline_points(*find_id(doc.get_child("html.body"), "plot-kinetic_energy")), t.size());
}

// A monitor that appears late has gaps before; merging skips the gaps.
TEST(OutputReport, HistoryFillsLateMonitorsWithGaps) {
  MonitorHistory h(4);
  Figures a, b;
  a.set("ke", 1, "J");
  b.set("ke", 3, "J");
  b.set("dp", 10, "Pa");
  h.add(0, &a);
  h.add(1, &b);
  h.add(2, &a);
  const auto dp = h.column("dp");
  ASSERT_EQ(dp.size(), 3u);
  EXPECT_TRUE(std::isnan(dp[0]) && std::isnan(dp[2]));
  EXPECT_EQ(dp[1], 10);
  h.add(3, &b);  // 4 rows: merged to 2 of 2 frames each
  EXPECT_EQ(h.stride(), 2u);
  EXPECT_EQ(h.column("dp"), (std::vector<double>{10, 10})) << "a gap does not count in a merged pair";
  EXPECT_EQ(h.column("ke"), (std::vector<double>{2, 2}));
  EXPECT_EQ(h.times(), (std::vector<double>{0.5, 2.5}));
  EXPECT_EQ(h.unit("dp"), "Pa");
  EXPECT_THROW(MonitorHistory(5), std::invalid_argument);
}

TEST(OutputReport, FailedRunShowsTheMessageAndDefaultRefreshThrottles) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-report");
  auto w = make_writer<ReportWriter>({{"title", "Case <5> & co"}, {"prefix", "c5_"}}, box_context(dir));
  const auto p = rods({Quat{}});
  Figures m = bed_monitors(0, 1);
  for (std::uint64_t k = 0; k < 5; ++k) w->write(frame_at(k, 0.001 * double(k), &p, &m));
  EXPECT_EQ(w->rewrites(), 1u) << "default refresh: 10 s of wall time between rewrites";
  EXPECT_NE(ovoid::testing::read_file(dir + "/c5_report.html").find("<meta http-equiv=\"refresh\" content=\"10\"/>"),
            std::string::npos) << "a running page reloads itself";
  w->finish(frame_at(7, 0.007, &p, &m), "non-finite velocity of particle 3 at step 7 <phase contact>");
  const std::string html = ovoid::testing::read_file(dir + "/c5_report.html");
  const ptree doc = parse_page(html);
  EXPECT_EQ(doc.get<std::string>("html.body.h1"), "Case <5> & co");
  EXPECT_EQ(attr(*find_tag(doc.get_child("html.body"), "span").front(), "class"), "status status-failed");
  EXPECT_NE(html.find("non-finite velocity of particle 3 at step 7 &lt;phase contact&gt;"), std::string::npos);
  EXPECT_EQ(w->history().frames(), 6u) << "finish adds the final step 7";
  Figures r;
  w->report(r);
  EXPECT_EQ(r.find("rewrites")->value, 2);
  EXPECT_EQ(r.find("frames")->value, 6);
}

TEST(OutputReport, FrameWithoutParticlesOrMonitorsStillGivesAPage) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-report");
  auto w = make_writer<ReportWriter>({}, context_in(dir));
  w->finish(frame_at(0, 0, nullptr, nullptr), "completed");
  const ptree doc = parse_page(ovoid::testing::read_file(dir + "/report.html"));
  EXPECT_EQ(find_tag(doc.get_child("html.body"), "polyline").size(), 0u);
  EXPECT_EQ(find_id(doc.get_child("html.body"), "side-view"), nullptr);
}

TEST(OutputReport, InterruptedRunIsShownStoppedNotFailed) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-report");
  auto w = make_writer<ReportWriter>({}, context_in(dir));
  Figures m = bed_monitors(0, 1);
  w->finish(frame_at(1, 0.5, nullptr, &m), "interrupted");
  const ptree doc = parse_page(ovoid::testing::read_file(dir + "/report.html"));
  const auto& span = *find_tag(doc.get_child("html.body"), "span").front();
  EXPECT_EQ(attr(span, "class"), "status status-stopped");
  EXPECT_EQ(span.get_value<std::string>(), "interrupted");
}

TEST(OutputReport, LoadsByNameAndRefusesAPathPrefix) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-report");
  auto w = ovoid::testing::make_plugin<ovoid::Writer>("output", "report", {{"max_points", "100"}}, context_in(dir));
  ASSERT_NE(w, nullptr);
  Figures m = bed_monitors(0, 1);
  w->finish(frame_at(1, 0.5, nullptr, &m), "settled");
  EXPECT_NE(ovoid::testing::read_file(dir + "/report.html").find("status status-ok"), std::string::npos);
  EXPECT_THROW(make_writer<ReportWriter>({{"prefix", "a/b"}}, context_in(dir)), std::invalid_argument);
}
