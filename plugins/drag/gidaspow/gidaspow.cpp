// Drag plugin "gidaspow": see gidaspow_k.hpp and docs/drag-laws.md.
#include "gidaspow_k.hpp"
#include "ovoid/plugin.hpp"

namespace ovoid::drag {

class Gidaspow final : public LawPlugin<gidaspow::Law> {
 public:
  static void declare(ParamSpecs& specs) {
    specs.push_back(real("switch_porosity", "0.8", "-", "Ergun below, Wen & Yu at and above")
                        .range(0.3, 1));
    declare_porosity_range(specs, "0.2", "1", "Ergun's packed-bed data end near 0.26");
  }
  Gidaspow(const ParamSet& p, const PluginContext&) : LawPlugin(make_law(p), porosity_range(p)) {}

 private:
  static gidaspow::Law make_law(const ParamSet& p) {
    gidaspow::Law law;
    law.switch_porosity = p.real("switch_porosity");
    return law;
  }
};

}  // namespace ovoid::drag

OVOID_PLUGIN(ovoid::drag::Gidaspow, "drag", "gidaspow", "1.0",
             "Gidaspow (1994): Ergun below porosity 0.8, Wen & Yu above")
