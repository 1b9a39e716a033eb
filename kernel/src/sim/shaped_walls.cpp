#include "sim/shaped_walls.hpp"

#include <algorithm>
#include <cmath>

#include "core/text.hpp"
#include "ovoid/errors.hpp"
#include "runfile/runfile.hpp"
#include "sim/kernel_sections.hpp"

namespace ovoid {

namespace {
// The unit vector along `v`; a zero or non-finite length is named.
Vec3 unit(const RawRunFile& file, const std::string& section, const std::string& key, Vec3 v) {
  const double length = norm(v);
  if (!(length > 0) || !std::isfinite(length))
    throw InputError(file.where(section, key) + ": a direction of zero length; give three numbers, not all 0");
  return v / length;
}

void check_new_name(const RawRunFile& file, const std::string& section, const std::string& name, const Box& box) {
  for (const Wall& w : box.walls)
    if (w.name == name)
      throw InputError(file.where(section) + ": wall '" + name + "' is given twice (" +
                       (name.size() == 2 ? "a box face in [domain] walls" : "a [plane.NAME] and a [cylinder.NAME]") +
                       "); give each wall its own NAME");
}
}  // namespace

void shaped_walls(const RawRunFile& file, Box& box, std::map<std::string, ParamSpecs>& schema) {
  for (const std::string& s : file.order) {
    const bool plane = s.rfind("plane.", 0) == 0, cylinder = s.rfind("cylinder.", 0) == 0;
    if (!plane && !cylinder) continue;
    const ParamSpecs specs = plane ? sections::plane() : sections::cylinder();
    schema[s] = specs;
    const ParamSet v = validate_section(file, s, specs, plane ? "a plane wall" : "a cylindrical wall");
    Wall wall;
    wall.name = s.substr(s.find('.') + 1);
    check_new_name(file, s, wall.name, box);
    if (plane) {
      wall.point = v.vec3("point");
      wall.normal = unit(file, s, "normal", v.vec3("normal"));
    } else {
      geometry::CylinderWall c;
      c.axis_point = v.vec3("axis_point");
      c.axis = unit(file, s, "axis", v.vec3("axis"));
      c.radius = v.real("radius");
      c.inside = v.text("side") == "inside";
      wall.point = c.axis_point;
      wall.normal = c.axis;
      wall.cylinder = c;
    }
    box.walls.push_back(wall);
  }
}

std::vector<std::size_t> load_walls(const RawRunFile& file, const std::string& names, const Box& box) {
  std::vector<std::size_t> chosen;
  std::vector<std::string> all;
  for (const Wall& w : box.walls) all.push_back(w.name);
  for (const std::string& given : split(names, ',')) {
    const std::string name = trim(given);
    if (name.empty()) continue;
    if (name == "all") {
      chosen.clear();
      for (std::size_t w = 0; w < box.walls.size(); ++w) chosen.push_back(w);
      break;
    }
    const auto at = std::find(all.begin(), all.end(), name);
    if (at == all.end())
      throw InputError(file.where("run", "wall_loads") + ": '" + echo(name) + "' is not a wall of this scene; walls: " +
                       (all.empty() ? "none" : join(all, ", ")) + ", or all");
    const auto w = static_cast<std::size_t>(at - all.begin());
    if (std::find(chosen.begin(), chosen.end(), w) == chosen.end()) chosen.push_back(w);
  }
  return chosen;
}

}  // namespace ovoid
