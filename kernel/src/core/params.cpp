#include "ovoid/params.hpp"

#include <cerrno>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "core/text.hpp"

namespace ovoid {

const char* to_string(ParamType t) {
  switch (t) {
    case ParamType::real: return "real";
    case ParamType::integer: return "integer";
    case ParamType::boolean: return "boolean";
    case ParamType::text: return "text";
    case ParamType::choice: return "choice";
    case ParamType::vec3: return "vec3";
    case ParamType::real_list: return "real list";
    case ParamType::path: return "path";
  }
  return "?";
}

namespace {
ParamBuilder make(std::string name, ParamType type, std::string def, std::string unit,
                  std::string doc) {
  ParamBuilder b;
  b.spec.name = std::move(name);
  b.spec.type = type;
  b.spec.default_value = std::move(def);
  b.spec.unit = std::move(unit);
  b.spec.doc = std::move(doc);
  return b;
}

std::string range_text(const ParamSpec& s) {
  std::ostringstream o;
  const bool lo = std::isfinite(s.min), hi = std::isfinite(s.max);
  if (lo && hi) o << (s.min_exclusive ? "(" : "[") << s.min << ", " << s.max << "]";
  else if (lo) o << (s.min_exclusive ? "> " : ">= ") << s.min;
  else if (hi) o << "<= " << s.max;
  return o.str();
}

std::string check_number(const ParamSpec& s, double v) {
  if (!std::isfinite(v)) return "a finite number";
  const bool below = s.min_exclusive ? !(v > s.min) : v < s.min;
  if (below || v > s.max) return "a number in " + range_text(s);
  return "";
}
}  // namespace

ParamBuilder real(std::string n, std::string d, std::string u, std::string doc) {
  return make(std::move(n), ParamType::real, std::move(d), std::move(u), std::move(doc));
}
ParamBuilder integer(std::string n, std::string d, std::string doc) {
  return make(std::move(n), ParamType::integer, std::move(d), "-", std::move(doc));
}
ParamBuilder boolean(std::string n, std::string d, std::string doc) {
  return make(std::move(n), ParamType::boolean, std::move(d), "", std::move(doc));
}
ParamBuilder text(std::string n, std::string d, std::string doc) {
  return make(std::move(n), ParamType::text, std::move(d), "", std::move(doc));
}
ParamBuilder choice(std::string n, std::string d, std::vector<std::string> c, std::string doc) {
  auto b = make(std::move(n), ParamType::choice, std::move(d), "", std::move(doc));
  b.spec.choices = std::move(c);
  return b;
}
ParamBuilder vec3(std::string n, std::string d, std::string u, std::string doc) {
  return make(std::move(n), ParamType::vec3, std::move(d), std::move(u), std::move(doc));
}
ParamBuilder path(std::string n, std::string d, std::string doc) {
  return make(std::move(n), ParamType::path, std::move(d), "", std::move(doc));
}
ParamBuilder real_list(std::string n, std::string d, std::string u, std::string doc) {
  return make(std::move(n), ParamType::real_list, std::move(d), std::move(u), std::move(doc));
}

std::string accepted_values(const ParamSpec& s) {
  const std::string r = range_text(s);
  switch (s.type) {
    case ParamType::real:
      return std::string("a real number") + (r.empty() ? "" : " in " + r) +
             (s.allow_auto ? " or 'auto'" : "") + (s.unit.empty() || s.unit == "-" ? "" : " (" + s.unit + ")");
    case ParamType::integer: return "an integer" + (r.empty() ? "" : " in " + r);
    case ParamType::boolean: return "true or false";
    case ParamType::text: return "text";
    case ParamType::choice: return "one of " + join(s.choices, ", ");
    case ParamType::vec3: return "three comma-separated numbers x,y,z" + (r.empty() ? "" : " each in " + r);
    case ParamType::real_list: return "comma-separated numbers" + (r.empty() ? "" : " each in " + r);
    case ParamType::path: return "a file path (relative to the run file's folder)";
  }
  return "";
}

std::string check_value(const ParamSpec& s, const std::string& raw) {
  const std::string v = trim(raw);
  double x = 0;
  switch (s.type) {
    case ParamType::real:
      if (s.allow_auto && v == "auto") return "";
      if (!parse_double(v, x)) return accepted_values(s);
      return check_number(s, x).empty() ? "" : accepted_values(s);
    case ParamType::integer: {
      long long n = 0;
      if (!parse_int(v, n)) return accepted_values(s);
      return check_number(s, static_cast<double>(n)).empty() ? "" : accepted_values(s);
    }
    case ParamType::boolean: {
      bool b = false;
      return parse_bool(v, b) ? "" : accepted_values(s);
    }
    case ParamType::text: return "";
    case ParamType::path: return v.empty() ? accepted_values(s) : "";
    case ParamType::choice:
      for (const auto& c : s.choices)
        if (c == v) return "";
      return accepted_values(s);
    case ParamType::vec3:
    case ParamType::real_list: {
      std::vector<double> xs;
      if (!parse_doubles(v, xs)) return accepted_values(s);
      if (s.type == ParamType::vec3 && xs.size() != 3) return accepted_values(s);
      if (s.type == ParamType::real_list && xs.empty()) return accepted_values(s);
      for (double e : xs)
        if (!check_number(s, e).empty()) return accepted_values(s);
      return "";
    }
  }
  return "";
}

ParamSet::ParamSet(std::string section, ParamSpecs specs, std::map<std::string, std::string> values)
    : section_(std::move(section)), specs_(std::move(specs)), values_(std::move(values)) {
  for (const auto& s : specs_)
    if (!values_.count(s.name) && (!s.default_value.empty() || s.type == ParamType::text || s.type == ParamType::path))
      values_[s.name] = s.default_value;  // text may default to empty
}

bool ParamSet::has(const std::string& name) const { return values_.count(name) != 0; }

const std::string& ParamSet::raw(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end())
    throw std::invalid_argument("[" + section_ + "] " + name + ": no value and no default");
  return it->second;
}

bool ParamSet::is_auto(const std::string& name) const { return has(name) && trim(raw(name)) == "auto"; }

double ParamSet::real(const std::string& name) const {
  double x = 0;
  if (!parse_double(trim(raw(name)), x))
    throw std::invalid_argument("[" + section_ + "] " + name + " is not a number");
  return x;
}
std::int64_t ParamSet::integer(const std::string& name) const {
  long long n = 0;
  if (!parse_int(trim(raw(name)), n))
    throw std::invalid_argument("[" + section_ + "] " + name + " is not an integer");
  return n;
}
bool ParamSet::boolean(const std::string& name) const {
  bool b = false;
  parse_bool(trim(raw(name)), b);
  return b;
}
const std::string& ParamSet::text(const std::string& name) const { return raw(name); }
Vec3 ParamSet::vec3(const std::string& name) const {
  std::vector<double> xs;
  parse_doubles(raw(name), xs);
  if (xs.size() != 3) throw std::invalid_argument("[" + section_ + "] " + name + " is not x,y,z");
  return {xs[0], xs[1], xs[2]};
}
std::vector<double> ParamSet::real_list(const std::string& name) const {
  std::vector<double> xs;
  parse_doubles(raw(name), xs);
  return xs;
}

}  // namespace ovoid
