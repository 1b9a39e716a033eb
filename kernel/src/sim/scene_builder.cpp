// Simulation::build: the second pass over a run file. Each section is checked
// against the kernel's declarations merged with those of the plugin it names;
// then the stores are sized and the plugins created. Only what the scene
// needs is made: no fluid -> no cells, no drag law, no coupling phases.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>

#include <boost/filesystem.hpp>
#include <spdlog/spdlog.h>

#include "core/text.hpp"
#include "parallel/ranks/rank_domain.hpp"
#include "plugins/registry.hpp"
#include "runfile/runfile.hpp"
#include "sim/kernel_sections.hpp"
#include "sim/materials.hpp"
#include "sim/scene_checks.hpp"
#include "sim/shaped_walls.hpp"
#include "sim/simulation.hpp"

namespace ovoid {

struct SceneBuilder {
  const RawRunFile& file;
  PluginRegistry& registry;
  const RunOptions& options;
  Simulation& sim;
  std::map<std::string, ParamSpecs> schema;
  PluginContext ctx;
  std::vector<ParamSet> type_materials;  // the contact model's keys of each [type.NAME]

  ParamSet section(const std::string& name, const ParamSpecs& specs, const std::string& what) {
    schema[name] = specs;
    return validate_section(file, name, specs, what);
  }

  void check_section_names() {
    static const std::set<std::string> plain = {"run", "domain", "gas", "contact", "fluid", "drag", "study", "walls"};
    static const std::set<std::string> named = {"type", "insert", "particle", "output", "wall", "plane", "cylinder"};
    for (const auto& s : file.order) {
      const auto dot = s.find('.');
      const std::string base = s.substr(0, dot);
      if (dot == std::string::npos && plain.count(base)) continue;
      if (dot != std::string::npos && named.count(base) && dot + 1 < s.size()) continue;
      if (dot == std::string::npos && named.count(base))
        throw InputError(file.where(s) + ": this section needs a name, e.g. [" + s + ".NAME]");
      std::vector<std::string> all(plain.begin(), plain.end());
      for (const auto& n : named) all.push_back(n);
      const std::string near = nearest(base, all);
      throw InputError(file.where(s) + ": unknown section" +
                       (near.empty() ? "" : " (did you mean [" + near + (named.count(near) ? ".NAME" : "") + "]?)") +
                       "; accepted: " + join(sections::known(), ", "));
    }
  }

  void domain() {
    const ParamSet d = section("domain", sections::domain(), "the simulation box");
    sim.state_.box.lo = d.vec3("lo");
    sim.state_.box.hi = d.vec3("hi");
    for (int k = 0; k < 3; ++k)
      if (!(sim.state_.box.hi[k] > sim.state_.box.lo[k]))
        throw InputError(file.where("domain", "hi") + ": every component must exceed [domain] lo");
    const char axes[3] = {'x', 'y', 'z'};
    for (const auto& a : split(d.text("periodic"), ',')) {
      if (a.empty()) continue;
      const char* at = std::find(axes, axes + 3, a.size() == 1 ? a[0] : '?');
      if (at == axes + 3)
        throw InputError(file.where("domain", "periodic") + ": '" + echo(a) + "' is not an axis; accepted: x, y, z");
      sim.state_.box.periodic[at - axes] = true;
    }
    box_faces(d);
    shaped_walls(file, sim.state_.box, schema);  // [plane.NAME], [cylinder.NAME] (sim/shaped_walls.cpp)
  }

  void box_faces(const ParamSet& d) {
    const char axes[3] = {'x', 'y', 'z'};
    const std::string walls = trim(d.text("walls"));
    if (walls == "none") return;
    const bool walls_given = file.find("domain")->values.count("walls") > 0;
    for (const auto& w : split(walls, ',')) {
      if (w.empty()) continue;
      if (w.size() != 2 || std::find(axes, axes + 3, w[0]) == axes + 3 || (w[1] != '-' && w[1] != '+'))
        throw InputError(file.where("domain", "walls") + ": '" + echo(w) +
                         "' is not a box face; accepted: x-, x+, y-, y+, z-, z+ or none");
      const int k = static_cast<int>(std::find(axes, axes + 3, w[0]) - axes);
      if (sim.state_.box.periodic[k] && walls_given)
        throw InputError(file.where("domain", "walls") + " lists " + w + ", but " + file.where("domain", "periodic") +
                         " makes " + w.substr(0, 1) + " periodic, and a periodic axis has no walls; remove " + w +
                         " from walls or " + w.substr(0, 1) + " from periodic");
      if (sim.state_.box.periodic[k]) continue;  // the default walls: a periodic axis has none
      Wall wall;
      wall.name = w;
      wall.point = w[1] == '-' ? sim.state_.box.lo : sim.state_.box.hi;
      wall.normal[k] = w[1] == '-' ? 1.0 : -1.0;
      sim.state_.box.walls.push_back(wall);
    }
  }

  // The contact model named in [contact], whose material keys [type.NAME]
  // and the wall sections take; null when the file names none.
  const PluginEntry* contact_entry() {
    const std::string model = file.get("contact", "model");
    return model.empty() ? nullptr : &find_plugin("contact", model, file.where("contact", "model"));
  }

  void types() {
    const PluginEntry* model = contact_entry();
    const MaterialKeys keys = model ? model->material : MaterialKeys{};
    const ParamSpecs specs = model ? sections::merged(sections::type(), materials::type_keys(keys), model->name)
                                   : sections::type();
    const std::string what = model ? "a particle type (material keys of contact model " + model->name + ")"
                                   : "a particle type (material keys come from the [contact] model; none is named)";
    for (const auto& s : file.sections_with_prefix("type.")) {
      const ParamSet t = section(s, specs, what);
      type_materials.push_back(materials::model_part(t, keys));
      const bool axes = file.find(s)->values.count("semi_axes") > 0;
      const bool dv = file.find(s)->values.count("d_v") > 0;
      if (axes == dv)
        throw InputError(file.where(s) + ": give either semi_axes = a,b,c or d_v (with aspect_ratio), "
                         "exactly one of them");
      double a, b, c;
      if (axes) {
        const Vec3 v = t.vec3("semi_axes");
        a = v.x; b = v.y; c = v.z;
      } else {
        const double eta = t.real("aspect_ratio"), d_v = t.real("d_v");
        b = c = 0.5 * d_v / std::cbrt(eta);  // abc = (d_v/2)^3 with a = eta b
        a = eta * b;
      }
      sim.state_.particles.types.push_back(ParticleType::make(s.substr(5), a, b, c, t.real("density")));
      check_derived(s, axes ? "semi_axes" : "d_v", sim.state_.particles.types.back());
    }
  }

  // Mass and inertia must be normal doubles, with finite inverses: the step
  // divides by them (a type of 1e-300 m would have a mass of 0 kg).
  void check_derived(const std::string& s, const std::string& key, const ParticleType& t) {
    const Vec3 I = t.inertia, J = t.inverse_inertia;
    const bool ok = std::isnormal(t.mass) && std::isfinite(1 / t.mass) && std::isnormal(I.x) && std::isnormal(I.y) &&
                    std::isnormal(I.z) && std::isfinite(J.x) && std::isfinite(J.y) && std::isfinite(J.z);
    if (!ok)
      throw InputError(file.where(s, key) + ": with density " + num(t.density, 6) + " kg/m^3 the particle's mass (" +
                       num(t.mass, 4) + " kg) or moments of inertia (" + num(I.x, 4) + ", " + num(I.y, 4) + ", " +
                       num(I.z, 4) + " kg m^2) are not normal numbers a step can divide by; use a larger size "
                       "or density");
  }

  // Random sequential insertion of spheres jams at a solid fraction of
  // 0.384 (Torquato et al. 2006); an insertion that asks for more could only
  // fail after 200 attempts per particle, each against every particle placed.
  void check_fill(const std::string& s, const Insertion& ins) {
    constexpr double kJammed = 0.384;
    const double r = sim.state_.particles.types[ins.type].bounding_radius;
    const Vec3 size = ins.hi - ins.lo;
    const double fill = static_cast<double>(ins.count) * 4.0 / 3.0 * M_PI * r * r * r / (size.x * size.y * size.z);
    if (fill > kJammed)
      throw InputError(file.where(s, "count") + " = " + num(static_cast<double>(ins.count), 6) + ": " +
                       "the particles' bounding spheres would fill " + num(fill, 3) + " of the region, above the " +
                       num(kJammed, 3) + " at which random insertion jams; enlarge region_lo..region_hi or "
                       "insert fewer");
  }

  std::uint32_t type_index(const std::string& section, const std::string& name) {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < sim.state_.particles.types.size(); ++k) {
      if (sim.state_.particles.types[k].name == name) return static_cast<std::uint32_t>(k);
      names.push_back(sim.state_.particles.types[k].name);
    }
    const std::string near = nearest(name, names);
    throw InputError(file.where(section, "type") + " = " + echo(name) + ": no [type." + echo(name) + "] section" +
                     (near.empty() ? "" : " (did you mean '" + near + "'?)") +
                     (names.empty() ? "; the file defines no particle type" : "; types: " + join(names, ", ")));
  }

  void placements() {
    for (const auto& s : file.sections_with_prefix("insert.")) {
      const ParamSet p = section(s, sections::insert(), "an insertion");
      Insertion ins;
      ins.name = s.substr(7);
      ins.type = type_index(s, p.text("type"));
      ins.count = static_cast<std::uint64_t>(p.integer("count"));
      ins.lo = p.vec3("region_lo");
      ins.hi = p.vec3("region_hi");
      ins.velocity = p.vec3("velocity");
      ins.velocity_spread = p.real("velocity_spread");
      ins.random_orientation = p.boolean("random_orientation");
      ins.time = p.real("time");
      for (int k = 0; k < 3; ++k)
        if (!(ins.hi[k] > ins.lo[k]) || ins.lo[k] < sim.state_.box.lo[k] || ins.hi[k] > sim.state_.box.hi[k])
          throw InputError(file.where(s, "region_hi") + ": the insertion region must be a non-empty box "
                           "inside [domain] lo..hi");
      check_fill(s, ins);
      sim.scene_.insertions.push_back(ins);
    }
    sim.state_.inserted.assign(sim.scene_.insertions.size(), 0);
    for (const auto& s : file.sections_with_prefix("particle.")) {
      const ParamSet p = section(s, sections::particle(), "a single particle");
      const auto q = p.real_list("orientation");
      if (q.size() != 4 || std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) < 1e-12)
        throw InputError(file.where(s, "orientation") + ": expected a non-zero quaternion w,x,y,z");
      sim.state_.particles.add(type_index(s, p.text("type")), p.vec3("position"), Quat{q[0], q[1], q[2], q[3]},
                        p.vec3("velocity"), p.vec3("angular_velocity"));
    }
  }

  template <class T>
  std::unique_ptr<T> plugin(const std::string& sect, const std::string& kind, const ParamSpecs& kernel,
                            const std::string& model, ParamSet* kernel_values) {
    const PluginEntry& e = find_plugin(kind, model, file.where(sect, "model"));
    const ParamSpecs specs = sections::merged(kernel, e.params, e.name);
    const ParamSet all = section(sect, specs, "the " + e.name + " " + kind + " plugin");
    if (kernel_values) *kernel_values = all;
    sim.scene_.plugin_names.emplace_back(kind, e.name);
    return create<T>(e, all, ctx);
  }

  // The registry quotes the name as the run file gives it: escaped here.
  const PluginEntry& find_plugin(const std::string& kind, const std::string& name, const std::string& where) {
    try {
      return registry.require(kind, name, where);
    } catch (const InputError& err) {
      throw InputError(echo(err.what(), 4000));
    }
  }

  // The registry names the section; the message also names the file.
  template <class T>
  std::unique_ptr<T> create(const PluginEntry& e, const ParamSet& values, const PluginContext& c) {
    try {
      return registry.create_as<T>(e, values, c);
    } catch (const InputError& err) {
      throw InputError(echo(file.path, 400) + " " + echo(err.what(), 2000));  // plugins may quote values
    }
  }

  // [walls] and [wall.FACE] in the model's keys, then every material to the model.
  void wall_materials() {
    const PluginEntry* model = sim.plugins_.contact ? contact_entry() : nullptr;
    const std::vector<WallMaterial> walls =
        materials::read_walls(file, model ? model->material : MaterialKeys{}, model ? model->name : "",
                              sim.state_.box.walls, schema);
    if (sim.plugins_.contact) materials::apply(file, *sim.plugins_.contact, ContactMaterials{type_materials, walls});
  }

  void require_absent(const std::string& s, const std::string& why) {
    if (file.find(s))
      throw InputError(file.where(s) + ": " + why);
  }

  void physics() {
    const bool has_particles = !sim.scene_.insertions.empty() || sim.state_.particles.size() > 0;
    if (has_particles || file.find("contact")) {
      const std::string model = file.get("contact", "model");
      if (model.empty())
        throw InputError(file.where("contact", "model") + ": missing; the scene has particles, so name a "
                         "contact model, e.g. [contact] model = hertz-mindlin (available: " +
                         join(registry.available("contact"), ", ") + ")");
      sim.plugins_.contact = plugin<ContactModel>("contact", "contact", sections::contact(), model, nullptr);
    }
    wall_materials();
    ParamSet fluid_values;
    const std::string fluid_model = file.get("fluid", "model", "none");
    sim.plugins_.fluid = plugin<FluidSolver>("fluid", "fluid", sections::fluid(), fluid_model, &fluid_values);
    const GridRequest g = sim.plugins_.fluid->grid();
    const bool gridded = g.nx > 0 && g.ny > 0 && g.nz > 0;
    check_memory(file, sim.state_, sim.scene_, gridded ? static_cast<double>(g.nx) * g.ny * g.nz : 0);
    if (!gridded) {
      require_absent("drag", "the scene has no gas ([fluid] model = " + fluid_model +
                     "), so a drag law would not be used; remove [drag] or choose a fluid solver");
      require_absent("gas", "the scene has no gas ([fluid] model = " + fluid_model +
                     "); remove [gas] or choose a fluid solver");
      sim.scene_.left_out.push_back("couple, fluid, fluid_forces: [fluid] model = " + fluid_model +
                             " (no gas: no cells allocated, no drag law loaded)");
      return;
    }
    sim.scene_.coupling_interval = static_cast<int>(fluid_values.integer("coupling_interval"));
    sim.coupling_.configure(static_cast<int>(fluid_values.integer("porosity_samples")),
                            sim.plugins_.fluid->porosity_floor(), fluid_values.real("smoothing_width"));
    sim.state_.cells.emplace(g.nx, g.ny, g.nz, sim.state_.box.lo, sim.state_.box.hi);
    sim.state_.particles.enable_fluid();
    const std::string drag_model = file.get("drag", "model");
    if (drag_model.empty())
      throw InputError(file.where("drag", "model") + ": missing; a scene with gas needs a drag law (available: " +
                       join(registry.available("drag"), ", ") + ")");
    sim.plugins_.drag = plugin<DragLaw>("drag", "drag", sections::drag(), drag_model, nullptr);
    sim.has_fluid_phase_ = true;
    const double smallest_cell = std::min({sim.state_.cells->spacing.x, sim.state_.cells->spacing.z,
                                           g.ny > 1 ? sim.state_.cells->spacing.y : 1e300});
    for (const auto& t : sim.state_.particles.types)
      if (smallest_cell < t.d_v && fluid_values.real("smoothing_width") == 0)
        sim.record_.warnings.push_back("cells (" + num(smallest_cell) + " m) are smaller than particle type " +
                               t.name + " (d_v " + num(t.d_v) + " m): porosity will be noisy; set "
                               "[fluid] smoothing_width to about 2 d_v");
  }

  // Writers are made even without an output folder (ovoid check, the check
  // before a run creates its folder), so their own checks of their values run
  // too; a writer creates no file before its first write (writer.hpp), and
  // the stand-in folder below cannot hold one.
  void choose_time_step(const ParamSet& run);  // below

  void writers() {
    std::map<std::string, std::string> files_of;  // writer and prefix -> the section writing those files
    for (const auto& s : file.sections_with_prefix("output.")) {
      const std::string label = s.substr(7);
      std::string name = file.get(s, "writer", label);
      const PluginEntry& e = find_plugin("output", name, file.where(s, file.find(s)->values.count("writer") ? "writer" : ""));
      const ParamSet all = section(s, sections::merged(sections::output(), e.params, e.name), "the " + e.name + " writer");
      WriterSlot slot;
      slot.label = label;
      slot.name = e.name;
      slot.interval = static_cast<std::uint64_t>(all.integer("interval"));
      sim.scene_.plugin_names.emplace_back("output", e.name);
      if (all.has("prefix")) {
        const auto [it, fresh] = files_of.emplace(e.name + "\n" + all.text("prefix"), s);
        if (!fresh)
          throw InputError(file.where(s, "prefix") + " = '" + echo(all.text("prefix")) + "': [" + it->second +
                           "] writes the same " + e.name + " files; give one of them another prefix");
      }
      PluginContext wctx = ctx;
      if (options.output_dir.empty()) wctx.output_dir = "/dev/null/ovoid-check";
      std::unique_ptr<Writer> writer = create<Writer>(e, all, wctx);
      if (!options.output_dir.empty()) slot.writer = std::move(writer);
      sim.plugins_.writers.push_back(std::move(slot));
    }
    if (sim.plugins_.writers.empty())
      sim.scene_.left_out.push_back("output: no [output.*] section (only summary.json is written)");
  }
};

}  // namespace ovoid

namespace ovoid {

namespace {
double estimated_impact_speed(const SimState& state, const SceneSettings& scene) {
  // Fastest inserted particle plus free fall over the box height.
  double v = 0;
  for (const auto& ins : scene.insertions)
    v = std::max(v, norm(ins.velocity) + std::sqrt(3.0) * ins.velocity_spread);
  for (const auto& u : state.particles.velocity) v = std::max(v, norm(u));
  const double h = state.box.hi.z - state.box.lo.z;
  return std::max(0.1, v + std::sqrt(2 * norm(scene.gravity) * h));
}

// What a given dt costs in restitution when the shortest contact lasts fewer
// than 20 steps: the model's head-on error at that many steps, interpolated
// linearly between its table's points. Empty otherwise.
std::string restitution_warning(const TimeStepLimit& lim, double dt) {
  const auto& t = lim.restitution_error;
  const double steps = lim.contact_time / dt;
  if (t.empty() || !(steps < 20)) return "";
  RestitutionErrorPoint at = t.front();
  for (std::size_t k = 1; k < t.size() && steps > t[k - 1].steps_per_contact; ++k) {
    const double w = std::clamp((steps - t[k - 1].steps_per_contact) /
                                    (t[k].steps_per_contact - t[k - 1].steps_per_contact), 0.0, 1.0);
    at = {steps, t[k - 1].low + w * (t[k].low - t[k - 1].low), t[k - 1].high + w * (t[k].high - t[k - 1].high)};
  }
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "the shortest contact (%s, %.4g s) lasts %.1f steps, fewer than 20: expect its coefficient of "
                "restitution off by %+.1f %% to %+.1f %% (a head-on impact at this dt, by where in a step it "
                "begins); ",
                lim.contact_pair.c_str(), lim.contact_time, steps, 100 * at.low, 100 * at.high);
  return buf;
}

}  // namespace

void SceneBuilder::choose_time_step(const ParamSet& run) {
  const double impact =
      run.is_auto("impact_speed") ? estimated_impact_speed(sim.state_, sim.scene_) : run.real("impact_speed");
  if (!sim.plugins_.contact) {
    if (run.is_auto("dt"))
      throw InputError(file.where("run", "dt") + " = auto needs a contact model to set the time step; "
                       "give dt in seconds");
    sim.state_.dt = run.real("dt");
    sim.scene_.dt_reason = "given";
    return;
  }
  const TimeStepLimit lim = sim.plugins_.contact->time_step_limit(sim.state_.particles, impact);
  if (run.is_auto("dt")) {
    sim.state_.dt = lim.recommended;
    sim.scene_.dt_reason = "auto: " + lim.reason + " at impact speed " + num(impact) + " m/s";
    return;
  }
  sim.state_.dt = run.real("dt");
  sim.scene_.dt_reason = "given";
  if (sim.state_.dt > lim.hard_limit)
    throw InputError(file.where("run", "dt") + " = " + num(sim.state_.dt) + " s is above the stable limit " +
                     num(lim.hard_limit) + " s of the contact model (" + lim.reason + ", impact speed " +
                     num(impact) + " m/s); use dt = auto or dt <= " + num(lim.recommended));
  if (sim.state_.dt > lim.recommended)
    sim.record_.warnings.push_back("[run] dt = " + num(sim.state_.dt) + " s is above the recommended " +
                                   num(lim.recommended) + " s (" + lim.reason + "): contacts are resolved coarsely; " +
                                   restitution_warning(lim, sim.state_.dt) + "use dt = auto or dt <= " +
                                   num(lim.recommended));
}

std::unique_ptr<Simulation> Simulation::build(const RawRunFile& file, PluginRegistry& registry,
                                              const RunOptions& options) {
  std::unique_ptr<Simulation> sim(new Simulation());
  SceneBuilder b{file, registry, options, *sim, {}, {}, {}};
  b.check_section_names();
  const ParamSet run = b.section("run", sections::run(), "the run");
  if (!run.has("end_time") && !run.has("steps"))
    throw InputError(file.where("run", "end_time") + ": missing; give end_time (s) or steps");
  sim->scene_.gravity = run.vec3("gravity");
  sim->scene_.end_time = run.has("end_time") ? run.real("end_time") : 0;
  sim->scene_.max_steps = run.has("steps") ? static_cast<std::uint64_t>(run.integer("steps")) : 0;
  sim->scene_.settle_speed = run.real("settle_speed");
  sim->scene_.overlap_stop_ratio = run.real("overlap_stop_ratio");
  sim->scene_.seed = static_cast<std::uint64_t>(run.integer("seed"));
  sim->state_.rng.seed(sim->scene_.seed);
  sim->scene_.restart_from = run.text("restart");
  sim->scene_.average_from = run.has("average_from") ? run.real("average_from") : -1;
  sim->scene_.average_interval = static_cast<std::uint64_t>(run.integer("average_interval"));
  sim->scene_.run_file = echo(file.path, 400);
  sim->scene_.name = run.text("name").empty() ? boost::filesystem::path(file.path).stem().string() : run.text("name");
  b.domain();
  sim->scene_.load_walls = load_walls(file, run.text("wall_loads"), sim->state_.box);
  const ParamSet gas = b.section("gas", sections::gas(), "the gas");
  sim->scene_.gas.density = gas.real("density");
  sim->scene_.gas.viscosity = gas.real("viscosity");
  b.ctx.log = spdlog::default_logger();
  b.ctx.output_dir = options.output_dir;
  b.ctx.domain_lo = sim->state_.box.lo;
  b.ctx.domain_hi = sim->state_.box.hi;
  b.ctx.gravity = sim->scene_.gravity;
  b.types();
  b.placements();
  sim->scene_.scene_particles = sim->state_.particles.size();
  check_initial_particles(file, sim->state_, sim->scene_);
  b.ctx.particle_count = scene_particle_count(sim->state_, sim->scene_);
  b.physics();
  if (sim->plugins_.fluid && sim->state_.cells) {
    b.ctx.gas_density = sim->scene_.gas.density;
    b.ctx.gas_viscosity = sim->scene_.gas.viscosity;
  }
  // terminal velocities for the elutriation guard
  sim->record_.guards = prepare_guards(sim->state_, sim->scene_, sim->plugins_.drag.get());
  b.writers();
  if (file.find("study")) b.section("study", sections::study(), "the study of this scene");
  b.choose_time_step(run);
  check_step_count(file, sim->state_, sim->scene_);
  check_all_validated(file, b.schema);
  for (int k = 0; k < 3; ++k)
    if (sim->state_.box.periodic[k] && !sim->state_.particles.types.empty()) {
      double r = 0;
      for (const auto& t : sim->state_.particles.types) r = std::max(r, t.bounding_radius);
      if (sim->state_.box.hi[k] - sim->state_.box.lo[k] < 6 * r)
        throw InputError(file.where("domain", "periodic") + ": the box must be at least 3 particle "
                         "diameters long along a periodic axis");
    }
  double rmin = 1e300;
  for (const auto& t : sim->state_.particles.types) rmin = std::min(rmin, t.bounding_radius);
  const double skin = run.is_auto("skin") ? 0.2 * rmin : run.real("skin");
  sim->state_.neighbours.configure(skin, sim->plugins_.contact ? sim->plugins_.contact->history_width() : 0);
  sim->contact_phase_.configure(sim->plugins_.contact.get(), sim->state_.box.walls.size());
  sim->ranks_ = RankDomain::for_scene(*sim);  // null on one rank
  return sim;
}

}  // namespace ovoid
