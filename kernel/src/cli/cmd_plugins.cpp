// ovoid plugins / ovoid describe.
#include <iomanip>
#include <iostream>

#include <boost/filesystem.hpp>
#include <nlohmann/json.hpp>

#include "cli/options.hpp"
#include "core/text.hpp"
#include "plugins/registry.hpp"
#include "sim/kernel_sections.hpp"

namespace ovoid::cli {

namespace {
nlohmann::ordered_json spec_json(const ParamSpec& s) {
  nlohmann::ordered_json j;
  j["name"] = s.name;
  j["type"] = to_string(s.type);
  j["default"] = s.default_value;
  j["unit"] = s.unit;
  j["required"] = s.required;
  j["accepted"] = accepted_values(s);
  if (!s.choices.empty()) j["choices"] = s.choices;
  if (std::isfinite(s.min)) j["min"] = s.min;
  if (std::isfinite(s.max)) j["max"] = s.max;
  j["doc"] = s.doc;
  return j;
}

void print_specs(const std::string& title, const ParamSpecs& specs) {
  std::cout << title << "\n";
  for (const auto& s : specs) {
    std::cout << "  " << std::left << std::setw(22) << s.name << " " << std::setw(10) << to_string(s.type)
              << " default " << std::setw(10) << (s.required ? "(required)" : s.default_value.empty() ? "-" : s.default_value)
              << " unit " << std::setw(8) << (s.unit.empty() ? "-" : s.unit) << " " << accepted_values(s) << "\n"
              << "  " << std::string(22, ' ') << " " << s.doc << "\n";
  }
}

// A contact model's material keys: where each is accepted and how pairs mix it.
void print_material(const MaterialKeys& keys) {
  std::cout << "material keys (in [type.NAME]; for walls in [walls] and [wall.NAME], where a key not "
               "given takes the touching particle's value):\n";
  for (const auto& k : keys) {
    const std::string where = k.for_types && k.for_walls ? "types, walls" : k.for_types ? "types" : "walls";
    std::cout << "  " << std::left << std::setw(22) << k.spec.name << " " << std::setw(10) << to_string(k.spec.type)
              << " default " << std::setw(10) << (k.spec.default_value.empty() ? "-" : k.spec.default_value)
              << " unit " << std::setw(8) << (k.spec.unit.empty() ? "-" : k.spec.unit) << " "
              << accepted_values(k.spec) << "\n"
              << "  " << std::string(22, ' ') << " " << k.spec.doc << " [" << where << "]\n"
              << "  " << std::string(22, ' ') << " mixing: " << k.mixing << "\n";
  }
}

std::vector<std::pair<std::string, ParamSpecs>> kernel_sections() {
  return {{"[run]", sections::run()},           {"[domain]", sections::domain()},
          {"[gas]", sections::gas()},           {"[type.NAME]", sections::type()},
          {"[insert.NAME]", sections::insert()}, {"[particle.NAME]", sections::particle()},
          {"[contact]", sections::contact()},   {"[fluid]", sections::fluid()},
          {"[drag]", sections::drag()},         {"[output.LABEL]", sections::output()},
          {"[plane.NAME]", sections::plane()}, {"[cylinder.NAME]", sections::cylinder()},
          {"[study]", sections::study()}};
}
}  // namespace

int cmd_plugins(const Args& args) {
  bool json = false;
  std::vector<std::string> paths;
  po::options_description desc("ovoid plugins [--json] [--plugin-path DIR]");
  desc.add_options()("help,h", "describe this command")("json", po::bool_switch(&json), "JSON output")
      ("plugin-path", po::value(&paths)->composing(), "folder to search first (repeatable)");
  po::variables_map vm;
  bool help = false;
  if (!parse_args(args, desc, {}, vm, "Lists every plugin found on the search path.", help)) return 2;
  if (help) return 0;
  PluginRegistry registry(PluginRegistry::search_path(paths));
  registry.load_all();
  if (json) {
    nlohmann::ordered_json j;
    j["search_path"] = registry.search_dirs();
    j["plugins"] = nlohmann::ordered_json::array();
    for (const auto* e : registry.entries())
      j["plugins"].push_back({{"kind", e->kind}, {"name", e->name}, {"version", e->version},
                              {"summary", e->summary}, {"file", e->file}});
    j["refused"] = registry.problems();
    std::cout << j.dump(2) << "\n";
    return 0;
  }
  std::cout << "search path: " << join(registry.search_dirs(), ":") << "\n";
  for (const auto* e : registry.entries())
    std::cout << std::left << std::setw(8) << e->kind << " " << std::setw(20) << e->name << " " << std::setw(6)
              << e->version << " " << e->summary << "\n" << std::string(9, ' ') << e->file << "\n";
  for (const auto& p : registry.problems()) std::cerr << "refused: " << p << "\n";
  return 0;
}

int cmd_describe(const Args& args) {
  bool json = false;
  std::string name;
  std::vector<std::string> paths;
  po::options_description desc("ovoid describe NAME [--json] [--plugin-path DIR]");
  desc.add_options()("help,h", "describe this command")("name", po::value(&name), "plugin name, or 'kernel'")
      ("json", po::bool_switch(&json), "JSON output")
      ("plugin-path", po::value(&paths)->composing(), "folder to search first (repeatable)");
  po::positional_options_description pos;
  pos.add("name", 1);
  po::variables_map vm;
  bool help = false;
  if (!parse_args(args, desc, pos, vm, "Lists a plugin's parameters, or the kernel's run-file sections.", help))
    return 2;
  if (help) return 0;
  if (name.empty()) { std::cerr << "ovoid describe: give a plugin name or 'kernel'\n"; return 2; }
  if (name == "kernel") {
    if (json) {
      nlohmann::ordered_json j;
      for (const auto& [title, specs] : kernel_sections())
        for (const auto& s : specs) j[title].push_back(spec_json(s));
      std::cout << j.dump(2) << "\n";
    } else {
      for (const auto& [title, specs] : kernel_sections()) print_specs(title, specs);
      std::cout << "[type.NAME] also takes the contact model's material keys, and [walls] (every wall) and "
                   "[wall.NAME] (one box face, plane or cylinder) its wall keys: ovoid describe MODEL lists them\n";
    }
    return 0;
  }
  PluginRegistry registry(PluginRegistry::search_path(paths));
  try {
    const PluginEntry& e = registry.require_any(name, "ovoid describe " + name);
    if (json) {
      nlohmann::ordered_json j{{"kind", e.kind}, {"name", e.name}, {"version", e.version},
                               {"summary", e.summary}, {"file", e.file}};
      j["parameters"] = nlohmann::ordered_json::array();
      for (const auto& s : e.params) j["parameters"].push_back(spec_json(s));
      if (!e.material.empty()) {
        j["material"] = nlohmann::ordered_json::array();
        for (const auto& k : e.material) {
          nlohmann::ordered_json m = spec_json(k.spec);
          m["mixing"] = k.mixing;
          m["types"] = k.for_types;
          m["walls"] = k.for_walls;
          j["material"].push_back(m);
        }
      }
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << e.kind << " plugin " << e.name << " " << e.version << ": " << e.summary << "\n" << e.file << "\n";
      const std::string section = e.kind == "output" ? "[output.LABEL]" : "[" + e.kind + "]";
      print_specs("parameters (in " + section + "):", e.params);
      if (!e.material.empty()) print_material(e.material);
    }
  } catch (const InputError& err) {
    std::cerr << echo(err.what(), 4000) << "\n";  // the name as given, escaped
    return 2;
  }
  return 0;
}

}  // namespace ovoid::cli
