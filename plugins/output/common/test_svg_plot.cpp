// Unit tests of the shared SVG plot helpers: tick values, polylines (one
// point per finite pair, gaps split the line), log axes, the empty plot, the
// colour map and the text helpers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include "output_common/svg_plot.hpp"
#include "output_common/svg_text.hpp"

namespace out = ovoid::output;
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
  for (const char* d : {"1e-06", "1e-05", "0.0001", "0.001", "0.01", "0.1"}) EXPECT_TRUE(has(t, d)) << d;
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
