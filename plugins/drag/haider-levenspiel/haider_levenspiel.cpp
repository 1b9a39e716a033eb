// Drag plugin "haider-levenspiel": see haider_levenspiel_cd.hpp and docs/drag-laws.md.
#include "haider_levenspiel_cd.hpp"
#include "ovoid/plugin.hpp"

namespace ovoid::drag {

class HaiderLevenspiel final : public LawPlugin<haider_levenspiel::Law> {
 public:
  static void declare(ParamSpecs& specs) {
    declare_porosity_range(specs, "0.3", "1", "range of Di Felice's voidage function");
  }
  HaiderLevenspiel(const ParamSet& p, const PluginContext&) : LawPlugin({}, porosity_range(p)) {}
};

}  // namespace ovoid::drag

OVOID_PLUGIN(ovoid::drag::HaiderLevenspiel, "drag", "haider-levenspiel", "1.0",
             "Haider & Levenspiel (1989) four-parameter C_D from sphericity, Di Felice voidage")
