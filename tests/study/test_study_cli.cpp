// `ovoid study` as a user runs it, on the Hertz impact of hertz_impact_scene.hpp.
//
// Expected order: the kernel integrates with velocity Verlet (second order),
// the sweep's dt = end_time / n puts the last step exactly on the analytic
// time of maximum compression, and the overlap is flat there (d delta/dt = 0),
// so the sampled maximum carries only the integrator's O(dt^2) error: p = 2.
// Measured: relative errors 3.20e-4, 7.71e-5, 1.88e-5, 4.61e-6, 1.14e-6 for
// n = 40, 80, 160, 320, 640 steps; orders 2.05, 2.04, 2.03, 2.02.
#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include <nlohmann/json.hpp>

#include "hertz_impact_scene.hpp"
#include "ovoid_testing.hpp"

using namespace ovoid::testing;
using namespace study_test;

namespace {
using Table = std::vector<std::vector<std::string>>;

Table read_csv(const std::string& path) {
  Table t;
  std::istringstream in(read_file(path));
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    t.push_back(cells);
  }
  return t;
}

double num(const std::string& s) { return std::stod(s); }

// Well-formed XML (tags balanced and nested, no stray '<' or '&' in text);
// returns "" or what is wrong.
std::string xml_problem(const std::string& x) {
  std::vector<std::string> open;
  std::size_t i = 0;
  while (i < x.size()) {
    if (x[i] == '&') {
      const auto semi = x.find(';', i);
      if (semi == std::string::npos || semi - i > 8) return "bare & at " + std::to_string(i);
    }
    if (x[i] != '<') { ++i; continue; }
    const auto end = x.find('>', i);
    if (end == std::string::npos) return "unterminated tag at " + std::to_string(i);
    const std::string tag = x.substr(i + 1, end - i - 1);
    if (tag.find('<') != std::string::npos) return "'<' inside a tag at " + std::to_string(i);
    if (tag[0] == '?') { i = end + 1; continue; }
    const std::string name = tag.substr(tag[0] == '/', tag.find_first_of(" />", 1) - (tag[0] == '/'));
    if (tag[0] == '/') {
      if (open.empty() || open.back() != name) return "</" + name + "> does not close <" +
                                                        (open.empty() ? "" : open.back()) + ">";
      open.pop_back();
    } else if (tag.back() != '/') {
      open.push_back(name);
    }
    i = end + 1;
  }
  return open.empty() ? "" : "<" + open.back() + "> never closed";
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

std::string scene_file(const std::string& study_section) {
  return write_file(temp_dir("study") + "/impact.ini", impact_scene(HertzImpact{}, study_section));
}
}  // namespace

TEST(Study, HertzImpactMaxOverlapConvergesAtSecondOrderInDt) {
  const HertzImpact s;
  // Reference values of this scene: delta_max = 63.37 um, 3.2 % of the radius.
  ASSERT_NEAR(HertzImpact::half_time_integral(), 1.4716376, 1e-6);
  const std::string out = temp_dir("study-out") + "/o";
  const auto r = run_ovoid({"study", scene_file(analytic_study(s)), "--vary", dt_sweep(s, {40, 80, 160, 320, 640}),
                            "--repeat", "3", "--out", out});
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("reference: analytic"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Simulation::run only"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("minimum of 3 timed runs after one warm-up"), std::string::npos) << r.out;

  const Table t = read_csv(out + "/study.csv");
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0], (std::vector<std::string>{"index", "run.dt", "wall_seconds", "max_overlap",
                                            "max_overlap_rel_error", "max_error", "order"}));
  std::vector<double> err, wall;
  for (std::size_t i = 1; i < t.size(); ++i) {
    ASSERT_EQ(t[i].size(), 7u) << "row " << i;
    const double q = num(t[i][3]), e = num(t[i][4]);
    EXPECT_NEAR(e, std::abs(q - s.delta_max()) / s.delta_max(), 1e-9 + 1e-6 * e) << "row " << i;
    EXPECT_EQ(num(t[i][5]), e);  // one quantity: the max error is its error
    err.push_back(e);
    wall.push_back(num(t[i][2]));
    EXPECT_GT(wall.back(), 0);
  }
  EXPECT_EQ(t[1][6], "");  // no previous row
  for (std::size_t i = 1; i < err.size(); ++i) {
    EXPECT_LT(err[i], err[i - 1]) << "row " << i;
    const double p = num(t[i + 1][6]);
    EXPECT_NEAR(p, std::log(err[i - 1] / err[i]) / std::log(2.0), 1e-4);
    EXPECT_NEAR(p, 2.0, 0.15) << "row " << i;  // measured 2.02-2.05
  }
  EXPECT_LT(err[0], 5e-4);   // measured 3.2e-4 at 40 steps
  EXPECT_LT(err[4], 2e-6);   // measured 1.1e-6 at 640 steps
  EXPECT_GT(wall[4], wall[0]);  // 16 times the steps

  // Each run's own summary, with its dt.
  for (int i = 0; i < 5; ++i) {
    const auto j = nlohmann::json::parse(read_file(out + "/runs/" + std::to_string(i) + "/summary.json"));
    EXPECT_DOUBLE_EQ(j["dt"].get<double>(), s.dt(40 << i));
    EXPECT_EQ(j["status"], "completed");
    EXPECT_DOUBLE_EQ(j["max_overlap"].get<double>(), num(t[i + 1][3]));
  }

  const std::string svg = read_file(out + "/study.svg");
  EXPECT_EQ(xml_problem(svg), "");
  EXPECT_EQ(count(svg, "<svg"), 3u);  // one document of two panels
  EXPECT_EQ(count(svg, "class=\"point\""), 10u);  // 5 rows in each of the two plots
  EXPECT_EQ(count(svg, "<polyline"), 2u);
  EXPECT_NE(svg.find("wall time of Simulation::run (s)"), std::string::npos);
  EXPECT_NE(svg.find(">run.dt<"), std::string::npos);
  EXPECT_NE(svg.find(">1e-5<"), std::string::npos);  // a decade tick of the error axis
}

TEST(Study, FinestReferenceHasNoErrorOfItsOwn) {
  const HertzImpact s;
  const std::string out = temp_dir("study-out") + "/o";
  // The run file says reference = finest (the default), so finest is chosen without --reference.
  const auto r = run_ovoid({"study", scene_file("[study]\nquantities = max_overlap, wall_contacts\n"),
                            "--vary", dt_sweep(s, {40, 80, 160, 320}), "--out", out});
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("finest run (run.dt = " + g17(s.dt(320)) + ")"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("no error of its own"), std::string::npos) << r.out;
  const Table t = read_csv(out + "/study.csv");
  ASSERT_EQ(t.size(), 5u);
  ASSERT_EQ(t[0].size(), 9u);
  EXPECT_EQ(t[0][6], "wall_contacts_rel_error");  // one contact in every run: error 0
  const double q_ref = num(t[4][3]), k_ref = num(t[4][5]);
  EXPECT_EQ(t[4][4], "");
  EXPECT_EQ(t[4][6], "");
  EXPECT_EQ(t[4][7], "");
  EXPECT_EQ(t[4][8], "");  // no order against a row without an error
  for (int i = 1; i <= 3; ++i) {
    const double eq = std::abs(num(t[i][3]) - q_ref) / q_ref, ek = std::abs(num(t[i][5]) - k_ref) / k_ref;
    EXPECT_NEAR(num(t[i][4]), eq, 1e-6 * eq);
    EXPECT_EQ(ek, 0);
    EXPECT_EQ(num(t[i][6]), 0);
    EXPECT_NEAR(num(t[i][7]), eq, 1e-6 * eq);
  }
  // Against the finest run, e_k ~ C (h_k^2 - h_f^2): ratio 63/15 -> order log2(4.2) = 2.07.
  EXPECT_NEAR(num(t[2][8]), 2.07, 0.15);
  const std::string svg = read_file(out + "/study.svg");
  EXPECT_EQ(count(svg, "class=\"point\""), 6u);  // the reference row has no error to plot
}

TEST(Study, ReferenceFromASummaryFile) {
  const HertzImpact s;
  const std::string dir = temp_dir("study-ref");
  const std::string scene = scene_file(analytic_study(s));
  const auto fine = run_ovoid({"run", scene, "--set", "run.dt=" + g17(s.dt(1280)), "--out", dir + "/fine", "--quiet"});
  ASSERT_EQ(fine.status, 0) << fine.err;
  const double q_file = nlohmann::json::parse(read_file(dir + "/fine/summary.json"))["max_overlap"].get<double>();
  const auto r = run_ovoid({"study", scene, "--vary", dt_sweep(s, {40, 80}), "--reference", dir + "/fine/summary.json",
                            "--out", dir + "/o"});
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("reference: the summary " + dir + "/fine/summary.json"), std::string::npos) << r.out;
  const Table t = read_csv(dir + "/o/study.csv");
  ASSERT_EQ(t.size(), 3u);
  for (int i = 1; i <= 2; ++i) {
    const double e = std::abs(num(t[i][3]) - q_file) / q_file;
    EXPECT_NEAR(num(t[i][4]), e, 1e-6 * e);
  }
}

TEST(Study, BadInputIsExitTwoWithAClearMessage) {
  const HertzImpact s;
  const std::string scene = scene_file(analytic_study(s));
  auto expect_bad = [&](std::vector<std::string> args, const std::vector<std::string>& words) {
    args.insert(args.begin(), "study");
    args.push_back("--out");
    args.push_back(temp_dir("study-bad") + "/o");
    const auto r = run_ovoid(args);
    EXPECT_EQ(r.status, 2) << r.err;
    for (const auto& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << "'" << w << "' not in: " << r.err;
  };
  expect_bad({scene, "--vary", "run.dtt=1e-6,5e-7"}, {"--vary run.dtt", "did you mean 'dt'"});
  expect_bad({scene, "--vary", "run.dt=1e-6,fine"}, {"'fine' is not a number"});
  expect_bad({scene, "--vary", "run.dt=1e-6"}, {"at least 2 values"});
  expect_bad({scene, "--vary", "run.dt=1e-6,1e-6"}, {"given twice"});
  expect_bad({scene, "--vary", "run.dt=1e-6,-1e-6"}, {"not positive"});
  expect_bad({scene, "--vary", "dt=1e-6,5e-7"}, {"section.key=V1,V2"});
  expect_bad({scene}, {"--vary section.key=V1,V2"});
  expect_bad({scene, "--vary", "run.dt=1e-6,5e-7", "--repeat", "0"}, {"--repeat"});
  expect_bad({scene_file(""), "--vary", "run.dt=1e-6,5e-7"}, {"no [study] section", "quantities ="});
  expect_bad({scene_file("[study]\nquantities = max_overlapp\nreference = 1e-5\n"), "--vary", dt_sweep(s, {40, 80})},
             {"'max_overlapp'", "numeric keys there are", "max_overlap,", "kinetic_energy", "phases.contact"});
  expect_bad({scene_file("[study]\nquantities = max_overlap\n"), "--vary", dt_sweep(s, {40, 80}), "--reference",
              "analytic"}, {"--reference analytic", "--reference finest"});
  expect_bad({scene_file("[study]\nquantities = max_overlap, time\nreference = 1e-5\n"), "--vary",
              dt_sweep(s, {40, 80})}, {"gives 1 values for 2 quantities"});
  expect_bad({scene, "--vary", dt_sweep(s, {40, 80}), "--reference", "/nonexistent/summary.json"},
             {"not 'analytic', 'finest' or an existing summary.json"});
  // A value the scene itself refuses (dt far above the stable limit) stops the study before any run.
  expect_bad({scene, "--vary", "run.dt=1e-6,1e-3"}, {"--vary run.dt = 1e-3", "stable limit"});
}

TEST(Study, NonEmptyOutputFolderIsRefusedUnlessForced) {
  const HertzImpact s;
  const std::string out = temp_dir("study-out");
  write_file(out + "/keep.txt", "earlier");
  const std::string scene = scene_file(analytic_study(s));
  const auto refused = run_ovoid({"study", scene, "--vary", dt_sweep(s, {40, 80}), "--out", out});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("--force"), std::string::npos) << refused.err;
  const auto forced = run_ovoid({"study", scene, "--vary", dt_sweep(s, {40, 80}), "--out", out, "--force"});
  EXPECT_EQ(forced.status, 0) << forced.err;
  EXPECT_EQ(read_file(out + "/keep.txt"), "earlier");
}

// The impact scene has two particles: like ovoid run, the study runs it on
// one thread however many are asked (at most one per 100 particles), says so,
// and each run's summary records both.
TEST(Study, ASceneTooSmallForTheThreadsRunsOnFewer) {
  const HertzImpact s;
  const std::string out = temp_dir("study-out") + "/o";
  const auto r = run_ovoid({"study", scene_file(analytic_study(s)), "--vary", dt_sweep(s, {40, 80}), "--threads", "2",
                            "--out", out});
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.err.find("--threads 2: running on 1"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(read_file(out + "/runs/0/summary.json"));
  EXPECT_EQ(j.value("threads", 0), 1);
  EXPECT_EQ(j.value("threads_asked", 0), 2);
  EXPECT_NE(j.value("threads_reason", std::string()), "");
}
