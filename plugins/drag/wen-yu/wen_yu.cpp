// Drag plugin "wen-yu": see wen_yu_cd.hpp and docs/drag-laws.md.
#include "ovoid/plugin.hpp"
#include "wen_yu_cd.hpp"

namespace ovoid::drag {

class WenYu final : public LawPlugin<wen_yu::Law> {
 public:
  static void declare(ParamSpecs& specs) {
    declare_porosity_range(specs, "0.3", "1", "Wen & Yu fitted fluidised suspensions");
  }
  WenYu(const ParamSet& p, const PluginContext&) : LawPlugin({}, porosity_range(p)) {}
};

}  // namespace ovoid::drag

OVOID_PLUGIN(ovoid::drag::WenYu, "drag", "wen-yu", "1.0",
             "Wen & Yu (1966) sphere C_D with the eps^-2.65 voidage factor")
