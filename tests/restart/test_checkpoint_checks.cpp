// What a checkpoint is checked for before a run goes on from it: a file cut
// short or damaged is passed over for the newest whole one, a state no run
// reaches (a NaN or far-away position, sizes past the end) is refused naming
// it, and a run file that contradicts the checkpoint is refused naming the
// difference.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>

#include <boost/filesystem.hpp>

#include "ovoid_testing.hpp"
#include "plugins/registry.hpp"
#include "restart_support.hpp"
#include "runfile/runfile.hpp"
#include "core/binary_io.hpp"
#include "sim/simulation.hpp"

using namespace ovoid::testing;
namespace fs = boost::filesystem;

// The newest checkpoint is torn halfway (a copy cut short, a full disk): a
// restart from the folder continues from the one before, and ends in the
// state of the run that went straight through (the reference: an
// independent run, byte for byte).
TEST(CheckpointChecks, TruncatedNewestFallsBackToTheNewestWholeOne) {
  const std::string dir = temp_dir("ckpt-fallback");
  ASSERT_EQ(run_ovoid({"run", scene(dir, "1200", "600"), "--out", dir + "/straight", "--quiet"}).status, 0);
  ASSERT_EQ(run_ovoid({"run", scene(dir, "1200", "600"), "--out", dir + "/run", "--quiet"}).status, 0);
  const std::string newest = checkpoint_at(dir + "/run", 1200);
  const std::string whole = read_file(newest);
  write_file(newest, whole.substr(0, whole.size() / 2));
  const auto r = run_ovoid({"run", scene(dir, "1200", "600"), "--out", dir + "/run", "--quiet", "--restart",
                            dir + "/run"});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string said = r.out + r.err;  // the warning, in the log
  EXPECT_NE(said.find("truncated"), std::string::npos) << said;
  EXPECT_NE(said.find("restarted from " + checkpoint_at(dir + "/run", 600)), std::string::npos) << said;
  EXPECT_TRUE(read_file(newest) == whole) << "the continued run did not reach the straight run's state";
  // every checkpoint torn: refused, naming them
  for (int step : {600, 1200}) write_file(checkpoint_at(dir + "/run", step), "OVOIDCKP");
  const auto none = run_ovoid({"run", scene(dir, "1200", "600"), "--out", dir + "/none", "--quiet", "--restart",
                               dir + "/run"});
  EXPECT_EQ(none.status, 2) << none.err;
  EXPECT_NE(none.err.find("checkpoint-000000600.ovoid"), std::string::npos) << none.err;
}

TEST(CheckpointChecks, AFlippedByteIsFoundByTheChecksum) {
  const std::string dir = temp_dir("ckpt-flip");
  ASSERT_EQ(run_ovoid({"run", scene(dir, "600", "600"), "--out", dir + "/run", "--quiet"}).status, 0);
  const std::string file = checkpoint_at(dir + "/run", 600);
  std::string bytes = read_file(file);
  bytes[bytes.size() / 2] ^= 0x10;  // somewhere in the particle arrays
  write_file(file, bytes);
  const auto r = run_ovoid({"run", scene(dir, "1200", "600"), "--out", dir + "/cont", "--quiet", "--restart", file});
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("checksum does not match"), std::string::npos) << r.err;
}

// Each value the checkpoint was written with, changed in the run file, is
// refused with both values named.
TEST(CheckpointChecks, RunFileThatContradictsTheCheckpointIsRefusedNamingTheDifference) {
  const std::string dir = temp_dir("ckpt-contradict");
  ASSERT_EQ(run_ovoid({"run", scene(dir, "600", "600"), "--out", dir + "/run", "--quiet"}).status, 0);
  const std::vector<std::pair<std::string, std::string>> changes = {
      {"run.gravity=0,0,-1", "[run] gravity 0,0,-9.81 in the checkpoint, 0,0,-1 in the run file"},
      {"domain.hi=0.03,0.03,0.07", "[domain] hi 0.03,0.03,0.06 in the checkpoint, 0.03,0.03,0.07 in the run file"},
      {"insert.pour.count=81", "particle count ([particle.*] and [insert.*] count) 80 in the checkpoint, 81"},
      {"run.seed=6", "[run] seed 5 in the checkpoint, 6 in the run file"}};
  for (const auto& [set, named] : changes) {
    const auto r = run_ovoid({"run", scene(dir, "1200", "600"), "--out", dir + "/c" + set.substr(0, 3), "--quiet",
                              "--restart", dir + "/run", "--set", set});
    EXPECT_EQ(r.status, 2) << set << ": " << r.err;
    EXPECT_NE(r.err.find("contradicts the checkpoint"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(named), std::string::npos) << r.err;
  }
}

namespace {
// A state saved by a run of the poured scene, after `change` was made to it
// (a sealed checkpoint: its checksum matches), restored into a fresh scene.
std::string restore_message(void (*change)(ovoid::Simulation&)) {
  using namespace ovoid;
  static PluginRegistry* registry = new PluginRegistry({plugin_dir()});
  const std::string file = scene(temp_dir("ckpt-state"), "600", "600");
  std::stringstream saved;
  {
    auto sim = Simulation::build(read_run_file(file, {}), *registry, RunOptions{});
    sim->initial_forces();
    sim->advance(50);
    change(*sim);
    sim->save(saved);
  }
  auto fresh = Simulation::build(read_run_file(file, {}), *registry, RunOptions{});
  try {
    fresh->restore(saved);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(CheckpointChecks, StateThatNoRunReachesIsRefusedNamingTheParticle) {
  const std::string nan = restore_message([](ovoid::Simulation& s) {
    s.particles_mut().position[3].y = std::numeric_limits<double>::quiet_NaN();
  });
  EXPECT_NE(nan.find("checkpoint particle "), std::string::npos) << nan;
  EXPECT_NE(nan.find("is not finite"), std::string::npos) << nan;
  const std::string far = restore_message([](ovoid::Simulation& s) { s.particles_mut().position[7].x = 1e3; });
  EXPECT_NE(far.find("is outside the domain 0,0,0 .. "), std::string::npos) << far;
  const std::string spin = restore_message([](ovoid::Simulation& s) {
    s.particles_mut().angular_velocity[0].z = std::numeric_limits<double>::infinity();
  });
  EXPECT_NE(spin.find("angular velocity"), std::string::npos) << spin;
  EXPECT_EQ(restore_message([](ovoid::Simulation&) {}), "") << "an untouched state restores";
}

// A length field far past the file's end is refused before anything is
// allocated (it was a bad_alloc, or an allocation of the whole memory).
TEST(CheckpointChecks, ArraySizePastTheEndIsRefusedBeforeAllocating) {
  std::stringstream s;
  ovoid::io::put(s, std::uint64_t{1} << 40);  // 2^40 doubles
  s << "a few bytes";
  std::vector<double> v;
  try {
    ovoid::io::get(s, v);
    FAIL() << "read " << v.size() << " values";
  } catch (const ovoid::DamagedCheckpoint& e) {
    EXPECT_NE(std::string(e.what()).find("more than the 11 bytes left"), std::string::npos) << e.what();
  }
  EXPECT_EQ(v.capacity(), 0u);
}
