// Helpers of the restart tests: the poured scene they run, checkpoint names
// and a run started in a child process (to be killed).
#pragma once
#include <algorithm>
#include <cstdio>
#include <string>

#include <boost/filesystem.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "ovoid_testing.hpp"

namespace ovoid::testing {

// 80 prolate ellipsoids poured with random orientations and velocities: many
// contacts, wall contacts and neighbour rebuilds before step 600.
inline std::string scene(const std::string& dir, const std::string& steps, const std::string& interval) {
  return write_file(dir + "/pour.ini", R"([run]
dt = 2e-5
steps = )" + steps + R"(
seed = 5
[domain]
lo = 0,0,0
hi = 0.03,0.03,0.06
walls = x-,x+,y-,y+,z-
[type.grain]
semi_axes = 0.003,0.0015,0.0015
density = 1000
youngs_modulus = 1e7
rolling_friction_dv = 0.01
[insert.pour]
type = grain
count = 80
region_lo = 0,0,0
region_hi = 0.03,0.03,0.06
velocity_spread = 0.2
[contact]
model = hertz-mindlin
[output.checkpoint]
interval = )" + interval + "\n");
}

// Newest complete checkpoint in a folder ("" if none).
inline std::string newest_checkpoint(const std::string& out) {
  namespace fs = boost::filesystem;
  std::string best;
  boost::system::error_code ec;
  for (fs::directory_iterator it(out, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string p = it->path().string();
    if (it->path().extension() == ".ovoid" && p > best) best = p;
  }
  return best;
}

inline std::string checkpoint_at(const std::string& out, int step) {
  char name[64];
  std::snprintf(name, sizeof name, "/checkpoint-%09d.ovoid", step);
  return out + name;
}

// The step in a checkpoint's file name.
inline int checkpoint_step(const std::string& path) {
  return std::stoi(boost::filesystem::path(path).stem().string().substr(11));
}

// Starts `ovoid run FILE --out OUT --quiet` in a child process.
inline pid_t start_run(const std::string& file, const std::string& out) {
  const pid_t pid = fork();
  if (pid == 0) {
    const std::string bin = ovoid_binary();
    if (!std::freopen("/dev/null", "w", stdout) || !std::freopen("/dev/null", "w", stderr)) _exit(127);
    execl(bin.c_str(), bin.c_str(), "run", file.c_str(), "--out", out.c_str(), "--quiet", static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

// A checkpoint of an older format made from one of this build's. Format 5
// is the magic (8 bytes), the format (u32), the body's size and checksum (two
// u64), then the body: the scene it belongs to (gravity, lo, hi: 72 bytes;
// periodic flags: 3; walls, particles, seed: 24), then what format 4 held
// after its format field. Format 3 is format 4 without the writer states (in
// a scene without any, a count of 0: the last 8 bytes).
inline std::string older_format(const std::string& current, char format) {
  const std::size_t body = 8 + 4 + 8 + 8, scene = 72 + 3 + 24;
  std::string old = current.substr(0, 12) + current.substr(body + scene);
  old[8] = format;  // little-endian u32 after the magic
  if (format == 3) old.resize(old.size() - 8);
  return old;
}

inline std::size_t lines_in(const std::string& path) {
  boost::system::error_code ec;
  if (!boost::filesystem::exists(path, ec)) return 0;
  const std::string text = read_file(path);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

}  // namespace ovoid::testing
