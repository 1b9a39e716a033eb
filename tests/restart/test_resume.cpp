// Continuing a run with its writers: killed past a checkpoint and continued
// in its own folder (no --force), or extended into another folder, the run's
// files and report are those of the same run done in one go, which is the
// reference of every test here. Only the wall-clock columns of series.csv
// (wall_<phase>, the cost so far) differ, as they do between any two runs.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <set>
#include <sstream>
#include <thread>

#include "ovoid_testing.hpp"
#include "restart_support.hpp"

using namespace ovoid::testing;
namespace fs = boost::filesystem;

namespace {
// The poured scene with every writer a continuation must carry on: series,
// vtk, and two reports, one before the checkpoint writer and one after it (a
// checkpoint holds both as of its step, whatever their order).
std::string writers_scene(const std::string& dir, const std::string& steps) {
  std::string text = read_file(scene(dir, steps, "100"));
  text.insert(text.find("[output.checkpoint]"),
              "[output.series]\ninterval = 20\n[output.vtk]\ninterval = 100\n[output.report]\ninterval = 20\n");
  text += "[output.late]\nwriter = report\nprefix = late_\ninterval = 20\n";
  return write_file(dir + "/writers.ini", text);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::vector<std::string> fields_of(const std::string& line) {
  std::vector<std::string> fields(1);
  for (char c : line) {
    if (c == ',') fields.emplace_back();
    else fields.back() += c;
  }
  return fields;
}

// series.csv without the wall-clock columns ("wall_<phase> [s]"; wall_contacts
// is a count and stays).
std::string without_wall_clock(const std::string& csv) {
  const auto lines = lines_of(csv);
  if (lines.empty()) return "";
  const auto titles = fields_of(lines[0]);
  std::string out;
  for (const auto& line : lines) {
    const auto fields = fields_of(line);
    for (std::size_t k = 0; k < fields.size(); ++k) {
      const std::string& t = k < titles.size() ? titles[k] : "";
      const bool clock = t.rfind("wall_", 0) == 0 && t.size() > 4 && t.compare(t.size() - 4, 4, " [s]") == 0;
      if (!clock) out += fields[k] + ",";
    }
    out += "\n";
  }
  return out;
}

// The report's time-series section: every plot and the frame count under them.
std::string plots_of(const std::string& html) {
  const auto begin = html.find("<section id=\"plots\">");
  if (begin == std::string::npos) return "";
  return html.substr(begin, html.find("</section>", begin) - begin);
}

std::set<std::string> checkpoints_in(const std::string& dir) {
  std::set<std::string> names;
  for (fs::directory_iterator it(dir), end; it != end; ++it)
    if (it->path().extension() == ".ovoid") names.insert(it->path().filename().string());
  return names;
}

// Waits until the run is 20 to 60 steps past a checkpoint of step 600 or
// later (series rows come every 20 steps), so the killed run has written rows
// and frames past the checkpoint a restart continues from.
void wait_past_a_checkpoint(const std::string& out) {
  for (int k = 0; k < 6000; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
    const std::string last = newest_checkpoint(out);
    if (last.empty() || checkpoint_step(last) < 600) continue;
    const auto rows = lines_of(read_file(out + "/series.csv"));
    if (rows.size() < 2) continue;
    const int row = std::atoi(rows.back().c_str());
    if (row >= checkpoint_step(last) + 20 && row <= checkpoint_step(last) + 60) return;
  }
}
}  // namespace

// (a) killed at any instant and continued in place, the run ends with the
// uninterrupted run's series rows, .pvd frames, checkpoints and report plots.
TEST(Resume, KilledRunContinuedInPlaceEndsAsTheUninterruptedRun) {
  const std::string dir = temp_dir("resume-killed");
  const std::string file = writers_scene(dir, "400000");
  const std::string out = dir + "/run";
  const pid_t pid = start_run(file, out);
  wait_past_a_checkpoint(out);
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string last = newest_checkpoint(out);
  ASSERT_FALSE(last.empty()) << "no checkpoint before the kill";
  const std::string steps = std::to_string(checkpoint_step(last) + 250);
  const auto resumed = run_ovoid({"run", file, "--restart", out, "--out", out, "--quiet", "--set", "run.steps=" + steps});
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  const std::string ref = dir + "/straight";
  const auto straight = run_ovoid({"run", file, "--out", ref, "--quiet", "--set", "run.steps=" + steps});
  ASSERT_EQ(straight.status, 0) << straight.err;

  const std::string series = read_file(out + "/series.csv");
  EXPECT_EQ(lines_of(series).size(), lines_of(read_file(ref + "/series.csv")).size());
  EXPECT_EQ(lines_of(series)[0], lines_of(read_file(ref + "/series.csv"))[0]) << "the header is kept";
  EXPECT_TRUE(without_wall_clock(series) == without_wall_clock(read_file(ref + "/series.csv")))
      << "series.csv rows differ from the uninterrupted run's";
  EXPECT_EQ(read_file(out + "/particles.pvd"), read_file(ref + "/particles.pvd")) << "the same frames, same steps";
  EXPECT_EQ(checkpoints_in(out), checkpoints_in(ref)) << "keep = 2 counts the first part's checkpoints";
  EXPECT_TRUE(read_file(checkpoint_at(out, std::stoi(steps))) == read_file(checkpoint_at(ref, std::stoi(steps))))
      << "the continued run's state, writers' histories included, differs from the uninterrupted one's";
  for (const std::string page : {"/report.html", "/late_report.html"}) {
    const std::string plots = plots_of(read_file(out + page));
    EXPECT_NE(plots.find("<polyline"), std::string::npos) << page;
    EXPECT_TRUE(plots == plots_of(read_file(ref + page))) << page << ": the history is not the whole run's";
  }
}

// (b) a finished run extended into another folder: its report shows the whole
// run's history (the uninterrupted run's plots), also when the first part
// ended on a step the report was not due at (its final frame is not part of
// the uninterrupted run's history). A renamed report section starts afresh.
TEST(Resume, ExtendedRunInAnotherFolderReportsTheWholeRun) {
  const std::string dir = temp_dir("resume-extend");
  const auto first = run_ovoid({"run", writers_scene(dir, "610"), "--out", dir + "/first", "--quiet"});
  ASSERT_EQ(first.status, 0) << first.err;
  const std::string file = writers_scene(dir, "1200");
  const auto second = run_ovoid({"run", file, "--out", dir + "/second", "--quiet", "--restart", dir + "/first"});
  ASSERT_EQ(second.status, 0) << second.err;
  const auto straight = run_ovoid({"run", file, "--out", dir + "/straight", "--quiet"});
  ASSERT_EQ(straight.status, 0) << straight.err;
  for (const std::string page : {"/report.html", "/late_report.html"}) {
    const std::string plots = plots_of(read_file(dir + "/second" + page));
    EXPECT_NE(plots.find("61 frames"), std::string::npos) << page << ": steps 0, 20, ..., 1200";
    EXPECT_TRUE(plots == plots_of(read_file(dir + "/straight" + page))) << page << ": not the uninterrupted run's plots";
  }
  EXPECT_TRUE(read_file(checkpoint_at(dir + "/second", 1200)) == read_file(checkpoint_at(dir + "/straight", 1200)));

  std::string text = read_file(file);
  text.replace(text.find("[output.report]"), 15, "[output.fresh]\nwriter = report\nprefix = fresh_");
  const auto renamed = run_ovoid({"run", write_file(dir + "/renamed.ini", text), "--out", dir + "/renamed", "--quiet",
                                  "--restart", dir + "/first"});
  ASSERT_EQ(renamed.status, 0) << renamed.err;
  EXPECT_NE(plots_of(read_file(dir + "/renamed/fresh_report.html")).find("30 frames"), std::string::npos)
      << "a writer without a saved state starts empty: steps 620, ..., 1200";
  EXPECT_TRUE(plots_of(read_file(dir + "/renamed/late_report.html")) ==
              plots_of(read_file(dir + "/straight/late_report.html")))
      << "the other report is restored";
}

// Checkpoints of formats 3 (before writer states) and 4 (before the seal
// and the scene) still restore and continue bit-for-bit; they are made from
// a format 5 one (older_format, restart_support.hpp).
TEST(Resume, Format3CheckpointStillContinues) {
  const std::string dir = temp_dir("resume-format3");
  ASSERT_EQ(run_ovoid({"run", scene(dir, "600", "600"), "--out", dir + "/first", "--quiet"}).status, 0);
  const std::string bytes = read_file(checkpoint_at(dir + "/first", 600));
  ASSERT_GT(bytes.size(), 200u);
  ASSERT_EQ(bytes.substr(bytes.size() - 8), std::string(8, '\0')) << "no writer state in this scene";
  fs::create_directories(dir + "/old");
  write_file(checkpoint_at(dir + "/old", 600), older_format(bytes, 3));
  fs::create_directories(dir + "/format4");
  write_file(checkpoint_at(dir + "/format4", 600), older_format(bytes, 4));
  const std::string file = scene(dir, "1200", "600");
  ASSERT_EQ(run_ovoid({"run", file, "--out", dir + "/straight", "--quiet"}).status, 0);
  for (const char* old : {"old", "format4"}) {
    const std::string out = dir + "/cont-" + old;
    const auto cont = run_ovoid({"run", file, "--out", out, "--quiet", "--restart", dir + "/" + old});
    ASSERT_EQ(cont.status, 0) << old << ": " << cont.err;
    EXPECT_TRUE(read_file(checkpoint_at(out, 1200)) == read_file(checkpoint_at(dir + "/straight", 1200))) << old;
  }
  // writers the old checkpoint knows nothing of start empty
  const auto with_writers =
      run_ovoid({"run", writers_scene(dir, "700"), "--out", dir + "/writers", "--quiet", "--restart", dir + "/old"});
  EXPECT_EQ(with_writers.status, 0) << with_writers.err;
  EXPECT_NE(plots_of(read_file(dir + "/writers/report.html")).find("6 frames"), std::string::npos)
      << "steps 600 (the checkpoint's frame), 620, ..., 700";
}
