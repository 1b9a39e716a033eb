// Drag plugin "di-felice": Di Felice (1994) for spheres, and for ellipsoids
// through d_v as in the seed. See di_felice_cd.hpp and docs/drag-laws.md.
#include "di_felice_cd.hpp"
#include "ovoid/plugin.hpp"

namespace ovoid::drag {

class DiFelice final : public LawPlugin<di_felice::Law> {
 public:
  static void declare(ParamSpecs& specs) {
    declare_porosity_range(specs, "0.3", "1", "Di Felice fitted suspensions from dense to dilute");
  }
  DiFelice(const ParamSet& p, const PluginContext&) : LawPlugin({}, porosity_range(p)) {}
};

}  // namespace ovoid::drag

OVOID_PLUGIN(ovoid::drag::DiFelice, "drag", "di-felice", "1.0",
             "Di Felice (1994): Dallavalle sphere C_D with the eps^-chi(Re) voidage function")
