// A plugin whose code needs a symbol nothing provides: loading with RTLD_NOW fails.
#include "ovoid/drag.hpp"

extern "C" double ovoid_symbol_that_does_not_exist(double);

namespace {
class Unresolved : public ovoid::DragLaw {
 public:
  Unresolved(const ovoid::ParamSet&, const ovoid::PluginContext&) {}
  static void declare(ovoid::ParamSpecs&) {}
  void compute(const ovoid::DragContext&, const ovoid::DragBatch& b) const override {
    for (std::size_t i = 0; i < b.count; ++i) b.drag_coefficient[i] = ovoid_symbol_that_does_not_exist(1.0);
  }
};
}  // namespace

OVOID_PLUGIN(Unresolved, "drag", "unresolved", "0", "needs a missing symbol")
