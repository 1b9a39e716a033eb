// Helpers for ovoid's tests: load a plugin of this build by name, run the
// build's `ovoid` executable, make temporary folders.
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ovoid/params.hpp"
#include "ovoid/plugin.hpp"

namespace ovoid::testing {

using Values = std::map<std::string, std::string>;

// The build's plugin folder, bin/ovoid and source tree (compiled in).
std::string plugin_dir();
std::string ovoid_binary();
std::string source_dir();

// Creates plugin NAME of this build with the given parameter values (strings
// as in a run file; validated like a run file, defaults filled in).
std::unique_ptr<Plugin> make_plugin_any(const std::string& kind, const std::string& name,
                                        const Values& values = {}, PluginContext ctx = {});
template <class T>
std::unique_ptr<T> make_plugin(const std::string& kind, const std::string& name,
                               const Values& values = {}, PluginContext ctx = {}) {
  auto p = make_plugin_any(kind, name, values, std::move(ctx));
  auto* t = dynamic_cast<T*>(p.get());
  if (!t) return nullptr;
  p.release();
  return std::unique_ptr<T>(t);
}

struct CommandResult {
  int status = -1;
  std::string out;  // stdout
  std::string err;  // stderr
};
// Runs bin/ovoid with the arguments (no shell), capturing both streams; in
// the folder `cwd` when one is given.
CommandResult run_ovoid(const std::vector<std::string>& args,
                        const std::map<std::string, std::string>& env = {}, const std::string& cwd = "");

// A fresh empty folder under the system temp dir, removed at process exit.
std::string temp_dir(const std::string& stem);
std::string write_file(const std::string& path, const std::string& text);  // returns path
// A run file of two glass spheres, one resting on the floor and one falling on it (1,000 steps).
std::string two_glass_spheres();
std::string read_file(const std::string& path);

}  // namespace ovoid::testing
