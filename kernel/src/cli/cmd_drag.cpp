// ovoid drag NAME --shape a,b,c --angle DEG --re R1,R2,... [--porosity E]
//            [--set key=value ...] [--compare] [--gas-density] [--gas-viscosity]
// Evaluates drag plugins for one particle the way a run does (a store with
// one type and one particle, one batch) and prints C_D against Re as CSV.
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "cli/options.hpp"
#include "core/text.hpp"
#include "ovoid/drag.hpp"
#include "ovoid/errors.hpp"
#include "ovoid/particles.hpp"
#include "plugins/registry.hpp"

namespace ovoid::cli {

namespace {

constexpr double pi = 3.14159265358979323846;

const char* const drag_usage =
    "usage: ovoid drag NAME --shape a,b,c --angle DEG --re R1,R2,... [options]\n"
    "       ovoid drag --compare --shape a,b,c --angle DEG --re R1,R2,... [options]\n"
    "One particle of semi-axes a, b, c (m) whose slip velocity u - v makes the angle\n"
    "DEG with its body axis a (in the a-b plane). For each Re the slip speed is\n"
    "|u - v| = Re mu_f / (rho_f d_v eps), the law returns K and the printed\n"
    "  C_D = 2 F / (rho_f |u - v|^2 A_ref),  F = K |u - v|,  A_ref = pi d_v^2 / 4,\n"
    "at the given porosity (so at eps < 1 it includes the voidage factor).\n"
    "Output CSV: re,cd,k_kg_per_s,slip_m_per_s; with --compare re,<law1>,<law2>,...\n";

struct DragRequest {
  std::string name;
  std::vector<double> axes, re;
  double angle_deg = 0, porosity = 1;
  GasProperties gas;
  std::vector<std::string> sets, plugin_paths;
  bool compare = false;
};

int bad(const std::string& what) {
  std::cerr << "ovoid drag: " << what << "\n" << drag_usage;
  return 2;
}

// Checks what Program_options cannot: counts, signs and ranges.
int check_request(const DragRequest& r) {
  if (r.name.empty() && !r.compare) return bad("give a drag law NAME, or --compare for all of them");
  if (r.axes.size() != 3) return bad("--shape needs three semi-axes a,b,c in metres");
  for (double s : r.axes)
    if (!(s > 0)) return bad("--shape semi-axes must be > 0 m");
  if (r.re.empty()) return bad("--re needs at least one Reynolds number");
  for (double re : r.re)
    if (!(re > 0 && std::isfinite(re))) return bad("--re values must be finite and > 0");
  if (!(r.porosity > 0 && r.porosity <= 1)) return bad("--porosity must be in (0, 1]");
  if (!std::isfinite(r.angle_deg)) return bad("--angle must be a finite number of degrees");
  if (!(r.gas.density > 0) || !(r.gas.viscosity > 0))
    return bad("--gas-density and --gas-viscosity must be > 0");
  return 0;
}

// Parses --set key=value pairs; returns false after printing the fault.
bool parse_sets(const std::vector<std::string>& sets, std::map<std::string, std::string>& out) {
  for (const auto& s : sets) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      bad("--set '" + s + "' is not key=value");
      return false;
    }
    out[trim(s.substr(0, eq))] = trim(s.substr(eq + 1));
  }
  return true;
}

// The --set values this law declares, each checked against its spec. With
// `strict` (a single law) an undeclared key is an error.
bool law_values(const PluginEntry& e, const std::map<std::string, std::string>& sets, bool strict,
                std::map<std::string, std::string>& out) {
  for (const auto& [key, value] : sets) {
    const ParamSpec* spec = nullptr;
    for (const auto& s : e.params)
      if (s.name == key) spec = &s;
    if (!spec) {
      if (!strict) continue;
      std::vector<std::string> names;
      for (const auto& s : e.params) names.push_back(s.name);
      bad("drag law " + e.name + " has no parameter '" + key + "'; accepted: " +
          (names.empty() ? std::string("none") : join(names, ", ")));
      return false;
    }
    const std::string problem = check_value(*spec, value);
    if (!problem.empty()) {
      bad("drag law " + e.name + ": " + key + " = '" + value + "': " + problem);
      return false;
    }
    out[key] = value;
  }
  return true;
}

// One particle in a store, evaluated as one batch: returns K (kg/s).
double particle_k(DragLaw& law, const ParticleStore& store, double slip_speed, double angle_rad,
                  double porosity, const GasProperties& gas) {
  const Vec3 slip = slip_speed * Vec3{std::cos(angle_rad), std::sin(angle_rad), 0};
  return single_particle_drag(law, DragContext{&store, gas}, 0, store.orientation[0], slip, porosity);
}

struct Row { double cd, k, slip; };

Row evaluate(DragLaw& law, const ParticleStore& store, const DragRequest& r, double re) {
  const double dv = store.types[0].d_v;
  const double w = re * r.gas.viscosity / (r.gas.density * dv * r.porosity);
  const double k = particle_k(law, store, w, r.angle_deg * pi / 180, r.porosity, r.gas);
  const double area = 0.25 * pi * dv * dv;
  // C_D = 2 K w / (rho_f w^2 A_ref), with w cancelled: w^2 overflows first
  return {2 * k / (r.gas.density * w * area), k, w};
}

// The Re values come from the command line: a law that gives no finite drag
// at one (far above its fitted range K overflows) was asked a bad question.
Row evaluate_at(DragLaw& law, const std::string& law_name, const ParticleStore& store, const DragRequest& r,
                double re) {
  std::ostringstream where;
  where << "--re " << re << ": ";
  const double w = re * r.gas.viscosity / (r.gas.density * store.types[0].d_v * r.porosity);
  if (!std::isfinite(w * w)) {  // a law squares the slip speed: no finite drag is possible
    std::ostringstream msg;
    msg << where.str() << "the slip speed it means, " << w << " m/s, cannot be squared in double precision; give Re "
        << "below " << re / w * 1e150 << " (a slip speed below 1e150 m/s)";
    throw InputError(msg.str());
  }
  Row row;
  try {
    row = evaluate(law, store, r, re);
  } catch (const RunError& e) {
    throw InputError(where.str() + e.what() + "; give Re values the law can evaluate");
  }
  if (!std::isfinite(row.cd))
    throw InputError(where.str() + law_name + " gives C_D = " + std::to_string(row.cd) +
                     "; give Re values the law can evaluate");
  return row;
}

int run_drag(const DragRequest& r) {
  std::map<std::string, std::string> sets;
  if (!parse_sets(r.sets, sets)) return 2;
  PluginRegistry registry(PluginRegistry::search_path(r.plugin_paths));
  const std::vector<std::string> names = r.compare ? registry.available("drag")
                                                   : std::vector<std::string>{r.name};
  if (names.empty()) return bad("no drag plugins found; searched " + join(registry.search_dirs(), ", "));
  PluginContext ctx;
  ctx.gas_density = r.gas.density;
  ctx.gas_viscosity = r.gas.viscosity;
  std::vector<std::unique_ptr<DragLaw>> laws;
  for (const auto& n : names) {
    const PluginEntry& e = registry.require("drag", n, "ovoid drag " + n);
    std::map<std::string, std::string> values;
    if (!law_values(e, sets, !r.compare, values)) return 2;
    laws.push_back(registry.create_as<DragLaw>(e, ParamSet("drag", e.params, values), ctx));
  }
  ParticleStore store;
  store.types.push_back(ParticleType::make("probe", r.axes[0], r.axes[1], r.axes[2], 1000));
  store.add(0, Vec3{});
  // the whole table first: a value refused halfway leaves no half table
  std::ostringstream table;
  table << std::setprecision(10);
  table << (r.compare ? "re," + join(names, ",") : std::string("re,cd,k_kg_per_s,slip_m_per_s")) << "\n";
  for (double re : r.re) {
    table << re;
    for (std::size_t l = 0; l < laws.size(); ++l) {
      const Row row = evaluate_at(*laws[l], names[l], store, r, re);
      table << "," << row.cd;
      if (!r.compare) table << "," << row.k << "," << row.slip;
    }
    table << "\n";
  }
  std::cout << table.str();
  return 0;
}

}  // namespace

int cmd_drag(const Args& args) {
  DragRequest r;
  std::string shape, re;
  po::options_description desc("options");
  desc.add_options()("help,h", "describe this command")
      ("name", po::value(&r.name), "drag law (positional NAME)")
      ("shape", po::value(&shape)->required(), "semi-axes a,b,c, m")
      ("angle", po::value(&r.angle_deg)->default_value(0), "angle between body axis a and the slip, degrees")
      ("re", po::value(&re)->required(), "Reynolds numbers R1,R2,... (> 0)")
      ("porosity", po::value(&r.porosity)->default_value(1), "porosity eps at the particle, (0, 1]")
      ("gas-density", po::value(&r.gas.density)->default_value(1.2), "rho_f, kg/m^3")
      ("gas-viscosity", po::value(&r.gas.viscosity)->default_value(1.8e-5), "mu_f, Pa s")
      ("set", po::value(&r.sets)->composing(), "law parameter key=value (repeatable)")
      ("compare", po::bool_switch(&r.compare), "every drag plugin found, side by side")
      ("plugin-path", po::value(&r.plugin_paths)->composing(), "folder to search first (repeatable)");
  po::positional_options_description pos;
  pos.add("name", 1);
  po::variables_map vm;
  bool help = false;
  if (!parse_args(args, desc, pos, vm, drag_usage, help)) return 2;
  if (help) return 0;
  if (!parse_doubles(shape, r.axes)) return bad("--shape '" + shape + "' is not numbers a,b,c");
  if (!parse_doubles(re, r.re)) return bad("--re '" + re + "' is not numbers R1,R2,...");
  if (const int status = check_request(r)) return status;
  try {
    return run_drag(r);
  } catch (const InputError& e) {
    std::cerr << "ovoid drag: " << e.what() << "\n";
    return 2;
  } catch (const RunError& e) {
    std::cerr << "ovoid drag: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace ovoid::cli
