// Run files: INI read with Boost.Program_options in two passes.
//   pass 1 (read_run_file): every [section] key = value, unregistered, plus
//          --set overrides; tells which plugins the file names.
//   pass 2 (validate): each section against the kernel's and the named
//          plugin's declarations; unknown sections/keys, bad values
//          and missing required keys are InputErrors naming file, section, key,
//          what is accepted, and the nearest valid name.
#pragma once
#include <map>
#include <string>
#include <vector>

#include "ovoid/errors.hpp"
#include "ovoid/params.hpp"

namespace ovoid {

struct RawSection {
  std::string name;
  std::map<std::string, std::string> values;
  std::map<std::string, std::string> origin;  // key -> "file" or "--set"
};

struct RawRunFile {
  std::string path;       // as given
  std::string directory;  // folder of the run file: relative paths resolve against it
  std::vector<std::string> order;  // sections in file order
  std::map<std::string, RawSection> sections;

  const RawSection* find(const std::string& section) const;
  // Value of section.key or fallback when absent.
  std::string get(const std::string& section, const std::string& key,
                  const std::string& fallback = "") const;
  std::vector<std::string> sections_with_prefix(const std::string& prefix) const;  // "type." ...
  std::string where(const std::string& section, const std::string& key = "") const;
};

// Pass 1. overrides: "section.key=value" strings from --set.
RawRunFile read_run_file(const std::string& path, const std::vector<std::string>& overrides);
// Applies overrides to an already-read file (used by `ovoid study`).
void apply_overrides(RawRunFile& file, const std::vector<std::string>& overrides);

// Pass 2 for one section: checks keys and values against specs, returns the
// validated set. `what` is a short label for messages (e.g. "the ergun drag law").
ParamSet validate_section(const RawRunFile& file, const std::string& section,
                          const ParamSpecs& specs, const std::string& what);

// Every section of the file is one the scene validated (section -> specs) and
// every key one of its section's; catches anything the per-section checks did
// not. Linear in the size of the file.
void check_all_validated(const RawRunFile& file, const std::map<std::string, ParamSpecs>& schema);

}  // namespace ovoid
