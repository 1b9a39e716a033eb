#include "ovoid_testing.hpp"

#include <array>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <boost/filesystem.hpp>
#include <sys/wait.h>
#include <unistd.h>

#include "plugins/registry.hpp"

namespace fs = boost::filesystem;

namespace ovoid::testing {

std::string plugin_dir() { return OVOID_TEST_PLUGIN_DIR; }
std::string ovoid_binary() { return OVOID_TEST_BINARY; }
std::string source_dir() { return OVOID_TEST_SOURCE_DIR; }

namespace {
PluginRegistry& registry() {
  // Lives for the whole test process: plugin objects must not outlive it.
  static PluginRegistry* r = new PluginRegistry({plugin_dir()});
  return *r;
}

struct TempDirs {
  std::vector<std::string> dirs;
  ~TempDirs() {
    for (const auto& d : dirs) {
      boost::system::error_code ec;
      fs::remove_all(d, ec);
    }
  }
};
TempDirs& temp_dirs() {
  static TempDirs t;
  return t;
}
}  // namespace

std::unique_ptr<Plugin> make_plugin_any(const std::string& kind, const std::string& name, const Values& values,
                                        PluginContext ctx) {
  const PluginEntry& e = registry().require(kind, name, "test");
  for (const auto& [k, v] : values) {
    const ParamSpec* spec = nullptr;
    for (const auto& s : e.params)
      if (s.name == k) spec = &s;
    if (!spec) throw std::invalid_argument("test: plugin " + name + " has no parameter " + k);
    if (const std::string bad = check_value(*spec, v); !bad.empty())
      throw std::invalid_argument("test: " + name + "." + k + " = " + v + ": expected " + bad);
  }
  return registry().create(e, ParamSet(kind, e.params, values), ctx);
}

CommandResult run_ovoid(const std::vector<std::string>& args, const std::map<std::string, std::string>& env,
                        const std::string& cwd) {
  const std::string dir = temp_dir("ovoid-cmd");
  const std::string out = dir + "/out", err = dir + "/err";
  const pid_t pid = fork();
  if (pid == 0) {
    for (const auto& [k, v] : env) setenv(k.c_str(), v.c_str(), 1);
    std::vector<char*> argv;
    const std::string bin = ovoid_binary();
    argv.push_back(const_cast<char*>(bin.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    if (!std::freopen(out.c_str(), "w", stdout) || !std::freopen(err.c_str(), "w", stderr)) _exit(127);
    if (!cwd.empty() && chdir(cwd.c_str()) != 0) _exit(127);
    execv(bin.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  CommandResult r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = read_file(out);
  r.err = read_file(err);
  return r;
}

std::string temp_dir(const std::string& stem) {
  const fs::path p = fs::temp_directory_path() / fs::unique_path(stem + "-%%%%-%%%%-%%%%");
  fs::create_directories(p);
  temp_dirs().dirs.push_back(p.string());
  return p.string();
}

std::string write_file(const std::string& path, const std::string& text) {
  std::ofstream o(path);
  o << text;
  return path;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string two_glass_spheres() {
  return R"([run]
dt = 2e-6
end_time = 0.002
[domain]
lo = 0,0,0
hi = 0.05,0.05,0.05
[type.glass]
semi_axes = 0.002,0.002,0.002
density = 2500
youngs_modulus = 1e8
[particle.one]
type = glass
position = 0.025,0.025,0.0021
[particle.two]
type = glass
position = 0.025,0.025,0.0065
[contact]
model = hertz-mindlin
)";
}

}  // namespace ovoid::testing
