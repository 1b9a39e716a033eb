#include "sim/materials.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/text.hpp"
#include "ovoid/errors.hpp"

namespace ovoid::materials {

ParamSpecs type_keys(const MaterialKeys& keys) {
  ParamSpecs out;
  for (const auto& k : keys)
    if (k.for_types) out.push_back(k.spec);
  return out;
}

ParamSpecs wall_keys(const MaterialKeys& keys) {
  ParamSpecs out;
  for (const auto& k : keys) {
    if (!k.for_walls) continue;
    ParamSpec s = k.spec;
    s.default_value.clear();  // not given: the touching particle's value
    s.required = false;
    s.doc += s.type == ParamType::boolean ? " (not given: false)" : " (not given: the touching particle's)";
    out.push_back(s);
  }
  return out;
}

ParamSet model_part(const ParamSet& type_section, const MaterialKeys& keys) {
  const ParamSpecs specs = type_keys(keys);
  std::map<std::string, std::string> values;
  for (const auto& s : specs)
    if (auto it = type_section.values().find(s.name); it != type_section.values().end()) values[s.name] = it->second;
  return ParamSet(type_section.section(), specs, std::move(values));
}

namespace {
std::vector<std::string> wall_names(const std::vector<Wall>& walls) {
  std::vector<std::string> names;
  for (const auto& w : walls) names.push_back(w.name);
  return names;
}
}  // namespace

std::vector<WallMaterial> read_walls(const RawRunFile& file, const MaterialKeys& keys, const std::string& model,
                                     const std::vector<Wall>& walls, std::map<std::string, ParamSpecs>& schema) {
  std::vector<std::string> sections = file.sections_with_prefix("wall.");
  if (file.find("walls")) sections.insert(sections.begin(), "walls");
  if (sections.empty()) {
    std::vector<WallMaterial> out;
    for (const auto& w : walls) out.push_back({w.name, ParamSet("walls", wall_keys(keys), {})});
    return out;
  }
  if (model.empty())
    throw InputError(file.where(sections.front()) + ": the scene has no contact model, so no wall material is "
                     "used; remove the section or name one in [contact] model");
  const ParamSpecs specs = wall_keys(keys);
  const std::string what = "a wall's material (the keys of contact model " + model + ")";
  std::map<std::string, std::string> common;
  if (file.find("walls")) {
    schema["walls"] = specs;
    common = validate_section(file, "walls", specs, what).values();
  }
  const std::vector<std::string> names = wall_names(walls);
  for (const auto& s : file.sections_with_prefix("wall.")) {
    const std::string face = s.substr(5);
    if (std::find(names.begin(), names.end(), face) == names.end()) {
      const std::string near = nearest(face, names);
      throw InputError(file.where(s) + ": '" + face + "' is not a wall of this box" +
                       (near.empty() ? "" : " (did you mean [wall." + near + "]?)") + "; walls ([domain] walls): " +
                       (names.empty() ? "none" : join(names, ", ")));
    }
  }
  std::vector<WallMaterial> out;
  for (const auto& w : walls) {
    std::map<std::string, std::string> values = common;
    const std::string s = "wall." + w.name;
    if (file.find(s)) {
      schema[s] = specs;
      const ParamSet face = validate_section(file, s, specs, what);
      for (const auto& [key, value] : face.values()) values[key] = value;
    }
    out.push_back({w.name, ParamSet(file.find(s) ? s : "walls", specs, std::move(values))});
  }
  return out;
}

void apply(const RawRunFile& file, ContactModel& model, const ContactMaterials& materials) {
  try {
    model.set_materials(materials);
  } catch (const std::invalid_argument& e) {
    throw InputError(file.path + " " + e.what());
  }
}

}  // namespace ovoid::materials
