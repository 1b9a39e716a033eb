// Unit tests of the series writer: header and units from the first frame,
// exact values, empty fields, ignored late monitors, per-row flushing, the
// final row, loading by name, and continuing a file after a restart.
#include <gtest/gtest.h>

#include "output_common/testing.hpp"
#include "ovoid_testing.hpp"
#include "series_writer.hpp"

using ovoid::Figures;
using ovoid::Frame;
using ovoid::output::SeriesWriter;
using ovoid::output::testing::context_in;
using ovoid::output::testing::make_writer;

namespace {
std::vector<std::string> split(const std::string& text, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char c : text) {
    if (c == sep) { parts.push_back(cur); cur.clear(); }
    else cur += c;
  }
  parts.push_back(cur);
  return parts;
}
std::vector<std::vector<std::string>> read_csv(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  auto lines = split(ovoid::testing::read_file(path), '\n');
  EXPECT_TRUE(lines.back().empty()) << "the last row ends with a line break";
  lines.pop_back();
  for (const auto& l : lines) rows.push_back(split(l, ','));
  return rows;
}
Frame frame(std::uint64_t step, double time, const Figures* monitors) {
  Frame f;
  f.step = step;
  f.time = time;
  f.monitors = monitors;
  return f;
}
Figures bed_monitors(double ke, double contacts, double dp) {
  Figures m;
  m.set("kinetic_energy", ke, "J");
  m.set("contacts", contacts);
  m.set("pressure_drop", dp, "Pa");
  return m;
}
}  // namespace

// Columns are step, time and the first frame's monitors with "[unit]"; every
// value reads back to the exact double written.
TEST(OutputSeries, HeaderHasUnitsAndValuesReadBackExactly) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-series");
  auto w = make_writer<SeriesWriter>({}, context_in(dir));
  const Figures m0 = bed_monitors(1.0 / 3.0, 120, 1234.5678901234);
  const Figures m1 = bed_monitors(2.5e-7, 118, 1301.0);
  w->write(frame(0, 0.0, &m0));
  w->write(frame(500, 1e-3 / 3.0, &m1));
  w->finish(frame(500, 1e-3 / 3.0, &m1), "ok");

  const auto rows = read_csv(dir + "/series.csv");
  ASSERT_EQ(rows.size(), 3u) << "header and two rows; finish does not repeat step 500";
  EXPECT_EQ(rows[0], (std::vector<std::string>{"step", "time [s]", "kinetic_energy [J]", "contacts",
                                               "pressure_drop [Pa]"}));
  EXPECT_EQ(rows[1][0], "0");
  EXPECT_EQ(std::stod(rows[1][2]), 1.0 / 3.0);
  EXPECT_EQ(std::stod(rows[1][4]), 1234.5678901234);
  EXPECT_EQ(rows[2][0], "500");
  EXPECT_EQ(std::stod(rows[2][1]), 1e-3 / 3.0);
  EXPECT_EQ(std::stod(rows[2][2]), 2.5e-7);
  EXPECT_EQ(rows[2][3], "118");
}

// A monitor missing from a later frame leaves its field empty; one that
// appears after the header is not written but counted in report().
TEST(OutputSeries, MissingMonitorIsEmptyAndLateMonitorIsCounted) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-series");
  auto w = make_writer<SeriesWriter>({}, context_in(dir));
  const Figures first = bed_monitors(1, 2, 3);
  Figures later;
  later.set("kinetic_energy", 4, "J");
  later.set("pressure_drop", 6, "Pa");
  later.set("bed_height", 0.25, "m");  // new: ignored
  later.set("porosity", 0.4);          // new: ignored
  w->write(frame(10, 0.1, &first));
  w->write(frame(20, 0.2, &later));
  w->finish(frame(20, 0.2, &later), "ok");

  const auto rows = read_csv(dir + "/series.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[2], (std::vector<std::string>{"20", "0.2", "4", "", "6"}));
  Figures r;
  w->report(r);
  EXPECT_EQ(r.find("ignored_monitors")->value, 2);
  EXPECT_EQ(r.find("empty_fields")->value, 1);
  EXPECT_EQ(r.find("rows")->value, 2);
  EXPECT_EQ(r.find("columns")->value, 5);
}

// Each row is on disk as soon as write() returns (a killed run keeps it), and
// finish() adds the final frame when the interval skipped it.
TEST(OutputSeries, RowsAreFlushedAndFinishAddsTheFinalFrame) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-series");
  auto w = make_writer<SeriesWriter>({{"prefix", "case1_"}}, context_in(dir));
  const Figures m = bed_monitors(1, 2, 3);
  w->write(frame(0, 0, &m));
  w->write(frame(100, 0.01, &m));
  EXPECT_EQ(read_csv(dir + "/case1_series.csv").size(), 3u) << "rows on disk before finish";
  w->finish(frame(137, 0.0137, &m), "failed: NaN in velocity");
  const auto rows = read_csv(dir + "/case1_series.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[3][0], "137");
  EXPECT_EQ(rows[3][1], "0.0137");
}

// Without monitors (a frame with none) the file still has step and time.
TEST(OutputSeries, FramesWithoutMonitorsHaveStepAndTimeOnly) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-series");
  auto w = make_writer<SeriesWriter>({}, context_in(dir));
  w->write(frame(3, 0.5, nullptr));
  w->finish(frame(3, 0.5, nullptr), "ok");
  const auto rows = read_csv(dir + "/series.csv");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"step", "time [s]"}));
  EXPECT_EQ(rows[1], (std::vector<std::string>{"3", "0.5"}));
}

// A monitor name holding a comma is quoted (RFC 4180) so columns stay aligned.
TEST(OutputSeries, NamesWithCommasAreQuoted) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-series");
  auto w = make_writer<SeriesWriter>({}, context_in(dir));
  Figures m;
  m.set("force x,y", 1, "N");
  w->write(frame(0, 0, &m));
  w->finish(frame(0, 0, &m), "ok");
  EXPECT_EQ(ovoid::testing::read_file(dir + "/series.csv"), "step,time [s],\"force x,y [N]\"\n0,0,1\n");
}

TEST(OutputSeries, RefusesAPathAsPrefixAndAMissingFolder) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-series");
  EXPECT_THROW(make_writer<SeriesWriter>({{"prefix", "../x"}}, context_in(dir)), std::invalid_argument);
  EXPECT_THROW(make_writer<SeriesWriter>({}, ovoid::PluginContext{}), std::invalid_argument);
}

// The built plugin is found by name and is this writer.
TEST(OutputSeries, LoadsByName) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-series");
  auto w = ovoid::testing::make_plugin<ovoid::Writer>("output", "series", {}, context_in(dir));
  ASSERT_NE(w, nullptr);
  const Figures m = bed_monitors(1, 2, 3);
  w->write(frame(1, 0.001, &m));
  w->finish(frame(1, 0.001, &m), "ok");
  EXPECT_EQ(read_csv(dir + "/series.csv").size(), 2u);
}

// (c) A run continued from step 30 in the folder of a run that got to step 50
// before it died: the file keeps exactly the header and the rows up to 30 (a
// torn last line included in what is dropped), then the continuation's rows
// follow. Reference: one writer given the same frames without a restart.
TEST(OutputSeries, ResumeKeepsTheRowsUpToTheRestartStepThenAppends) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-series");
  const std::string ref = ovoid::testing::temp_dir("ovoid-series");
  const Figures m = bed_monitors(1, 2, 3), later = bed_monitors(4, 5, 6);
  {
    auto dead = make_writer<SeriesWriter>({}, context_in(dir));
    for (std::uint64_t s = 0; s <= 50; s += 10) dead->write(frame(s, 1e-3 * double(s), &m));
  }  // no finish: killed
  const std::string left = ovoid::testing::read_file(dir + "/series.csv") + "60,0.0";  // torn by the kill
  ovoid::testing::write_file(dir + "/series.csv", left);
  auto straight = make_writer<SeriesWriter>({}, context_in(ref));
  for (std::uint64_t s = 0; s <= 30; s += 10) straight->write(frame(s, 1e-3 * double(s), &m));
  const std::string up_to_30 = ovoid::testing::read_file(ref + "/series.csv");

  auto resumed = make_writer<SeriesWriter>({}, context_in(dir));
  EXPECT_EQ(ovoid::testing::read_file(dir + "/series.csv"), left) << "making the writer truncates nothing";
  resumed->resume(frame(30, 0.03, &later));
  EXPECT_EQ(ovoid::testing::read_file(dir + "/series.csv"), up_to_30) << "header and rows 0 to 30, nothing past";
  resumed->write(frame(30, 0.03, &later));  // the restart step again: already there
  for (auto* w : {resumed.get(), straight.get()}) {
    w->write(frame(40, 0.04, &later));
    w->finish(frame(45, 0.045, &later), "completed");
  }
  EXPECT_EQ(ovoid::testing::read_file(dir + "/series.csv"), ovoid::testing::read_file(ref + "/series.csv"));
  Figures r;
  resumed->report(r);
  EXPECT_EQ(r.find("rows")->value, 6) << "0, 10, 20, 30 kept; 40 and 45 added";
  EXPECT_EQ(r.find("columns")->value, 5);
}

// Continuing in a folder without the file (another --out): a new file.
TEST(OutputSeries, ResumeWithoutAFileStartsOne) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-series");
  auto w = make_writer<SeriesWriter>({}, context_in(dir));
  const Figures m = bed_monitors(1, 2, 3);
  w->resume(frame(30, 0.03, &m));
  w->write(frame(30, 0.03, &m));
  w->finish(frame(40, 0.04, &m), "completed");
  const auto rows = read_csv(dir + "/series.csv");
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0][2], "kinetic_energy [J]");
  EXPECT_EQ(rows[1][0], "30");
}

// A monitor the restart frame lacks keeps its column (named from the header),
// and one with a quoted name is found again.
TEST(OutputSeries, ResumeKeepsTheColumnsOfTheHeader) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-series");
  Figures first = bed_monitors(1, 2, 3);
  first.set("force x,y", 7, "N");
  {
    auto dead = make_writer<SeriesWriter>({}, context_in(dir));
    dead->write(frame(0, 0, &first));
  }
  Figures at;
  at.set("force x,y", 8, "N");
  at.set("kinetic_energy", 9, "J");
  auto w = make_writer<SeriesWriter>({}, context_in(dir));
  w->resume(frame(0, 0, &at));
  w->write(frame(10, 0.01, &at));
  w->finish(frame(10, 0.01, &at), "completed");
  const auto lines = split(ovoid::testing::read_file(dir + "/series.csv"), '\n');
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_EQ(lines[2], "10,0.01,9,,,8") << "contacts and pressure_drop empty, the quoted column found";
}
