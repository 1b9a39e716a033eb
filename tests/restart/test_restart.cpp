// Checkpoint and restart: a run continued from a checkpoint ends in exactly
// the same state as one run straight through (byte-for-byte checkpoint files,
// same thread count), and a run killed at any instant leaves a checkpoint a
// restart can use.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <thread>

#include <boost/filesystem.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "ovoid_testing.hpp"
#include "restart_support.hpp"

using namespace ovoid::testing;
namespace fs = boost::filesystem;

TEST(Restart, ContinuedRunMatchesUninterruptedBitForBit) {
  const std::string dir = temp_dir("restart");
  const auto straight = run_ovoid({"run", scene(dir, "1200", "600"), "--out", dir + "/straight", "--quiet"});
  ASSERT_EQ(straight.status, 0) << straight.err;
  const auto first = run_ovoid({"run", scene(dir, "600", "600"), "--out", dir + "/first", "--quiet"});
  ASSERT_EQ(first.status, 0) << first.err;
  const auto second = run_ovoid({"run", scene(dir, "1200", "600"), "--out", dir + "/second", "--quiet",
                                 "--restart", dir + "/first"});
  ASSERT_EQ(second.status, 0) << second.err;
  const std::string a = read_file(checkpoint_at(dir + "/straight", 1200));
  const std::string b = read_file(checkpoint_at(dir + "/second", 1200));
  ASSERT_GT(a.size(), 1000u);
  EXPECT_TRUE(a == b) << "the restarted run diverged from the uninterrupted one";
  // the same through [run] restart, a path relative to the run file's folder
  std::string text = read_file(scene(dir, "1200", "600"));
  text.replace(text.find("seed = 5"), 8, "seed = 5\nrestart = first");
  const std::string in_file = write_file(dir + "/restart-in-file.ini", text);
  const auto third = run_ovoid({"run", in_file, "--out", dir + "/third", "--quiet"});
  ASSERT_EQ(third.status, 0) << third.err;
  EXPECT_TRUE(read_file(checkpoint_at(dir + "/third", 1200)) == a);
  // and the state did evolve after the restart point (the test is not vacuous)
  EXPECT_NE(read_file(checkpoint_at(dir + "/first", 600)), a);
}

TEST(Restart, ContinuedRunMatchesWithTwoThreadsToo) {
  const std::string dir = temp_dir("restart2");
  const std::vector<std::string> two = {"--quiet", "--threads", "2"};
  auto run = [&](const std::string& steps, const std::string& out, const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"run", scene(dir, steps, "600"), "--out", dir + "/" + out};
    args.insert(args.end(), two.begin(), two.end());
    args.insert(args.end(), extra.begin(), extra.end());
    return run_ovoid(args);
  };
  ASSERT_EQ(run("1200", "straight", {}).status, 0);
  ASSERT_EQ(run("600", "first", {}).status, 0);
  ASSERT_EQ(run("1200", "second", {"--restart", dir + "/first"}).status, 0);
  EXPECT_TRUE(read_file(checkpoint_at(dir + "/straight", 1200)) == read_file(checkpoint_at(dir + "/second", 1200)));
}

TEST(Restart, KilledRunLeavesALoadableCheckpoint) {
  const std::string dir = temp_dir("killed");
  const std::string file = scene(dir, "400000", "50");
  const std::string out = dir + "/run";
  const pid_t pid = start_run(file, out);
  // Wait until a few checkpoints exist, then kill without warning.
  for (int k = 0; k < 600; ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    if (newest_checkpoint(out) >= checkpoint_at(out, 2000)) break;
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  const std::string last = newest_checkpoint(out);
  ASSERT_FALSE(last.empty()) << "no checkpoint was written before the kill";
  // A torn write leaves only a .tmp, which a restart must ignore.
  write_file(out + "/checkpoint-999999999.ovoid.tmp", "torn");
  const auto resumed = run_ovoid({"run", file, "--out", dir + "/resumed", "--quiet", "--restart", out,
                                  "--set", "run.steps=1"});
  // step 1 is already passed at any restored step: the run completes at once
  EXPECT_EQ(resumed.status, 0) << resumed.err;
  // A truncated checkpoint is refused with a clear message, not a crash.
  const std::string good = read_file(last);
  const std::string torn = write_file(dir + "/checkpoint-000000001.ovoid", good.substr(0, good.size() / 2));
  const auto refused = run_ovoid({"run", file, "--out", dir + "/refused", "--quiet", "--restart", torn});
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("truncated"), std::string::npos) << refused.err;
}


// SIGINT and SIGTERM end a run cleanly after the current step: exit status
// 128 + signal (the shell's convention), summary.json with status
// "interrupted", and a checkpoint of exactly that step: byte-for-byte the one
// a run told to stop at that step writes, so --restart loses nothing.
TEST(Restart, SignalEndsTheRunWithSummaryAndCheckpointOfItsLastStep) {
  for (const int sig : {SIGINT, SIGTERM}) {
    const std::string dir = temp_dir("signal");
    // checkpoints only at the end: the one found must come from the interruption
    std::string text = read_file(scene(dir, "400000", "1000000"));
    const std::string file = write_file(dir + "/long.ini", text + "[output.series]\ninterval = 20\n");
    const std::string out = dir + "/run";
    const pid_t pid = start_run(file, out);
    for (int k = 0; k < 600 && lines_in(out + "/series.csv") < 10; ++k)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    ASSERT_GE(lines_in(out + "/series.csv"), 10u) << "the run did not start";
    kill(pid, sig);
    int status = 0;
    waitpid(pid, &status, 0);
    ASSERT_TRUE(WIFEXITED(status)) << "signal " << sig << " killed the process instead of ending the run";
    EXPECT_EQ(WEXITSTATUS(status), 128 + sig);
    const std::string summary = read_file(out + "/summary.json");
    EXPECT_NE(summary.find("\"status\": \"interrupted\""), std::string::npos) << summary;
    const std::string last = newest_checkpoint(out);
    ASSERT_FALSE(last.empty()) << "no checkpoint at the interruption";
    const int step = std::stoi(fs::path(last).stem().string().substr(11));
    EXPECT_GT(step, 180);  // at least the ~10 series rows waited for
    EXPECT_LT(step, 400000);
    EXPECT_NE(summary.find("\"steps\": " + std::to_string(step)), std::string::npos) << summary;
    const auto straight =
        run_ovoid({"run", scene(dir, std::to_string(step), "1000000"), "--out", dir + "/straight", "--quiet"});
    ASSERT_EQ(straight.status, 0) << straight.err;
    EXPECT_TRUE(read_file(checkpoint_at(dir + "/straight", step)) == read_file(last))
        << "the interrupted run's checkpoint is not the state of its step " << step;
  }
}
