// What a careless or hostile setting around a run cannot do: make ovoid load
// a library from the folder it is run in, write through a link planted in
// its output folder, write outside out/ for an odd run-file name, or start
// more threads than the machine can carry.
#include <gtest/gtest.h>

#include <cstdio>
#include <memory>
#include <sstream>

#include <boost/filesystem.hpp>

#include "ovoid/errors.hpp"
#include "ovoid/files.hpp"
#include "ovoid_testing.hpp"

using namespace ovoid::testing;
namespace fs = boost::filesystem;

namespace {
const std::string kScene = two_glass_spheres();

// The output of a command (no shell: the words are the arguments' own).
std::string command_output(const std::string& command) {
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::string text;
  if (!pipe) return text;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe.get())) text += buffer;
  return text;
}

// The RUNPATH and RPATH entries of an ELF file, from readelf -d.
std::vector<std::string> search_paths(const std::string& file) {
  std::vector<std::string> entries;
  std::istringstream lines(command_output("readelf -d '" + file + "'"));
  for (std::string line; std::getline(lines, line);) {
    if (line.find("(RUNPATH)") == std::string::npos && line.find("(RPATH)") == std::string::npos) continue;
    const auto open = line.find('['), close = line.rfind(']');
    if (open == std::string::npos || close == std::string::npos) continue;
    std::string list = line.substr(open + 1, close - open - 1);
    std::size_t begin = 0;
    for (;;) {
      const auto colon = list.find(':', begin);
      entries.push_back(list.substr(begin, colon - begin));
      if (colon == std::string::npos) break;
      begin = colon + 1;
    }
  }
  return entries;
}

std::vector<std::string> built_binaries() {
  std::vector<std::string> files = {ovoid_binary()};
  const fs::path lib = fs::path(plugin_dir()).parent_path().parent_path();
  for (const auto& dir : {lib, fs::path(plugin_dir())})
    for (fs::directory_iterator it(dir), end; it != end; ++it)
      if (fs::is_regular_file(it->path()) && it->path().string().find(".so") != std::string::npos)
        files.push_back(it->path().string());
  return files;
}
}  // namespace

// An empty entry, or one not anchored at / or $ORIGIN, is searched relative
// to the folder the user runs ovoid from.
TEST(CliSafety, NoBinarySearchesTheCurrentFolderForLibraries) {
  ASSERT_NE(command_output("readelf --version"), "") << "readelf is needed";
  const auto files = built_binaries();
  ASSERT_GT(files.size(), 5u);
  for (const auto& f : files)
    for (const auto& e : search_paths(f))
      EXPECT_TRUE(!e.empty() && (e[0] == '/' || e.rfind("$ORIGIN", 0) == 0))
          << f << " has the search path entry '" << e << "'";
}

TEST(CliSafety, LibraryPlantedInTheCurrentFolderIsNotLoaded) {
  const std::string here = temp_dir("planted");
  // not a library: a loader that looked here would stop ovoid from starting
  for (const char* name : {"libfmt.so.9", "libspdlog.so.1.10", "libovoid.so.0", "libgomp.so.1"})
    write_file(here + "/" + name, "planted, not a library\n");
  const auto r = run_ovoid({"--version"}, {}, here);
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ovoid "), std::string::npos) << r.out;
}

// Links planted under the names the writers create (and their temporary
// names) point at files outside the output folder: none of those changes,
// and the run's files are its own.
TEST(CliSafety, PlantedLinksInTheOutputFolderAreNeverFollowed) {
  const std::string root = temp_dir("links");
  const std::string out = root + "/out";
  fs::create_directories(out);
  const std::vector<std::string> names = {"summary.json",     "summary.json.tmp", "series.csv",
                                          "particles.pvd.tmp", "particles.pvd",   "particles_000000000.vtp.tmp",
                                          "checkpoint-000001000.ovoid.tmp"};
  for (std::size_t k = 0; k < names.size(); ++k) {
    const std::string victim = write_file(root + "/victim" + std::to_string(k), "precious\n");
    fs::create_symlink(victim, out + "/" + names[k]);
  }
  const std::string run_file = write_file(root + "/scene.ini", std::string(kScene) +
                                                                   "[output.series]\ninterval = 100\n"
                                                                   "[output.vtk]\ninterval = 500\n"
                                                                   "[output.checkpoint]\ninterval = 500\n");
  const auto r = run_ovoid({"run", run_file, "--out", out, "--quiet", "--force"});
  EXPECT_EQ(r.status, 0) << r.err;
  for (std::size_t k = 0; k < names.size(); ++k)
    EXPECT_EQ(read_file(root + "/victim" + std::to_string(k)), "precious\n") << "written through " << names[k];
  for (const char* made : {"summary.json", "series.csv", "particles.pvd", "checkpoint-000001000.ovoid"}) {
    EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(out + "/" + made))) << made << " is not a file of its own";
    EXPECT_GT(fs::file_size(out + "/" + made), 10u) << made;
  }
}

TEST(CliSafety, AppendingThroughALinkIsRefusedNamingIt) {
  const std::string dir = temp_dir("append");
  const std::string victim = write_file(dir + "/victim", "precious\n");
  fs::create_symlink(victim, dir + "/series.csv");
  try {
    std::FILE* f = ovoid::append_output_file(dir + "/series.csv");
    std::fclose(f);
    FAIL() << "appended through a link";
  } catch (const ovoid::RunError& e) {
    EXPECT_NE(std::string(e.what()).find("series.csv: it is a symbolic link"), std::string::npos) << e.what();
  }
  std::FILE* f = ovoid::create_output_file(dir + "/series.csv");  // replaces the link
  std::fputs("new\n", f);
  std::fclose(f);
  EXPECT_EQ(read_file(victim), "precious\n");
  EXPECT_EQ(read_file(dir + "/series.csv"), "new\n");
}

// With no --out the folder is out/<run name>; a name of dots or a hidden one
// must not make that the current folder, out/ itself or a hidden folder.
TEST(CliSafety, OddRunFileNamesGetASafeFolderUnderOut) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"...ini", "out/run"}, {".ini", "out/ini"}, {".x.ini", "out/x"}, {"..ini", "out/run"}};
  for (const auto& [name, folder] : cases) {
    const std::string here = temp_dir("names");
    write_file(here + "/" + name, kScene);
    const auto r = run_ovoid({"run", name, "--quiet", "--force"}, {}, here);
    EXPECT_EQ(r.status, 0) << name << ": " << r.err;
    EXPECT_TRUE(fs::is_regular_file(here + "/" + folder + "/summary.json")) << name << " -> " << folder;
    EXPECT_FALSE(fs::exists(here + "/summary.json")) << name << " wrote into the current folder";
    EXPECT_FALSE(fs::exists(here + "/out/summary.json")) << name << " wrote into out/ itself";
  }
}

TEST(CliSafety, ThreadCountsFarAboveTheCpusAreRefused) {
  const std::string dir = temp_dir("threads");
  const std::string run_file = write_file(dir + "/scene.ini", kScene);
  for (const char* command : {"run", "study"}) {
    std::vector<std::string> args = {command, run_file, "--threads", "1000", "--out", dir + "/" + command};
    if (std::string(command) == "study") args.insert(args.end(), {"--vary", "run.dt=2e-6,1e-6"});
    const auto r = run_ovoid(args);
    EXPECT_EQ(r.status, 2) << command << ": " << r.err;
    EXPECT_NE(r.err.find("--threads 1000 threads: accepted are 1 to "), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir + "/" + command)) << "nothing is written for a refused command";
  }
  const auto zero = run_ovoid({"run", run_file, "--threads", "0", "--out", dir + "/zero"});
  EXPECT_EQ(zero.status, 2) << zero.err;
  const auto two = run_ovoid({"run", run_file, "--threads", "2", "--out", dir + "/two", "--quiet"});
  EXPECT_EQ(two.status, 0) << two.err;  // as many as the smallest machine has is always accepted
}
