// Integration tests of the report writer: pages rendered by headless
// Chromium (skipped when /usr/bin/chromium is absent), and a real run of
// bin/ovoid with an [output.report] section. The screenshots are decoded and
// must show the plots and particles, not a blank page.
#include <gtest/gtest.h>

#include <png.h>
#include <sys/stat.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <random>
#include <unordered_set>

#include "output_common/testing.hpp"
#include "ovoid_testing.hpp"
#include "report_test_support.hpp"
#include "report_writer.hpp"

using namespace ovoid::output::testing;
using ovoid::Figures;
using ovoid::Quat;
using ovoid::output::ReportWriter;

namespace {
const std::string chromium = "/usr/bin/chromium";

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

struct Image {
  unsigned width = 0, height = 0;
  std::vector<unsigned char> rgb;  // 3 bytes a pixel
};
Image read_png(const std::string& path) {
  png_image image{};
  image.version = PNG_IMAGE_VERSION;
  Image out;
  if (!png_image_begin_read_from_file(&image, path.c_str())) return out;
  image.format = PNG_FORMAT_RGB;
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  if (!png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) return Image{};
  out.width = image.width;
  out.height = image.height;
  return out;
}

// Headless Chromium: a 1200 x 2000 screenshot of the page. It is kept as
// NAME.png in the working directory (ctest: the test's build folder) to be
// looked at; returns its path.
std::string screenshot(const std::string& html, const std::string& dir, const std::string& name) {
  const std::string profile = ovoid::testing::temp_dir("ovoid-chromium");
  const std::string shot = dir + "/shot.png";
  const std::string cmd = "timeout 90 '" + chromium +
                          "' --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
                          "--disable-background-networking --disable-component-update --disable-sync "
                          "--user-data-dir='" + profile + "' --screenshot='" + shot +
                          "' --window-size=1200,2000 'file://" + html + "' >'" + dir + "/chromium.log' 2>&1";
  const int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << cmd << "\n" << ovoid::testing::read_file(dir + "/chromium.log");
  const std::string kept = std::filesystem::absolute(name + ".png").string();
  if (!exists(shot)) return shot;
  std::filesystem::copy_file(shot, kept, std::filesystem::copy_options::overwrite_existing);
  std::cout << "screenshot: " << kept << std::endl;
  return kept;
}

std::size_t near_colour(const Image& im, int r, int g, int b, int tol) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < im.rgb.size(); i += 3)
    n += std::abs(im.rgb[i] - r) <= tol && std::abs(im.rgb[i + 1] - g) <= tol && std::abs(im.rgb[i + 2] - b) <= tol;
  return n;
}

// The screenshot is the window's size and shows a page: many colours, a fair
// share of non-white pixels, the plots' blue lines and the slow particles'
// dark purple.
void expect_rendered(const std::string& shot) {
  ASSERT_TRUE(exists(shot)) << shot;
  const Image im = read_png(shot);
  ASSERT_EQ(im.width, 1200u);
  ASSERT_EQ(im.height, 2000u);
  std::unordered_set<unsigned> colours;
  std::size_t non_white = 0;
  for (std::size_t i = 0; i + 2 < im.rgb.size(); i += 3) {
    colours.insert(unsigned(im.rgb[i]) << 16 | unsigned(im.rgb[i + 1]) << 8 | im.rgb[i + 2]);
    non_white += im.rgb[i] < 240 || im.rgb[i + 1] < 240 || im.rgb[i + 2] < 240;
  }
  const double pixels = double(im.width) * im.height;
  EXPECT_GT(colours.size(), 50u) << "not one colour";
  EXPECT_GT(non_white / pixels, 0.03) << "the page has content";
  EXPECT_GT(near_colour(im, 0x1f, 0x77, 0xb4, 40), 300u) << "plot lines (#1f77b4) are drawn";
  EXPECT_GT(near_colour(im, 0x44, 0x01, 0x54, 30), 300u) << "particles at rest (#440154) are drawn";
}

std::string particles_run_file(const std::string& dir) {
  return ovoid::testing::write_file(dir + "/bed.ini", R"([run]
dt = 3.696e-5
steps = 1200
seed = 3

[domain]
lo = 0, 0, 0
hi = 0.04, 0.011, 0.1
walls = x-, x+, y-, y+, z-, z+

[gas]
density = 1.2
viscosity = 1.8e-5

[type.plastic]
semi_axes = 0.000841, 0.00275, 0.00275
density = 950

[insert.bed]
type = plastic
count = 100
region_lo = 0, 0, 0
region_hi = 0.04, 0.011, 0.1

[contact]
model = hertz-mindlin

[fluid]
model = plug-flow
cells_z = 18
superficial_velocity = 0:0, 0.044:1.2

[drag]
model = holzer-sommerfeld

[output.report]
writer = report
interval = 20
refresh = 0
title = plastic bed under a rising inlet
)");
}
}  // namespace

// A page of a fluidized bed: 400 ellipsoids (half at rest), 300 frames.
TEST(OutputReportBrowser, ChromiumRendersPlotsAndParticles) {
  if (!exists(chromium)) GTEST_SKIP() << chromium << " is absent (Debian package chromium)";
  const std::string dir = ovoid::testing::temp_dir("ovoid-report-browser");
  ovoid::ParticleStore p;
  p.types = {ovoid::ParticleType::make("plastic", 0.000841e0, 0.00275, 0.00275, 950)};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> g;
  for (int i = 0; i < 400; ++i)
    p.add(0, {0.003 + 0.034 * u(rng), 0.005, 0.003 + 0.05 * u(rng)},
          ovoid::normalized(Quat{g(rng), g(rng), g(rng), g(rng)}), {i % 2 ? 0.4 * u(rng) : 0.0, 0, 0});
  ovoid::PluginContext ctx = context_in(dir);
  ctx.domain_lo = {0, 0, 0};
  ctx.domain_hi = {0.04, 0.01, 0.08};
  ctx.gravity = {0, 0, -9.81};
  auto w = make_writer<ReportWriter>({}, ctx);
  Figures m;
  for (std::size_t k = 0; k < 300; ++k) {
    m = bed_monitors(k, 300);
    w->write(frame_at(10 * k, 1e-4 * double(k), &p, &m));
  }
  w->finish(frame_at(2990, 0.0299, &p, &m), "completed");
  expect_rendered(screenshot(w->path(), dir, "report_synthetic_bed"));
}

// bin/ovoid runs a small bed with a rising inlet and the report section; the
// final page has the run's status, the pressure drop against superficial
// velocity plot with one point per frame, and renders.
TEST(OutputReportBrowser, RealRunWritesAFinalReport) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-report-run");
  const std::string out = dir + "/plastic-bed";
  const auto r = ovoid::testing::run_ovoid({"run", particles_run_file(dir), "--out", out, "--quiet", "--force"});
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const std::string html = ovoid::testing::read_file(out + "/report.html");
  const ptree doc = parse_page(html);
  const ptree& body = doc.get_child("html.body");
  EXPECT_EQ(doc.get<std::string>("html.body.h1"), "plastic bed under a rising inlet");
  EXPECT_EQ(find_tag(body, "span").front()->data(), "completed");
  const ptree* dp_u = find_id(body, "plot-pressure_drop_per_weight_vs_velocity");
  ASSERT_NE(dp_u, nullptr) << "the kernel's pressure_drop_per_weight monitor is collected";
  EXPECT_GE(find_tag(*dp_u, "circle").size(), 10u) << "binned means of the rising branch";
  EXPECT_NE(find_id(body, "fluidization"), nullptr);
  EXPECT_EQ(count_of(html, "<ellipse"), 100u);
  if (!exists(chromium)) GTEST_SKIP() << chromium << " is absent (Debian package chromium)";
  expect_rendered(screenshot(out + "/report.html", dir, "report_real_run"));
}
