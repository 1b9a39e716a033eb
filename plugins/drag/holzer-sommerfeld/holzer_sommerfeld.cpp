// Drag plugin "holzer-sommerfeld": orientation-aware C_D, see
// holzer_sommerfeld_cd.hpp and docs/drag-laws.md.
#include "holzer_sommerfeld_cd.hpp"
#include "ovoid/plugin.hpp"

namespace ovoid::drag {

class HolzerSommerfeld final : public LawPlugin<holzer_sommerfeld::Law> {
 public:
  static void declare(ParamSpecs& specs) {
    specs.push_back(choice("second_term", "paper", {"paper", "seed"},
                           "16/Re term with the sphericity phi (Hoelzer & Sommerfeld 2008) or "
                           "with the crosswise sphericity phi_perp (as printed in the seed)"));
    declare_porosity_range(specs, "0.3", "1", "range of Di Felice's voidage function");
  }
  HolzerSommerfeld(const ParamSet& p, const PluginContext&)
      : LawPlugin(make_law(p), porosity_range(p)) {}

 private:
  static holzer_sommerfeld::Law make_law(const ParamSet& p) {
    holzer_sommerfeld::Law law;
    law.second = p.text("second_term") == "seed" ? holzer_sommerfeld::SecondTerm::seed
                                                 : holzer_sommerfeld::SecondTerm::paper;
    return law;
  }
};

}  // namespace ovoid::drag

OVOID_PLUGIN(ovoid::drag::HolzerSommerfeld, "drag", "holzer-sommerfeld", "1.0",
             "Hoelzer & Sommerfeld (2008) C_D from sphericity and orientation, Di Felice voidage")
