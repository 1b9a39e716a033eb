// Parameter declarations: each kernel section and each plugin declares its
// parameters once (name, type, default, unit, range, one-line doc). Run-file
// validation, `ovoid describe` and the docs are all made from this one list.
#pragma once
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "ovoid/vec3.hpp"

namespace ovoid {

enum class ParamType { real, integer, boolean, text, choice, vec3, real_list, path };

const char* to_string(ParamType t);

struct ParamSpec {
  std::string name;
  ParamType type = ParamType::real;
  std::string default_value;  // empty and !required: the parameter is optional
  std::string unit;           // SI unit, "-" for dimensionless, "" where none applies
  double min = -std::numeric_limits<double>::infinity();  // inclusive bounds
  double max = std::numeric_limits<double>::infinity();   // (each component)
  std::vector<std::string> choices;                      // for ParamType::choice
  std::string doc;
  bool required = false;
  bool min_exclusive = false;  // true: value must be > min, not >= min
  bool allow_auto = false;     // the literal "auto" is accepted (real only)
};

// Fluent builder so a declaration reads as one line per parameter:
//   specs.add(real("a", "150", "-", "Ergun viscous constant").range(0, 1e4));
struct ParamBuilder {
  ParamSpec spec;
  ParamBuilder& range(double lo, double hi) { spec.min = lo; spec.max = hi; return *this; }
  ParamBuilder& positive() { spec.min = 0; spec.min_exclusive = true; return *this; }
  ParamBuilder& at_least(double lo) { spec.min = lo; return *this; }
  ParamBuilder& excluding_min() { spec.min_exclusive = true; return *this; }  // (min, max]
  ParamBuilder& required() { spec.required = true; return *this; }
  ParamBuilder& allow_auto() { spec.allow_auto = true; return *this; }
  operator ParamSpec() const { return spec; }  // NOLINT: builder converts implicitly
};
ParamBuilder real(std::string name, std::string def, std::string unit, std::string doc);
ParamBuilder integer(std::string name, std::string def, std::string doc);
ParamBuilder boolean(std::string name, std::string def, std::string doc);
ParamBuilder text(std::string name, std::string def, std::string doc);
ParamBuilder choice(std::string name, std::string def, std::vector<std::string> choices,
                    std::string doc);
ParamBuilder vec3(std::string name, std::string def, std::string unit, std::string doc);
ParamBuilder real_list(std::string name, std::string def, std::string unit, std::string doc);
// A file path: a relative path in a run file is resolved against the run
// file's folder, so a scene works from any current directory.
ParamBuilder path(std::string name, std::string def, std::string doc);

using ParamSpecs = std::vector<ParamSpec>;

// A material key of a contact model: a value it reads per particle type
// ([type.NAME]) and per wall ([walls], [wall.FACE]), with its one bound
// (spec.min, spec.max) and how a pair mixes it. A wall key never has a
// default: a wall that does not give it has the touching particle's value.
struct MaterialKey {
  ParamSpec spec;
  std::string mixing;      // how two types mix it, and how a wall's value enters (ovoid describe)
  bool for_types = true;   // accepted in [type.NAME]
  bool for_walls = true;   // accepted in [walls] and [wall.FACE]
};
using MaterialKeys = std::vector<MaterialKey>;

// Validated values of one section. Only built by the kernel's validator, so a
// getter never sees a malformed value; asking for an undeclared name throws.
class ParamSet {
 public:
  ParamSet() = default;
  ParamSet(std::string section, ParamSpecs specs, std::map<std::string, std::string> values);

  const std::string& section() const { return section_; }
  bool has(const std::string& name) const;  // given, or has a default
  bool is_auto(const std::string& name) const;
  double real(const std::string& name) const;
  std::int64_t integer(const std::string& name) const;
  bool boolean(const std::string& name) const;
  const std::string& text(const std::string& name) const;  // text, choice and path
  Vec3 vec3(const std::string& name) const;
  std::vector<double> real_list(const std::string& name) const;
  const std::map<std::string, std::string>& values() const { return values_; }
  const ParamSpecs& specs() const { return specs_; }

 private:
  const std::string& raw(const std::string& name) const;
  std::string section_;
  ParamSpecs specs_;
  std::map<std::string, std::string> values_;  // with defaults filled in
};

// Checks one raw value against its spec; returns "" when accepted, otherwise a
// sentence saying what is accepted (used by the run-file validator).
std::string check_value(const ParamSpec& spec, const std::string& value);

}  // namespace ovoid
