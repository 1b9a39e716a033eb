// Unit tests of the orientation writer: bins of known axes on the three
// planes (fold of a and -a, vanishing projections), the orientation tensor
// for aligned and isotropic sets, accumulation over frames (and over a
// restart), the CSV and SVG.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include <boost/property_tree/ptree.hpp>
#include <boost/property_tree/xml_parser.hpp>

#include "orientation_writer.hpp"
#include "output_common/testing.hpp"
#include "ovoid_testing.hpp"

using ovoid::Frame;
using ovoid::Quat;
using ovoid::Vec3;
using ovoid::output::OrientationStats;
using ovoid::output::OrientationWriter;
using ovoid::output::Plane;
using ovoid::output::testing::context_in;
using ovoid::output::testing::make_writer;

namespace {

constexpr double pi = 3.14159265358979323846;
const Vec3 x_axis{1, 0, 0}, y_axis{0, 1, 0}, z_axis{0, 0, 1};

ovoid::ParticleStore store_of(const std::vector<Quat>& orientations) {
  ovoid::ParticleStore p;
  ovoid::ParticleType rod;
  rod.a = 3e-3; rod.b = rod.c = 1e-3;
  p.types = {rod};
  for (const Quat& q : orientations) p.add(0, {}, q);
  return p;
}

Frame frame_of(const ovoid::ParticleStore& p, std::uint64_t step) {
  Frame f;
  f.particles = &p;
  f.step = step;
  f.time = 1e-3 * static_cast<double>(step);
  return f;
}

// The rotation taking +X to the unit vector with longitude phi (deg) in the
// X-O-Y plane and elevation theta (deg) above it.
Quat axis_a_towards(double phi_deg, double theta_deg) {
  return ovoid::axis_angle(z_axis, phi_deg * pi / 180) * ovoid::axis_angle(y_axis, -theta_deg * pi / 180);
}

std::uint64_t total(const std::vector<std::uint64_t>& counts) {
  std::uint64_t n = 0;
  for (auto c : counts) n += c;
  return n;
}

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(ovoid::testing::read_file(path));
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> fields;
    std::istringstream l(line);
    for (std::string f; std::getline(l, f, ',');) fields.push_back(f);
    rows.push_back(fields);
  }
  return rows;
}

}  // namespace

// All along +X: the 0 deg bin of X-O-Y and X-O-Z; normal to Y-O-Z (counted
// apart, no bin); S = 1 with eigenvalues (1, -1/2, -1/2); <|a_x|> = 1.
TEST(OutputOrientation, AlignedWithXFillsTheZeroBinAndGivesSOne) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-orient");
  const auto p = store_of(std::vector<Quat>(10, Quat{}));
  auto w = make_writer<OrientationWriter>({}, context_in(dir));
  w->write(frame_of(p, 0));
  const OrientationStats& s = w->stats();
  ASSERT_EQ(s.bins(), 60u);
  EXPECT_EQ(s.counts(Plane::xoy)[0], 10u);
  EXPECT_EQ(s.counts(Plane::xoz)[0], 10u);
  EXPECT_EQ(total(s.counts(Plane::xoy)), 10u);
  EXPECT_EQ(total(s.counts(Plane::yoz)), 0u);
  EXPECT_EQ(s.normal_to(Plane::yoz), 10u);
  ovoid::Figures r;
  w->report(r);
  EXPECT_NEAR(r.find("order_parameter")->value, 1.0, 1e-14);
  EXPECT_NEAR(r.find("q_eigenvalue_2")->value, -0.5, 1e-14);
  EXPECT_NEAR(r.find("q_eigenvalue_3")->value, -0.5, 1e-14);
  EXPECT_NEAR(r.find("mean_abs_ax")->value, 1.0, 1e-15);
  EXPECT_NEAR(r.find("mean_abs_ay")->value, 0.0, 1e-15);
  EXPECT_EQ(r.find("normal_to_yoz")->value, 10);
}

// a and -a are one orientation: -X folds onto 0 deg, -58.5 deg onto 121.5 deg.
// Longitudes: X-O-Y from +X towards +Y, Y-O-Z from +Y towards +Z. Axes on a
// bin edge (+Z at 90 deg, computed with round-off) count in the bin above.
TEST(OutputOrientation, KnownAxesLandInTheirBins) {
  OrientationStats s(3);
  s.add({-1, 0, 0});                                         // X-O-Y 0, X-O-Z 0
  s.add(ovoid::rotate(axis_a_towards(46.5, 0), x_axis));     // X-O-Y bin 15
  s.add(ovoid::rotate(axis_a_towards(-58.5, 0), x_axis));    // X-O-Y 121.5 -> bin 40
  s.add(ovoid::rotate(axis_a_towards(0, 90), x_axis));       // +Z: normal to X-O-Y, 90 deg in both others
  s.add(ovoid::rotate(axis_a_towards(90, 10.5), x_axis));    // Y-O-Z 10.5 deg -> bin 3; X-O-Z 90 -> bin 30
  EXPECT_EQ(s.counts(Plane::xoy)[0], 1u);
  EXPECT_EQ(s.counts(Plane::xoy)[15], 1u);
  EXPECT_EQ(s.counts(Plane::xoy)[40], 1u);
  EXPECT_EQ(s.counts(Plane::xoy)[30], 1u) << "the last axis points along +Y in X-O-Y";
  EXPECT_EQ(s.normal_to(Plane::xoy), 1u);
  EXPECT_EQ(s.counts(Plane::xoz)[30], 2u) << "+Z and the (90, 10.5) axis project on +Z";
  EXPECT_EQ(s.counts(Plane::yoz)[30], 1u);
  EXPECT_EQ(s.counts(Plane::yoz)[3], 1u);
  EXPECT_EQ(s.counts(Plane::yoz)[0], 2u) << "46.5 deg projects on +Y, -58.5 deg on -Y: both 0 deg";
  EXPECT_EQ(s.normal_to(Plane::yoz), 1u) << "-X is normal to Y-O-Z";
  for (Plane p : ovoid::output::all_planes) EXPECT_EQ(total(s.counts(p)) + s.normal_to(p), 5u);
}

// Uniformly random orientations: S and every eigenvalue of Q vanish to
// within 3/sqrt(N), <|a_i|> = 1/2 within 3 sd, and the X-O-Y longitude is
// uniform (each bin within 5 sd of N/bins).
TEST(OutputOrientation, IsotropicSetHasOrderParameterNearZero) {
  const std::size_t n = 20000;
  std::mt19937_64 rng(2024);
  std::normal_distribution<double> g;
  std::vector<Quat> qs;
  for (std::size_t i = 0; i < n; ++i) qs.push_back(ovoid::normalized(Quat{g(rng), g(rng), g(rng), g(rng)}));
  const auto p = store_of(qs);
  const std::string dir = ovoid::testing::temp_dir("ovoid-orient");
  auto w = make_writer<OrientationWriter>({}, context_in(dir));
  w->write(frame_of(p, 0));
  const double tol = 3 / std::sqrt(static_cast<double>(n));
  const auto ev = w->stats().q_eigenvalues();
  EXPECT_LT(ev[0], tol);
  EXPECT_GT(ev[0], 0);  // the largest eigenvalue of a traceless tensor
  for (double e : ev) EXPECT_LT(std::fabs(e), tol);
  const Vec3 m = w->stats().mean_abs_axis();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(m[k], 0.5, 3 * 0.2887 / std::sqrt(double(n)));
  const double mean = double(n) / 60, sd = std::sqrt(mean);
  for (auto c : w->stats().counts(Plane::xoy)) EXPECT_NEAR(double(c), mean, 5 * sd);
}

// accumulate = false keeps only the latest frame; true sums every frame.
TEST(OutputOrientation, AccumulateSumsFramesOtherwiseLatestOnly) {
  const auto along_x = store_of(std::vector<Quat>(4, Quat{}));
  const auto along_y = store_of(std::vector<Quat>(6, axis_a_towards(90, 0)));
  for (const char* acc : {"false", "true"}) {
    const std::string dir = ovoid::testing::temp_dir("ovoid-orient");
    auto w = make_writer<OrientationWriter>({{"accumulate", acc}}, context_in(dir));
    w->write(frame_of(along_x, 10));
    w->write(frame_of(along_y, 20));
    w->finish(frame_of(along_y, 20), "ok");
    const bool summed = std::string(acc) == "true";
    EXPECT_EQ(w->stats().counts(Plane::xoy)[0], summed ? 4u : 0u) << acc;
    EXPECT_EQ(w->stats().counts(Plane::xoy)[30], 6u) << acc;
    ovoid::Figures r;
    w->report(r);
    EXPECT_EQ(r.find("frames")->value, summed ? 2 : 1);
    EXPECT_EQ(r.find("samples")->value, summed ? 10 : 6);
  }
}

// An accumulating count goes on over a restart: the counts saved after two
// frames and loaded into a new writer, then a third frame, give the files one
// writer given all three writes (the reference). Other bins are refused.
TEST(OutputOrientation, AccumulatedCountsContinueOverARestart) {
  const auto along_x = store_of(std::vector<Quat>(4, Quat{}));
  const auto along_y = store_of(std::vector<Quat>(6, axis_a_towards(90, 0)));
  const std::string ref = ovoid::testing::temp_dir("ovoid-orient"), dir = ovoid::testing::temp_dir("ovoid-orient");
  auto straight = make_writer<OrientationWriter>({{"accumulate", "true"}}, context_in(ref));
  auto first = make_writer<OrientationWriter>({{"accumulate", "true"}}, context_in(dir));
  for (auto* w : {straight.get(), first.get()}) {
    w->write(frame_of(along_x, 10));
    w->write(frame_of(along_y, 20));
  }
  std::stringstream state;
  first->save_state(state);
  auto resumed = make_writer<OrientationWriter>({{"accumulate", "true"}}, context_in(dir));
  resumed->load_state(state);
  for (auto* w : {straight.get(), resumed.get()}) w->finish(frame_of(along_x, 30), "completed");
  EXPECT_EQ(resumed->stats().counts(Plane::xoy)[0], 8u);
  EXPECT_EQ(ovoid::testing::read_file(dir + "/orientation.csv"), ovoid::testing::read_file(ref + "/orientation.csv"));
  EXPECT_EQ(ovoid::testing::read_file(dir + "/orientation.svg"), ovoid::testing::read_file(ref + "/orientation.svg"));
  state.seekg(0);
  auto coarse = make_writer<OrientationWriter>({{"accumulate", "true"}, {"bin_degrees", "10"}}, context_in(dir));
  EXPECT_THROW(coarse->load_state(state), std::runtime_error);
}

// The CSV has one row per bin (bin start in deg) and the three plane columns;
// the SVG is well-formed with three roses, each bar drawn at alpha and
// alpha + 180 deg. Both exist after the first frame already.
TEST(OutputOrientation, WritesCsvAndSvgAfterEveryFrame) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-orient");
  const auto p = store_of({Quat{}, Quat{}, axis_a_towards(46.5, 0)});
  auto w = make_writer<OrientationWriter>({{"bin_degrees", "1.5"}, {"prefix", "c5_"}}, context_in(dir));
  w->write(frame_of(p, 0));
  const auto rows = read_csv(dir + "/c5_orientation.csv");
  ASSERT_EQ(rows.size(), 121u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"bin_start_deg", "xoy", "xoz", "yoz"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"0", "2", "3", "1"})) << "46.5 deg is 0 deg in X-O-Z, Y-O-Z";
  EXPECT_EQ(rows[32], (std::vector<std::string>{"46.5", "1", "0", "0"}));
  EXPECT_EQ(rows[120][0], "178.5");

  std::istringstream svg(ovoid::testing::read_file(dir + "/c5_orientation.svg"));
  boost::property_tree::ptree doc;
  boost::property_tree::read_xml(svg, doc);
  int roses = 0, bars = 0;
  for (const auto& [tag, g] : doc.get_child("svg")) {
    if (tag != "g") continue;
    ++roses;
    for (const auto& [t, e] : g) bars += t == "path";
  }
  EXPECT_EQ(roses, 3);
  EXPECT_EQ(bars, 2 * (2 + 1 + 1)) << "non-empty bins: X-O-Y 2, X-O-Z 1, Y-O-Z 1, each drawn twice";
}

TEST(OutputOrientation, FinishWritesFilesWithoutAnyEarlierFrame) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-orient");
  const auto p = store_of({axis_a_towards(0, 90)});
  auto w = make_writer<OrientationWriter>({}, context_in(dir));
  w->finish(frame_of(p, 99), "failed");
  const auto rows = read_csv(dir + "/orientation.csv");
  ASSERT_EQ(rows.size(), 61u);
  EXPECT_EQ(rows[31], (std::vector<std::string>{"90", "0", "1", "1"}));
}

TEST(OutputOrientation, RefusesBinsThatDoNotDivide180) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-orient");
  EXPECT_THROW(make_writer<OrientationWriter>({{"bin_degrees", "7"}}, context_in(dir)), std::invalid_argument);
  EXPECT_NO_THROW(make_writer<OrientationWriter>({{"bin_degrees", "2.5"}}, context_in(dir)));
}

TEST(OutputOrientation, LoadsByName) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-orient");
  auto w = ovoid::testing::make_plugin<ovoid::Writer>("output", "orientation", {}, context_in(dir));
  ASSERT_NE(w, nullptr);
  const auto p = store_of({Quat{}});
  w->finish(frame_of(p, 1), "ok");
  EXPECT_EQ(read_csv(dir + "/orientation.csv")[1], (std::vector<std::string>{"0", "1", "1", "0"}));
}
