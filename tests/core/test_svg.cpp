// Unit tests of the SVG helper (ovoid/svg.hpp): tick values, polylines (one
// point per finite pair, gaps split the line), log axes, log-log panels,
// markers, error bars and the legend, the empty plot, the colour map and the
// text helpers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include "ovoid/svg.hpp"

namespace out = ovoid;
using boost::property_tree::ptree;

namespace {
ptree parse(const std::string& svg) {
  std::istringstream in(svg);
  ptree doc;
  boost::property_tree::read_xml(in, doc);
  return doc;
}
// Point counts of the polylines of the plot, in document order.
std::vector<std::size_t> polyline_points(const ptree& svg_root) {
  std::vector<std::size_t> counts;
  for (const auto& [tag, child] : svg_root) {
    if (tag != "g") continue;
    for (const auto& [t, e] : child) {
      if (t != "polyline") continue;
      std::istringstream pts(e.get<std::string>("<xmlattr>.points"));
      std::size_t n = 0;
      for (std::string p; pts >> p;) ++n;
      counts.push_back(n);
    }
  }
  return counts;
}
std::vector<std::string> texts(const ptree& svg_root) {
  std::vector<std::string> all;
  for (const auto& [tag, child] : svg_root)
    if (tag == "text") all.push_back(child.data());
    else if (tag == "g")
      for (const auto& [t, e] : child)
        if (t == "text") all.push_back(e.data());
  return all;
}
bool has(const std::vector<std::string>& v, const std::string& s) {
  return std::find(v.begin(), v.end(), s) != v.end();
}
}  // namespace

TEST(OutputSvgPlot, NiceTicksAreOneTwoFiveSteps) {
  EXPECT_EQ(out::nice_ticks(0, 10, 5), (std::vector<double>{0, 2, 4, 6, 8, 10}));
  const auto unit = out::nice_ticks(0, 1, 6);
  ASSERT_EQ(unit.size(), 6u);
  for (std::size_t k = 0; k < unit.size(); ++k) EXPECT_NEAR(unit[k], 0.2 * k, 1e-15);
  const auto t = out::nice_ticks(-0.013, 0.031, 5);
  ASSERT_FALSE(t.empty());
  EXPECT_NEAR(t[1] - t[0], 0.01, 1e-15);
  EXPECT_GE(t.front(), -0.013);
  EXPECT_LE(t.back(), 0.031);
  EXPECT_TRUE(std::find(t.begin(), t.end(), 0.0) != t.end()) << "zero is a tick, not -1e-18";
  EXPECT_TRUE(out::nice_ticks(1, 1, 5).empty());
}

// Seven pairs, the fourth with a NaN: two polylines of three points each.
TEST(OutputSvgPlot, PolylineHasOnePointPerFinitePairAndGapsSplitIt) {
  out::LinePlot p;
  p.id = "ke";
  p.title = "Kinetic energy";
  p.x_label = "time [s]";
  p.y_label = "kinetic energy [J]";
  out::PlotSeries s{"kinetic_energy", "#1f77b4", {0, 1, 2, 3, 4, 5, 6}, {1, 2, 3, std::nan(""), 5, 6, 7}};
  p.series.push_back(s);
  const ptree doc = parse(out::svg_line_plot(p));
  const ptree& svg = doc.get_child("svg");
  EXPECT_EQ(svg.get<std::string>("<xmlattr>.id"), "ke");
  EXPECT_EQ(polyline_points(svg), (std::vector<std::size_t>{3, 3}));
  const auto t = texts(svg);
  EXPECT_TRUE(has(t, "Kinetic energy"));
  EXPECT_TRUE(has(t, "time [s]"));
  EXPECT_TRUE(has(t, "kinetic energy [J]"));
  EXPECT_TRUE(has(t, "0")) << "x ticks start at 0";
  EXPECT_TRUE(has(t, "6")) << "and end at the last time";
}

// Log axis: decade ticks, non-positive values left out; markers add circles.
TEST(OutputSvgPlot, LogAxisHasDecadesAndDropsNonPositiveValues) {
  out::LinePlot p;
  p.id = "log";
  p.log_y = true;
  p.series.push_back({"e", "#000", {0, 1, 2, 3}, {1e-6, 0, 1e-3, 2e-2}, true});
  const ptree doc = parse(out::svg_line_plot(p));
  const ptree& svg = doc.get_child("svg");
  EXPECT_EQ(polyline_points(svg), (std::vector<std::size_t>{1, 2}));
  const auto t = texts(svg);
  for (const char* d : {"1e-6", "1e-5", "1e-4", "1e-3", "0.01", "0.1"}) EXPECT_TRUE(has(t, d)) << d;
  std::size_t circles = 0;
  for (const auto& [tag, g] : svg)
    if (tag == "g")
      for (const auto& [t2, e] : g) circles += t2 == "circle";
  EXPECT_EQ(circles, 3u);
}

TEST(OutputSvgPlot, EmptyPlotSaysNoDataAndReferenceLinesWiden) {
  out::LinePlot p;
  p.id = "empty";
  p.series.push_back({"dp", "#000", {}, {}});
  std::string svg = out::svg_line_plot(p);
  EXPECT_NE(svg.find("no data"), std::string::npos);
  EXPECT_NO_THROW(parse(svg));
  p.series[0] = {"dp", "#000", {0, 1}, {10, 20}};
  p.references.push_back({100, "bed weight / area"});
  const ptree doc = parse(out::svg_line_plot(p));
  EXPECT_TRUE(has(texts(doc.get_child("svg")), "100")) << "the y axis reaches the reference";
}

TEST(OutputSvgPlot, ViridisEndsAndClamps) {
  EXPECT_EQ(out::viridis(0), "#440154");
  EXPECT_EQ(out::viridis(1), "#fde725");
  EXPECT_EQ(out::viridis(-3), "#440154");
  EXPECT_EQ(out::viridis(7), "#fde725");
  EXPECT_EQ(out::viridis(std::numeric_limits<double>::quiet_NaN()), "#440154");
  EXPECT_EQ(out::viridis(0.5), "#21918c");
}

TEST(OutputSvgText, EscapesAndFormats) {
  EXPECT_EQ(out::xml_escape("a<b & \"c\" 'd'>"), "a&lt;b &amp; &quot;c&quot; &#39;d&#39;&gt;");
  EXPECT_EQ(out::svg_fixed(12.3456), "12.35");
  EXPECT_EQ(out::svg_fixed(3, 1), "3.0");
  EXPECT_EQ(out::short_number(0.000123456, 3), "0.000123");
  EXPECT_EQ(out::short_number(1e-5, 3), "1e-05");
}

// Both axes logarithmic (the study's panels): a point at each end decade of
// the axes lands on the corners of the plot area; a non-positive one is left
// out. Plot area: x from 74 to 404 px (width 420 less the margins 74 and
// 16), y from 276 (height 320 less the bottom margin 44) up to 30.
TEST(OutputSvgPlot, LogLogPlacesPointsByDecade) {
  out::LinePlot p;
  p.id = "ll";
  p.log_x = p.log_y = true;
  p.width = 420;
  p.height = 320;
  p.x_label = "x <label>";
  p.series.push_back({"e", "#000", {1e-3, 1e-2, 0.0}, {1e-6, 1e-4, 1e-5}, true});
  const std::string svg = out::svg_panels({p});
  std::size_t points = 0;
  for (auto k = svg.find("class=\"point\""); k != std::string::npos; k = svg.find("class=\"point\"", k + 1)) ++points;
  EXPECT_EQ(points, 2u);
  EXPECT_NE(svg.find("cx=\"74.0\" cy=\"276.0\""), std::string::npos) << svg;
  EXPECT_NE(svg.find("cx=\"404.0\" cy=\"30.0\""), std::string::npos) << svg;
  EXPECT_NE(svg.find(">1e-3<"), std::string::npos);
  EXPECT_NE(svg.find(">1e-5<"), std::string::npos);
  EXPECT_NE(svg.find("x &lt;label&gt;"), std::string::npos);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u) << "a standalone document";
}

// Error bars span y - e to y + e; the legend (two series and a reference)
// lies below the x-axis label, outside the plot area, and shows each
// series' marker shape.
TEST(OutputSvgPlot, ErrorBarsAndLegendBelowTheAxes) {
  out::LinePlot p;
  p.id = "eb";
  p.width = 560;
  p.height = 300;
  p.x_label = "U [m/s]";
  out::PlotSeries up{"rising", "#1f77b4", {0, 1}, {0, 1}, true, out::Marker::circle, true, {0, 0.5}};
  out::PlotSeries down{"falling", "#d62728", {0, 1}, {0, 0.8}, true, out::Marker::triangle, false, {}};
  p.series = {up, down};
  p.references.push_back({0.5, "U_mf", true});
  const std::string svg = out::svg_line_plot(p);
  EXPECT_NO_THROW(parse(svg));
  EXPECT_EQ(svg.find("<polyline data-series=\"falling\""), std::string::npos) << "line = false";
  EXPECT_NE(svg.find("<polygon class=\"point\""), std::string::npos) << "triangles";
  // Three short legend entries fit one row: the plot area ends 16 px higher
  // than without a legend, at 300 - 44 - 16 = 240 px (210 px tall).
  EXPECT_NE(svg.find("height=\"210.0\" fill=\"none\""), std::string::npos) << svg;
  const auto legend_at = svg.find("<g class=\"legend\">");
  ASSERT_NE(legend_at, std::string::npos);
  EXPECT_NE(svg.find(">U_mf<", legend_at), std::string::npos);
  // The y axis reaches the top of the error bar, 1.5: its ticks go to 1.5.
  EXPECT_TRUE(has(texts(parse(svg).get_child("svg")), "1.5"));
}
