#include "runfile/runfile.hpp"

#include <fstream>
#include <set>
#include <sstream>

#include <boost/filesystem.hpp>
#include <boost/program_options.hpp>

#include "core/text.hpp"

namespace po = boost::program_options;

namespace ovoid {

const RawSection* RawRunFile::find(const std::string& section) const {
  auto it = sections.find(section);
  return it == sections.end() ? nullptr : &it->second;
}

std::string RawRunFile::get(const std::string& section, const std::string& key,
                            const std::string& fallback) const {
  if (const RawSection* s = find(section))
    if (auto it = s->values.find(key); it != s->values.end()) return it->second;
  return fallback;
}

std::vector<std::string> RawRunFile::sections_with_prefix(const std::string& prefix) const {
  std::vector<std::string> out;
  for (const auto& name : order)
    if (name.compare(0, prefix.size(), prefix) == 0) out.push_back(name);
  return out;
}

std::string RawRunFile::where(const std::string& section, const std::string& key) const {
  std::string w = path + " [" + section + "]";
  if (!key.empty()) {
    w += " " + key;
    if (const RawSection* s = find(section))
      if (auto it = s->origin.find(key); it != s->origin.end() && it->second == "--set")
        w += " (from --set)";
  }
  return w;
}

namespace {
void put(RawRunFile& f, const std::string& dotted, const std::string& value, const std::string& origin,
         const std::string& context) {
  const auto dot = dotted.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == dotted.size())
    throw InputError(context + ": '" + dotted + "' is not inside a [section]; write it as "
                     "section.key (e.g. run.dt) or put it under a [section] header");
  const std::string section = dotted.substr(0, dot), key = dotted.substr(dot + 1);
  auto [it, fresh] = f.sections.try_emplace(section);
  if (fresh) { it->second.name = section; f.order.push_back(section); }
  RawSection& s = it->second;
  if (origin == "file" && s.values.count(key))
    throw InputError(f.where(section, key) + " is given twice; give each key once");
  s.values[key] = trim(value);
  s.origin[key] = origin;
}
}  // namespace

void apply_overrides(RawRunFile& f, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos)
      throw InputError("--set " + o + ": expected section.key=value (e.g. --set run.dt=1e-6)");
    put(f, trim(o.substr(0, eq)), o.substr(eq + 1), "--set", "--set " + o);
  }
}

RawRunFile read_run_file(const std::string& path, const std::vector<std::string>& overrides) {
  RawRunFile f;
  f.path = path;
  boost::system::error_code ec;
  if (!boost::filesystem::is_regular_file(path, ec))
    throw InputError(path + ": no such run file (give the path of an .ini run file)");
  f.directory = boost::filesystem::absolute(path).parent_path().string();
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot be read");
  try {
    po::options_description none;
    const auto parsed = po::parse_config_file(in, none, /*allow_unregistered=*/true);
    for (const auto& opt : parsed.options)
      put(f, opt.string_key, opt.value.empty() ? "" : opt.value.front(), "file", path);
  } catch (const po::error& e) {
    throw InputError(path + ": not a valid run file: " + e.what() +
                     " (expected [section] headers and key = value lines; # starts a comment)");
  }
  apply_overrides(f, overrides);
  return f;
}

namespace {
std::string resolve(const RawRunFile& file, const std::string& value) {
  const boost::filesystem::path p(trim(value));
  return p.is_absolute() ? p.string() : (boost::filesystem::path(file.directory) / p).lexically_normal().string();
}
}  // namespace

ParamSet validate_section(const RawRunFile& file, const std::string& section, const ParamSpecs& specs,
                          const std::string& what) {
  std::map<std::string, std::string> values;
  std::vector<std::string> names;
  for (const auto& s : specs) names.push_back(s.name);
  if (const RawSection* raw = file.find(section)) {
    for (const auto& [key, value] : raw->values) {
      const ParamSpec* spec = nullptr;
      for (const auto& s : specs)
        if (s.name == key) spec = &s;
      if (!spec) {
        const std::string near = nearest(key, names);
        throw InputError(file.where(section, key) + ": unknown key for " + what +
                         (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                         "; accepted keys: " + join(names, ", "));
      }
      if (const std::string bad = check_value(*spec, value); !bad.empty())
        throw InputError(file.where(section, key) + " = " + value + ": not accepted; expected " + bad +
                         (spec->doc.empty() ? "" : " — " + spec->doc));
      values[key] = spec->type == ParamType::path ? resolve(file, value) : value;
    }
  }
  for (const auto& s : specs)
    if (s.required && !values.count(s.name))
      throw InputError(file.where(section, s.name) + ": missing; " + what + " requires it (" +
                       accepted_values(s) + (s.doc.empty() ? "" : " — " + s.doc) + ")");
  return ParamSet(section, specs, std::move(values));
}

void strict_parse(const RawRunFile& file, const std::map<std::string, ParamSpecs>& schema) {
  po::options_description desc;
  for (const auto& [section, specs] : schema)
    for (const auto& s : specs)
      desc.add_options()((section + "." + s.name).c_str(), po::value<std::string>());
  // Re-read the file text strictly; --set values were checked by validate_section.
  std::ifstream in(file.path);
  try {
    po::variables_map vm;
    po::store(po::parse_config_file(in, desc, /*allow_unregistered=*/false), vm);
  } catch (const po::error& e) {
    throw InputError(file.path + ": " + e.what());
  }
}

}  // namespace ovoid
