#include "plugins/registry.hpp"

#include <algorithm>
#include <cstdlib>
#include <mutex>

#include <boost/dll/library_info.hpp>
#include <boost/dll/runtime_symbol_info.hpp>
#include <boost/dll/shared_library.hpp>
#include <boost/filesystem.hpp>

#include <spdlog/spdlog.h>

#include "core/text.hpp"

namespace fs = boost::filesystem;

namespace ovoid {

namespace {
const char* const kPrefix = "ovoid-";
const char* const kSuffix = ".so";

std::string plugin_name_of(const fs::path& file) {
  const std::string f = file.filename().string();
  const std::string pre = kPrefix, suf = kSuffix;
  if (f.size() <= pre.size() + suf.size() || f.compare(0, pre.size(), pre) != 0 ||
      f.compare(f.size() - suf.size(), suf.size(), suf) != 0)
    return "";
  return f.substr(pre.size(), f.size() - pre.size() - suf.size());
}

// Reads the file's section names without loading the library: a file that
// is not an ovoid plugin, or whose name is not the one its plugin declares
// (OVOID_PLUGIN writes it as a section "ovoid.name.NAME"), is refused before
// any of its code runs. Section names, not symbols: boost::dll's symbol
// listing takes the names from the last string table of the file, which is
// not always the symbols' (seen in a sanitizer build).
std::string check_exports(const std::string& path) {
  try {
    const std::string name_section = "ovoid.name.", expected = plugin_name_of(path);
    std::string declared;
    bool exports = false;
    for (const auto& section : boost::dll::library_info(path, /*throw_if_not_native=*/true).sections()) {
      if (section.compare(0, name_section.size(), name_section) == 0) declared = section.substr(name_section.size());
      exports = exports || section == "ovoid";
    }
    if (declared.empty() || !exports)
      return path + " is not an ovoid plugin: it has no " +
             std::string(declared.empty() ? "section 'ovoid.name.NAME' naming its plugin" : "section 'ovoid' of exports") +
             " (build it with ovoid_add_plugin and end its source with OVOID_PLUGIN(...); a plugin built "
             "against an older ovoid needs a rebuild)";
    if (declared != expected)
      return path + " declares the name '" + declared + "' but its file says '" + expected +
             "': rename the file to " + kPrefix + declared + kSuffix;
  } catch (const std::exception& e) {
    return path + " cannot be read as a shared library: " + e.what();
  }
  return "";
}
// Every library opened is kept loaded until the process exits, whichever
// registry opened it (registry.hpp says why). Opening a file again only
// raises the loader's count of it.
void keep_loaded(std::unique_ptr<boost::dll::shared_library> lib) {
  static std::mutex guard;
  // never destroyed: not even at exit may a library be unloaded before
  // another static's destructor (or a pending exception) is done with it
  static auto* kept = new std::vector<std::unique_ptr<boost::dll::shared_library>>;
  const std::lock_guard<std::mutex> lock(guard);
  kept->push_back(std::move(lib));
}
}  // namespace

PluginRegistry::PluginRegistry(std::vector<std::string> search_dirs) : dirs_(std::move(search_dirs)) {}
PluginRegistry::~PluginRegistry() = default;

std::vector<std::string> PluginRegistry::search_path(const std::vector<std::string>& cli_dirs) {
  std::vector<std::string> dirs = cli_dirs;
  if (const char* env = std::getenv("OVOID_PLUGIN_PATH"))
    for (const auto& d : split(env, ':'))
      if (!d.empty()) dirs.push_back(d);
  boost::system::error_code ec;
  const fs::path exe = boost::dll::program_location(ec);
  if (!ec) dirs.push_back((exe.parent_path().parent_path() / OVOID_PLUGIN_SUBDIR).string());
  return dirs;
}

std::vector<std::string> PluginRegistry::files_named(const std::string& name) const {
  std::vector<std::string> files;
  for (const auto& d : dirs_) {
    boost::system::error_code ec;
    if (!fs::is_directory(d, ec)) continue;
    for (fs::directory_iterator it(d, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string n = plugin_name_of(it->path());
      if (!n.empty() && (name.empty() || n == name)) files.push_back(it->path().string());
    }
  }
  std::sort(files.begin(), files.end());  // stable order within a folder; folder order kept below
  std::stable_sort(files.begin(), files.end(), [&](const std::string& a, const std::string& b) {
    auto rank = [&](const std::string& f) {
      for (std::size_t k = 0; k < dirs_.size(); ++k)
        if (fs::path(f).parent_path() == fs::path(dirs_[k])) return k;
      return dirs_.size();
    };
    return rank(a) < rank(b);
  });
  return files;
}

const PluginEntry* PluginRegistry::load_file(const std::string& path, std::string& problem) {
  if (auto it = by_file_.find(path); it != by_file_.end()) return it->second.get();
  problem = check_exports(path);
  if (!problem.empty()) return nullptr;
  auto lib = std::make_unique<boost::dll::shared_library>();
  try {
    lib->load(path, boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
  } catch (const std::exception& e) {
    problem = path + " failed to load: " + e.what();
    return nullptr;
  }
  if (!lib->has("ovoid_api_version") || !lib->has("ovoid_plugin")) {
    problem = path + " is not an ovoid plugin: it exports no " +
              std::string(!lib->has("ovoid_api_version") ? "ovoid_api_version" : "ovoid_plugin factory") +
              " (build it with ovoid_add_plugin and end its source with OVOID_PLUGIN(...))";
    keep_loaded(std::move(lib));
    return nullptr;
  }
  const int version = lib->get_alias<const int>("ovoid_api_version");
  if (version != api_version) {
    problem = path + " was built for ovoid plugin API " + std::to_string(version) +
              " but this ovoid has API " + std::to_string(api_version) +
              ": rebuild the plugin against this ovoid's headers";
    keep_loaded(std::move(lib));  // never unload a library we opened
    return nullptr;
  }
  const PluginInfo& info = lib->get_alias<const PluginInfo>("ovoid_plugin");
  auto entry = std::make_unique<PluginEntry>();
  entry->kind = info.kind;
  entry->name = info.name;
  entry->version = info.version;
  entry->summary = info.summary;
  entry->file = path;
  entry->info = &info;
  info.declare(entry->params);
  if (info.declare_material) info.declare_material(entry->material);
  keep_loaded(std::move(lib));
  const PluginEntry* raw = entry.get();
  by_file_[path] = std::move(entry);
  return raw;
}

void PluginRegistry::load_all() {
  problems_.clear();
  for (const auto& f : files_named("")) {
    std::string problem;
    if (!load_file(f, problem)) problems_.push_back(problem);
  }
}

std::vector<const PluginEntry*> PluginRegistry::entries() const {
  std::vector<const PluginEntry*> out;
  for (const auto& [file, e] : by_file_) out.push_back(e.get());
  std::sort(out.begin(), out.end(), [](const PluginEntry* a, const PluginEntry* b) {
    return a->kind != b->kind ? a->kind < b->kind : a->name < b->name;
  });
  return out;
}

std::vector<std::string> PluginRegistry::available(const std::string& kind) {
  std::vector<std::string> names;
  for (const auto& f : files_named("")) {
    if (kind.empty()) { names.push_back(plugin_name_of(f)); continue; }
    std::string problem;
    if (const PluginEntry* e = load_file(f, problem); e && e->kind == kind) names.push_back(e->name);
  }
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

// A file found before the one used but unusable is not silently passed over:
// a folder given with --plugin-path was meant to be used.
const PluginEntry& PluginRegistry::warn_skipped(const std::vector<std::string>& problems, const PluginEntry& used) {
  for (const auto& p : problems)
    if (warned_.insert(p).second) spdlog::warn("plugin skipped: {}; using {}", p, used.file);
  return used;
}

const PluginEntry& PluginRegistry::require_any(const std::string& name, const std::string& where) {
  std::vector<std::string> problems;
  for (const auto& f : files_named(name)) {
    std::string problem;
    if (const PluginEntry* e = load_file(f, problem)) return warn_skipped(problems, *e);
    problems.push_back(problem);
  }
  if (!problems.empty()) throw InputError(where + ": plugin '" + name + "' is unusable: " + join(problems, "; "));
  const auto names = available("");
  const std::string near = nearest(name, names);
  throw InputError(where + ": no plugin named '" + name + "'" +
                   (near.empty() ? "" : " (did you mean '" + near + "'?)") + "; searched " +
                   (dirs_.empty() ? std::string("no folders") : join(dirs_, ", ")) +
                   (names.empty() ? "" : "; available: " + join(names, ", ")));
}

const PluginEntry& PluginRegistry::require(const std::string& kind, const std::string& name,
                                           const std::string& where) {
  std::vector<std::string> problems;
  for (const auto& f : files_named(name)) {
    std::string problem;
    const PluginEntry* e = load_file(f, problem);
    if (e && e->kind == kind) return warn_skipped(problems, *e);
    if (e) problems.push_back("'" + name + "' is a " + e->kind + " plugin, not a " + kind + " plugin");
    else problems.push_back(problem);
  }
  const auto names = available(kind);
  if (!problems.empty())
    throw InputError(where + ": " + join(problems, "; ") +
                     (names.empty() ? "" : "; " + kind + " plugins: " + join(names, ", ")));
  const std::string near = nearest(name, names);
  throw InputError(where + ": no " + kind + " plugin named '" + name + "'" +
                   (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                   (names.empty() ? "" : "; available: " + join(names, ", ")) + "; searched " +
                   (dirs_.empty() ? std::string("no folders") : join(dirs_, ", ")));
}

std::unique_ptr<Plugin> PluginRegistry::create(const PluginEntry& entry, const ParamSet& params,
                                               const PluginContext& ctx) {
  try {
    return std::unique_ptr<Plugin>(entry.info->create(params, ctx));
  } catch (const std::invalid_argument& e) {
    throw InputError("[" + params.section() + "] " + entry.name + ": " + e.what());
  }
}

}  // namespace ovoid
