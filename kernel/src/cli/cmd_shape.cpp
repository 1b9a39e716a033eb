// ovoid shape a b c [--direction x,y,z] [--json]: the geometry of one
// ellipsoid (semi-axes in metres), as every drag law and the kernel see it.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "core/text.hpp"
#include "ovoid/shape.hpp"

namespace ovoid::cli {

namespace {

constexpr double pi = 3.14159265358979323846;

const char* const shape_usage =
    "usage: ovoid shape a b c [--direction x,y,z] [--json]\n"
    "  a b c            semi-axes along body x', y', z' (m, finite, > 0)\n"
    "  --direction x,y,z  flow direction in the body frame (any non-zero length):\n"
    "                   adds projected area, crosswise and lengthwise sphericity\n"
    "                   (Hoelzer & Sommerfeld 2008)\n"
    "  --json           JSON instead of text\n"
    "Prints volume, d_v = 2 (abc)^(1/3), exact surface area, Thomsen's area\n"
    "(p = 1.6075) and sphericity pi d_v^2 / area.\n";

struct ShapeRequest {
  double axes[3] = {0, 0, 0};
  bool has_direction = false;
  Vec3 direction;
  bool json = false;
  bool help = false;
};

int bad(const std::string& what) {
  std::cerr << "ovoid shape: " << what << "\n" << shape_usage;
  return 2;
}

// Returns 0 when parsed, 2 after printing what is wrong.
int parse_shape_args(const Args& args, ShapeRequest& req) {
  std::vector<std::string> positional;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") { req.help = true; return 0; }
    if (a == "--json") { req.json = true; continue; }
    if (a == "--direction") {
      std::vector<double> d;
      if (i + 1 >= args.size()) return bad("--direction needs a value x,y,z");
      if (!parse_doubles(args[++i], d) || d.size() != 3)
        return bad("--direction '" + echo(args[i]) + "' is not three comma-separated numbers x,y,z");
      req.direction = {d[0], d[1], d[2]};
      if (!(norm(req.direction) > 0)) return bad("--direction must not be the zero vector");
      req.has_direction = true;
      continue;
    }
    double v = 0;
    if (!a.empty() && a[0] == '-' && a.size() > 1 && !parse_double(a, v))
      return bad("unknown option '" + echo(a) + "'; accepted: --direction x,y,z, --json, --help");
    positional.push_back(a);
  }
  if (positional.size() != 3)
    return bad("expected 3 semi-axes a b c, got " + std::to_string(positional.size()));
  const char* names[3] = {"a", "b", "c"};
  for (int k = 0; k < 3; ++k) {
    if (!parse_double(positional[k], req.axes[k]))
      return bad(std::string("semi-axis ") + names[k] + " = '" + echo(positional[k]) +
                 "' is not a finite number within the doubles (about 2.2e-308 to 1.8e308)");
    if (!(req.axes[k] > 0))
      return bad(std::string("semi-axis ") + names[k] + " = " + echo(positional[k]) + " must be > 0 (metres)");
  }
  return 0;
}

nlohmann::ordered_json shape_json(const ShapeRequest& r) {
  const double a = r.axes[0], b = r.axes[1], c = r.axes[2];
  nlohmann::ordered_json j;
  j["semi_axes_m"] = {a, b, c};
  j["volume_m3"] = shape::volume(a, b, c);
  j["d_v_m"] = shape::volume_equivalent_diameter(a, b, c);
  j["surface_area_m2"] = shape::surface_area(a, b, c);
  j["surface_area_thomsen_m2"] = shape::surface_area_thomsen(a, b, c);
  j["sphericity"] = shape::sphericity(a, b, c);
  const double dv = shape::volume_equivalent_diameter(a, b, c);
  j["sphericity_thomsen"] = pi * dv * dv / shape::surface_area_thomsen(a, b, c);
  if (r.has_direction) {
    const Vec3 d = normalized(r.direction);
    j["direction_body"] = {d.x, d.y, d.z};
    j["projected_area_m2"] = shape::projected_area(a, b, c, d);
    j["mean_longitudinal_projected_area_m2"] = shape::mean_longitudinal_projected_area(a, b, c, d);
    j["crosswise_sphericity"] = shape::crosswise_sphericity(a, b, c, d);
    j["lengthwise_sphericity"] = shape::lengthwise_sphericity(a, b, c, d);
  }
  return j;
}

void print_text(const nlohmann::ordered_json& j) {
  std::cout << std::setprecision(10);
  for (const auto& item : j.items()) {
    std::cout << std::left << std::setw(38) << item.key() << " ";
    if (item.value().is_array()) {
      const auto& v = item.value();
      std::cout << v[0].get<double>() << " " << v[1].get<double>() << " " << v[2].get<double>() << "\n";
    } else {
      std::cout << item.value().get<double>() << "\n";
    }
  }
}

// Every figure of a shape is a positive number; one that overflowed to inf,
// underflowed to 0 or came out NaN is refused, named, rather than printed.
std::string unrepresentable(const nlohmann::ordered_json& j) {
  for (const auto& item : j.items()) {
    if (item.value().is_array()) continue;  // the semi-axes and the direction, as given
    const double v = item.value().get<double>();
    if (!(std::isfinite(v) && std::isnormal(v) && v > 0))
      return item.key() + " comes out as " + num(v) + ", beyond what a double holds (about 2.2e-308 to 1.8e308)";
  }
  return "";
}

}  // namespace

int cmd_shape(const Args& args) {
  ShapeRequest req;
  if (const int status = parse_shape_args(args, req)) return status;
  if (req.help) { std::cout << shape_usage; return 0; }
  const auto j = shape_json(req);
  if (const std::string why = unrepresentable(j); !why.empty())
    return bad("semi-axes " + num(req.axes[0]) + " " + num(req.axes[1]) + " " + num(req.axes[2]) + " m: " + why +
               "; give semi-axes whose volume and areas stay within that range (e.g. in other units)");
  if (req.json) std::cout << j.dump(2) << "\n";
  else print_text(j);
  return 0;
}

}  // namespace ovoid::cli
