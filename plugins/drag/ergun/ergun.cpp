// Drag plugin "ergun": see ergun_k.hpp and docs/drag-laws.md.
#include "ergun_k.hpp"
#include "ovoid/plugin.hpp"

namespace ovoid::drag {

class Ergun final : public LawPlugin<ergun::Law> {
 public:
  static void declare(ParamSpecs& specs) {
    specs.push_back(real("a", "150", "-", "viscous constant (Ergun 150; Wu 2001: 102.93)").positive());
    specs.push_back(real("b", "1.75", "-", "inertial constant (Ergun 1.75; Wu 2001: 2.5)").at_least(0));
    declare_porosity_range(specs, "0.2", "0.8",
                           "Ergun is a packed-bed law; use gidaspow where the bed dilutes");
  }
  Ergun(const ParamSet& p, const PluginContext&) : LawPlugin(make_law(p), porosity_range(p)) {}

 private:
  static ergun::Law make_law(const ParamSet& p) {
    ergun::Law law;
    law.constants = {p.real("a"), p.real("b")};
    return law;
  }
};

}  // namespace ovoid::drag

OVOID_PLUGIN(ovoid::drag::Ergun, "drag", "ergun", "1.0",
             "Ergun (1952) packed-bed drag with sphericity, a and b as parameters (Wu: 102.93, 2.5)")
