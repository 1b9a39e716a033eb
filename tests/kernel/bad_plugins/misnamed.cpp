// A plugin whose file (ovoid-misnamed.so) and declared name (other-name)
// differ, with code that runs when the library is loaded: the registry must
// refuse it from its export table, before any of that code runs.
#include <cstdlib>

#include "ovoid/drag.hpp"

namespace {
struct AbortsWhenLoaded {
  AbortsWhenLoaded() { std::abort(); }
} const aborts_when_loaded;

class OtherName : public ovoid::DragLaw {
 public:
  OtherName(const ovoid::ParamSet&, const ovoid::PluginContext&) {}
  static void declare(ovoid::ParamSpecs&) {}
  void compute(const ovoid::DragContext&, const ovoid::DragBatch&) const override {}
};
}  // namespace

OVOID_PLUGIN(OtherName, "drag", "other-name", "0", "its file says another name")
