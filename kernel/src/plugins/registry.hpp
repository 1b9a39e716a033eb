// Finds, checks and loads plugins. A plugin NAME lives in the file
// ovoid-NAME.so in one of the search folders, in order: --plugin-path
// (repeatable), OVOID_PLUGIN_PATH (colon-separated), then the plugin folder of
// the build or install this executable belongs to (../lib/ovoid/plugins).
// The current directory is never searched implicitly.
//
// Every library opened stays loaded for the life of the process, not of the
// registry: an exception thrown by a plugin carries its vtable and type_info
// out of the library, and a registry local to a command is destroyed while
// that exception unwinds to the command's catch. Objects a plugin created
// must still die before the registry that made them (their entries).
#pragma once
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "ovoid/errors.hpp"
#include "ovoid/params.hpp"
#include "ovoid/plugin.hpp"

namespace ovoid {

struct PluginEntry {
  std::string kind, name, version, summary, file;
  ParamSpecs params;
  const PluginInfo* info = nullptr;
};

class PluginRegistry {
 public:
  explicit PluginRegistry(std::vector<std::string> search_dirs);
  ~PluginRegistry();
  PluginRegistry(const PluginRegistry&) = delete;
  PluginRegistry& operator=(const PluginRegistry&) = delete;

  // --plugin-path dirs, then OVOID_PLUGIN_PATH, then the executable's own.
  static std::vector<std::string> search_path(const std::vector<std::string>& cli_dirs);
  const std::vector<std::string>& search_dirs() const { return dirs_; }

  // Loads every ovoid-*.so found (for `ovoid plugins`); files that are refused
  // are listed in problems() with the reason.
  void load_all();
  const std::vector<std::string>& problems() const { return problems_; }
  std::vector<const PluginEntry*> entries() const;

  // The plugin NAME of the given kind ("contact", "drag", "fluid", "output"),
  // loaded on first use. Throws InputError naming `where` (e.g. "run.ini [drag]
  // model") with what was searched and the nearest valid name.
  const PluginEntry& require(const std::string& kind, const std::string& name,
                             const std::string& where);
  // Any kind (for `ovoid describe NAME`).
  const PluginEntry& require_any(const std::string& name, const std::string& where);

  // Names of all plugins of a kind found on the search path (no loading).
  std::vector<std::string> available(const std::string& kind = "");

  std::unique_ptr<Plugin> create(const PluginEntry& entry, const ParamSet& params,
                                 const PluginContext& ctx);
  template <class T>
  std::unique_ptr<T> create_as(const PluginEntry& entry, const ParamSet& params,
                               const PluginContext& ctx) {
    auto p = create(entry, params, ctx);
    if (auto* t = dynamic_cast<T*>(p.get())) { p.release(); return std::unique_ptr<T>(t); }
    throw InputError("plugin " + entry.name + " (" + entry.file + ") does not implement the " +
                     entry.kind + " interface it claims");
  }

 private:
  const PluginEntry* load_file(const std::string& path, std::string& problem);
  std::vector<std::string> files_named(const std::string& name) const;
  std::vector<std::string> dirs_;
  std::vector<std::string> problems_;
  std::map<std::string, std::unique_ptr<PluginEntry>> by_file_;
};

}  // namespace ovoid
