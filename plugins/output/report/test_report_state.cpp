// The report writer over a restart: its history is its checkpoint state. The
// reference is one writer given every frame without a restart.
#include <gtest/gtest.h>

#include <sstream>

#include "output_common/testing.hpp"
#include "ovoid_testing.hpp"
#include "report_test_support.hpp"
#include "report_writer.hpp"

using namespace ovoid::output::testing;
using ovoid::Figures;
using ovoid::output::ReportWriter;

namespace {
std::string plots_of(const std::string& html) {
  const auto begin = html.find("<section id=\"plots\">");
  return begin == std::string::npos ? "" : html.substr(begin, html.find("</section>", begin) - begin);
}

Figures monitors_at(std::size_t k) {
  Figures m = bed_monitors(k, 20);
  m.set("wall_integrate", 1e-3 * double(k * k), "s");  // wall-clock cost: differs between runs
  return m;
}
}  // namespace

// 13 frames, a restart (the state saved and loaded into a new writer), 7 more
// and the final one: the page's plots and the history equal the reference's,
// across merges of the 8-point history. Without the state only the
// continuation's frames would be there.
TEST(OutputReportState, RestoredHistoryContinuesAsOneWriterWould) {
  const std::string ref = ovoid::testing::temp_dir("ovoid-report"), dir = ovoid::testing::temp_dir("ovoid-report");
  auto straight = make_writer<ReportWriter>({{"max_points", "8"}}, context_in(ref));
  auto first = make_writer<ReportWriter>({{"max_points", "8"}}, context_in(dir));
  for (std::size_t k = 0; k < 13; ++k) {
    const Figures m = monitors_at(k);
    for (auto* w : {straight.get(), first.get()}) w->write(frame_at(k, 0.01 * double(k), nullptr, &m));
  }
  std::stringstream state;
  first->save_state(state);
  auto resumed = make_writer<ReportWriter>({{"max_points", "8"}}, context_in(dir));
  resumed->load_state(state);
  for (std::size_t k = 13; k <= 20; ++k) {
    const Figures m = monitors_at(k);
    for (auto* w : {straight.get(), resumed.get()}) w->write(frame_at(k, 0.01 * double(k), nullptr, &m));
  }
  const Figures m = monitors_at(20);
  for (auto* w : {straight.get(), resumed.get()}) w->finish(frame_at(20, 0.2, nullptr, &m), "completed");
  EXPECT_EQ(resumed->history().frames(), 21u);
  EXPECT_EQ(resumed->history().stride(), 4u) << "merged twice";
  EXPECT_EQ(resumed->history().times(), straight->history().times());
  EXPECT_EQ(resumed->history().column("pressure_drop"), straight->history().column("pressure_drop"));
  const std::string plots = plots_of(ovoid::testing::read_file(dir + "/report.html"));
  EXPECT_NE(plots.find("21 frames"), std::string::npos);
  EXPECT_EQ(plots, plots_of(ovoid::testing::read_file(ref + "/report.html")));
}

// Wall-clock monitors are not collected (they are not plotted, and a
// checkpoint holding them could not equal the uninterrupted run's); the
// state of another max_points or of another writer is refused with a message.
TEST(OutputReportState, KeepsOnlyPlottedMonitorsAndRefusesAForeignState) {
  const std::string dir = ovoid::testing::temp_dir("ovoid-report");
  auto w = make_writer<ReportWriter>({{"max_points", "8"}}, context_in(dir));
  const Figures m = monitors_at(3);
  w->write(frame_at(3, 0.03, nullptr, &m));
  EXPECT_FALSE(w->history().has("wall_integrate"));
  EXPECT_TRUE(w->history().has("pressure_drop"));
  std::stringstream state;
  w->save_state(state);
  auto other = make_writer<ReportWriter>({{"max_points", "16"}}, context_in(dir));
  EXPECT_THROW(other->load_state(state), std::runtime_error);
  std::stringstream garbage("not a state");
  EXPECT_THROW(other->load_state(garbage), std::runtime_error);
}
