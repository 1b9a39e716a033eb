#include "runfile/runfile.hpp"

#include <fstream>
#include <iterator>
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
  std::string w = echo(path, 400) + " [" + echo(section) + "]";
  if (!key.empty()) {
    w += " " + echo(key);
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
    throw InputError(echo(context) + ": '" + echo(dotted) + "' is not inside a [section]; write it as "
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
      throw InputError("--set " + echo(o) + ": expected section.key=value (e.g. --set run.dt=1e-6)");
    put(f, trim(o.substr(0, eq)), o.substr(eq + 1), "--set", "--set " + o);
  }
}

namespace {
// The file's text, without a UTF-8 byte-order mark at its start (editors on
// some systems write one; it is not part of the first line).
std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(echo(path, 400) + ": cannot be read");
  std::ostringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  if (s.compare(0, 3, "\xEF\xBB\xBF") == 0) s.erase(0, 3);
  return s;
}

// Checks each line's form before Boost.Program_options reads the text, so a
// bad line is named by its number (and quoted cut short, control characters
// escaped) rather than echoed whole.
void check_lines(const std::string& path, const std::string& text) {
  std::size_t begin = 0, number = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    ++number;
    std::string line = text.substr(begin, end - begin);
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    line = trim(line);
    const bool section = line.size() > 2 && line.front() == '[' && line.back() == ']';
    const auto eq = line.find('=');
    if (!line.empty() && !section && (eq == std::string::npos || trim(line.substr(0, eq)).empty()))
      throw InputError(echo(path, 400) + " line " + std::to_string(number) + ": '" + echo(line) +
                       "' is neither a [section] header nor a key = value line (# starts a comment)");
    begin = end + 1;
  }
}
}  // namespace

RawRunFile read_run_file(const std::string& path, const std::vector<std::string>& overrides) {
  RawRunFile f;
  f.path = path;
  boost::system::error_code ec;
  if (!boost::filesystem::is_regular_file(path, ec))
    throw InputError(echo(path, 400) + ": no such run file (give the path of an .ini run file)");
  f.directory = boost::filesystem::absolute(path).parent_path().string();
  const std::string text = read_text(path);
  check_lines(path, text);
  try {
    std::istringstream in(text);
    po::options_description none;
    const auto parsed = po::parse_config_file(in, none, /*allow_unregistered=*/true);
    for (const auto& opt : parsed.options)
      put(f, opt.string_key, opt.value.empty() ? "" : opt.value.front(), "file", path);
  } catch (const po::error& e) {
    throw InputError(echo(path, 400) + ": not a valid run file: " + echo(e.what()) +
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
        throw InputError(file.where(section, echo(key)) + ": unknown key for " + what +
                         (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                         "; accepted keys: " + join(names, ", "));
      }
      if (const std::string bad = check_value(*spec, value); !bad.empty())
        throw InputError(file.where(section, key) + " = " + echo(value) + ": not accepted; expected " + bad +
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

void check_all_validated(const RawRunFile& file, const std::map<std::string, ParamSpecs>& schema) {
  // One pass over the file's keys, each looked up in its section's set of
  // names: linear in the file's size (a strict Boost.Program_options pass
  // over the whole schema searched the options one by one, quadratic in the
  // number of sections).
  for (const auto& name : file.order) {
    const auto it = schema.find(name);
    if (it == schema.end())
      throw InputError(file.where(echo(name)) + ": this scene does not use the section; remove it");
    std::set<std::string> keys;
    for (const auto& s : it->second) keys.insert(s.name);
    for (const auto& [key, value] : file.find(name)->values)
      if (!keys.count(key))
        throw InputError(file.where(echo(name), echo(key)) + ": unknown key; accepted keys: " +
                         join(std::vector<std::string>(keys.begin(), keys.end()), ", "));
  }
}

}  // namespace ovoid
