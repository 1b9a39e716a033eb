// Stop signals: the run ends after its current step and leaves its summary,
// also when a second signal follows at once (`timeout` signals the process
// and then its group) and for SIGHUP; the policy of later signals
// (sim/stop_signals.hpp) on its own.
#include <gtest/gtest.h>

#include <chrono>
#include <csignal>
#include <thread>

#include <nlohmann/json.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"
#include "restart_support.hpp"
#include "runfile/runfile.hpp"
#include "sim/simulation.hpp"
#include "sim/stop_signals.hpp"

using namespace ovoid::testing;

namespace {
// 6,000 spheres falling onto a floor: a batch of 25 steps takes tens of ms,
// so a second signal reaches a run still ending, not a finished one.
std::string long_scene(const std::string& dir) {
  return write_file(dir + "/long.ini", R"([run]
dt = 1e-5
steps = 10000000
[domain]
lo = 0,0,0
hi = 0.06,0.06,0.06
walls = x-,x+,y-,y+,z-
[type.bead]
semi_axes = 0.001,0.001,0.001
density = 2500
youngs_modulus = 1e7
[insert.pour]
type = bead
count = 6000
region_lo = 0,0,0
region_hi = 0.06,0.06,0.06
[contact]
model = hertz-mindlin
[output.series]
interval = 20
[output.checkpoint]
interval = 1000000
)");
}

struct Ended {
  bool exited = false;
  int status = -1;  // exit status, or the signal that killed it
};

// Starts the run, waits until it is stepping (rows in series.csv), sends the
// signals `gap` apart, and waits for the end.
Ended signalled_run(const std::string& out, const std::vector<int>& signals, std::chrono::milliseconds gap) {
  const std::string dir = temp_dir("signals");
  const pid_t pid = start_run(long_scene(dir), out);
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  while (lines_in(out + "/series.csv") < 3 && std::chrono::steady_clock::now() < give_up)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  for (std::size_t k = 0; k < signals.size(); ++k) {
    if (k) std::this_thread::sleep_for(gap);
    kill(pid, signals[k]);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  Ended e;
  e.exited = WIFEXITED(status);
  e.status = e.exited ? WEXITSTATUS(status) : WTERMSIG(status);
  return e;
}

void expect_interrupted_summary(const std::string& out) {
  const std::string text = read_file(out + "/summary.json");
  ASSERT_FALSE(text.empty()) << "no summary.json";
  const auto j = nlohmann::json::parse(text);
  EXPECT_EQ(j["status"], "interrupted");
  EXPECT_GT(j["steps"].get<double>(), 0);
}
}  // namespace

TEST(StopSignals, SecondSignalRightAfterTheFirstStillLeavesTheSummary) {
  const std::string out = temp_dir("twice") + "/out";
  const Ended e = signalled_run(out, {SIGTERM, SIGTERM}, std::chrono::milliseconds(3));
  EXPECT_TRUE(e.exited) << "killed by signal " << e.status;
  EXPECT_EQ(e.status, 128 + SIGTERM);
  expect_interrupted_summary(out);
  EXPECT_FALSE(newest_checkpoint(out).empty()) << "the final checkpoint was written too";
}

TEST(StopSignals, HangupEndsARunLikeTerm) {
  const std::string out = temp_dir("hup") + "/out";
  const Ended e = signalled_run(out, {SIGHUP}, std::chrono::milliseconds(0));
  EXPECT_TRUE(e.exited) << "killed by signal " << e.status;
  EXPECT_EQ(e.status, 128 + SIGHUP);
  expect_interrupted_summary(out);
}

TEST(StopSignals, PolicyOfLaterSignals) {
  using ovoid::stop::Action;
  using ovoid::stop::on_signal;
  const double grace = ovoid::stop::kGraceSeconds;
  EXPECT_EQ(on_signal(0, 0), Action::stop);
  EXPECT_EQ(on_signal(0, 1e9), Action::stop);
  EXPECT_EQ(on_signal(1, 0.001), Action::ignore);  // the same request again
  EXPECT_EQ(on_signal(1, 0.99 * grace), Action::ignore);
  EXPECT_EQ(on_signal(1, 1.01 * grace), Action::cut_short);  // summary at once
  EXPECT_EQ(on_signal(2, 0.5 * grace), Action::ignore);
  EXPECT_EQ(on_signal(2, 1.01 * grace), Action::end_now);
}

// What a later second signal does to the run itself: the final frame and the
// writers' finish (here the final checkpoint) are skipped, the run still
// returns "interrupted" for its summary. Against the same run stopped by one
// signal, which writes both.
TEST(StopSignals, CutShortSkipsTheFinalFrameAndCheckpoint) {
  using namespace ovoid;
  static PluginRegistry* registry = new PluginRegistry({plugin_dir()});
  for (const bool cut : {false, true}) {
    const std::string dir = temp_dir("cut");
    std::string text = read_file(scene(dir, "100000", "1000000"));
    const std::string file = write_file(dir + "/cut.ini", text + "[output.series]\ninterval = 1000\n");
    RunOptions options;
    options.output_dir = dir + "/out";
    boost::filesystem::create_directories(options.output_dir);
    auto sim = Simulation::build(read_run_file(file, {}), *registry, options);
    sim->set_stop_checks([] { return true; }, [cut] { return cut; });
    EXPECT_EQ(sim->run([](double) {}), "interrupted");
    ASSERT_GT(sim->state().step, 0u);
    // the checkpoint of the last step (the one of step 0 is written either way)
    EXPECT_EQ(boost::filesystem::exists(checkpoint_at(options.output_dir, static_cast<int>(sim->state().step))), !cut)
        << (cut ? "cut short" : "one signal");
    // series.csv: its header and the row of step 0, and with one signal the final row too
    EXPECT_EQ(lines_in(options.output_dir + "/series.csv"), cut ? 2u : 3u);
  }
}
