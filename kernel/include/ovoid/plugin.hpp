// The plugin boundary. A plugin is one shared library that exports, through
// Boost.DLL aliases in the section "ovoid", two symbols:
//   ovoid_api_version  const int: checked before any C++ object is created;
//   ovoid_plugin       const PluginInfo: kind, name, parameters, factory.
// Write OVOID_PLUGIN(...) once at the end of the plugin's source file.
#pragma once
#include <cstdint>
#include <iosfwd>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/dll/alias.hpp>

#include "ovoid/params.hpp"
#include "ovoid/vec3.hpp"

namespace spdlog { class logger; }

// Bumped whenever a header of kernel/include/ovoid changes a layout or a
// virtual interface. A plugin built against another value is refused.
#define OVOID_API_VERSION 8

namespace ovoid {

constexpr int api_version = OVOID_API_VERSION;

// Named figures a plugin or the kernel reports (summary.json, time series).
struct Figure {
  std::string name;
  std::string unit;
  double value = 0;
};
class Figures {
 public:
  void set(const std::string& name, double value, const std::string& unit = "");
  const Figure* find(const std::string& name) const;
  const std::vector<Figure>& all() const { return items_; }
 private:
  std::vector<Figure> items_;
};

// What a plugin may know of the scene when it is created.
struct PluginContext {
  std::shared_ptr<spdlog::logger> log;  // the kernel's logger (one spdlog)
  std::string output_dir;               // writers write only below it
  Vec3 domain_lo, domain_hi;            // simulation box, m
  Vec3 gravity;                         // m/s^2
  double gas_density = 0;               // rho_f, kg/m^3 (0: no gas)
  double gas_viscosity = 0;             // mu_f, Pa s
  // Particles the scene will hold: its [particle.*] sections and every
  // insertion's count; ids run from 0 to particle_count - 1 (0: not known,
  // e.g. a context made outside a scene).
  std::uint64_t particle_count = 0;
};

class Plugin {
 public:
  virtual ~Plugin() = default;
  // Figures the plugin adds to summary.json under its own name.
  virtual void report(Figures&) const {}
  // Internal state that a restart needs to continue bit-for-bit (e.g. a fluid
  // solver's face velocities, a law's counters, a writer's collected history).
  // Binary, written and read by the same build; a stateless plugin keeps the
  // defaults. load_state may throw (std::exception) for a state it cannot
  // read; the restart then stops with that message.
  virtual void save_state(std::ostream&) const {}
  virtual void load_state(std::istream&) {}
};

struct PluginInfo {
  int api_version;
  const char* kind;     // "contact", "drag", "fluid" or "output"
  const char* name;     // what a run file writes: model = NAME
  const char* version;
  const char* summary;  // one line
  void (*declare)(ParamSpecs&);
  Plugin* (*create)(const ParamSet&, const PluginContext&);  // may throw std::invalid_argument
  // Contact models: the material keys of [type.NAME] and the walls (none for
  // other kinds).
  void (*declare_material)(MaterialKeys&);
};

namespace detail {
template <class T, class = void>
struct has_material_keys : std::false_type {};
template <class T>
struct has_material_keys<T, std::void_t<decltype(T::declare_material(std::declval<MaterialKeys&>()))>>
    : std::true_type {};
// CLASS::declare_material when the class has one; nothing otherwise.
template <class T>
void declare_material_of(MaterialKeys& keys) {
  if constexpr (has_material_keys<T>::value) T::declare_material(keys);
  else (void)keys;
}
}  // namespace detail

}  // namespace ovoid

// CLASS must provide `static void declare(ovoid::ParamSpecs&)` and a
// constructor `CLASS(const ovoid::ParamSet&, const ovoid::PluginContext&)`;
// a contact model also `static void declare_material(ovoid::MaterialKeys&)`.
#define OVOID_PLUGIN(CLASS, KIND, NAME, VERSION, SUMMARY)                                   \
  namespace {                                                                               \
  ::ovoid::Plugin* ovoid_create_plugin(const ::ovoid::ParamSet& p,                          \
                                       const ::ovoid::PluginContext& c) {                   \
    return new CLASS(p, c);                                                                 \
  }                                                                                         \
  void ovoid_declare_plugin(::ovoid::ParamSpecs& s) { CLASS::declare(s); }                  \
  void ovoid_declare_material(::ovoid::MaterialKeys& k) {                                   \
    ::ovoid::detail::declare_material_of<CLASS>(k);                                         \
  }                                                                                         \
  }                                                                                         \
  extern "C" {                                                                              \
  const int ovoid_api_version_value = OVOID_API_VERSION;                                    \
  const ::ovoid::PluginInfo ovoid_plugin_info_value = {                                     \
      OVOID_API_VERSION, KIND, NAME, VERSION, SUMMARY, &ovoid_declare_plugin,               \
      &ovoid_create_plugin, &ovoid_declare_material};                                       \
  }                                                                                         \
  BOOST_DLL_ALIAS_SECTIONED(ovoid_api_version_value, ovoid_api_version, ovoid)              \
  BOOST_DLL_ALIAS_SECTIONED(ovoid_plugin_info_value, ovoid_plugin, ovoid)                    \
  /* The name as a section of its own, "ovoid.name." NAME: the registry reads it */          \
  /* from the file, before loading, so a misnamed library runs none of its code. */         \
  extern "C" __attribute__((section("ovoid.name." NAME), used))                               \
  const char ovoid_plugin_name_section[] = NAME;
