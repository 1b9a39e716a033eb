// Every quick scenario (sims/quick/*.ini, the README's default among them)
// writes report.html: it names the report writer in an [output.LABEL]
// section (writer = report, or the label report).
#include <gtest/gtest.h>

#include <filesystem>

#include "ovoid_testing.hpp"
#include "runfile/runfile.hpp"

TEST(QuickFiles, EveryQuickScenarioWritesAReport) {
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(ovoid::testing::source_dir() + "/sims/quick")) {
    if (e.path().extension() != ".ini") continue;
    ++files;
    const ovoid::RawRunFile f = ovoid::read_run_file(e.path().string(), {});
    bool report = false;
    for (const std::string& s : f.sections_with_prefix("output."))
      report = report || f.get(s, "writer", s.substr(7)) == "report";
    EXPECT_TRUE(report) << e.path() << " has no [output.report]";
  }
  EXPECT_GE(files, 7u) << "the seven quick scenarios";
  EXPECT_TRUE(std::filesystem::exists(ovoid::testing::source_dir() + "/sims/quick/fluidize-plastic.ini"))
      << "the README's default";
}
