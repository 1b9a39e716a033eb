// Drag plugin "ganser": see ganser_cd.hpp and docs/drag-laws.md.
#include <string>

#include "ganser_cd.hpp"
#include "ovoid/plugin.hpp"

namespace ovoid::drag {

class Ganser final : public LawPlugin<ganser::Law> {
 public:
  static void declare(ParamSpecs& specs) {
    specs.push_back(choice("stokes_factor", "projected", {"projected", "isometric"},
                           "K1 from each particle's projected area normal to the slip "
                           "(Ganser's non-isometric form) or from sphericity alone"));
    declare_porosity_range(specs, "0.3", "1", "range of Di Felice's voidage function");
  }
  Ganser(const ParamSet& p, const PluginContext&) : LawPlugin(make_law(p), porosity_range(p)) {}

 private:
  static ganser::Law make_law(const ParamSet& p) {
    ganser::Law law;
    law.form = p.text("stokes_factor") == "isometric" ? ganser::StokesForm::isometric
                                                      : ganser::StokesForm::projected;
    return law;
  }
};

}  // namespace ovoid::drag

OVOID_PLUGIN(ovoid::drag::Ganser, "drag", "ganser", "1.0",
             "Ganser (1993) C_D with Stokes and Newton shape factors, Di Felice voidage")
