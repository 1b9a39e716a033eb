// Stokes drag on an isolated sphere of diameter d_v: F = 3 pi mu_f d_v (u - v),
// i.e. K = 3 pi mu_f d_v, valid for Re << 1. An example of an out-of-tree plugin.
#include <cmath>

#include <ovoid/drag.hpp>

namespace {
class Stokes : public ovoid::DragLaw {
 public:
  Stokes(const ovoid::ParamSet& p, const ovoid::PluginContext&) : factor_(p.real("factor")) {}
  static void declare(ovoid::ParamSpecs& s) {
    s.push_back(ovoid::real("factor", "1", "-", "multiplies the Stokes drag").positive());
  }
  // const: the kernel's threads call it at once, each on its own batch.
  void compute(const ovoid::DragContext& ctx, const ovoid::DragBatch& b) const override {
    for (std::size_t i = 0; i < b.count; ++i) {
      const double d_v = ctx.particles->types[b.type[i]].d_v;
      b.drag_coefficient[i] = factor_ * 3 * M_PI * ctx.gas.viscosity * d_v;
    }
    if (b.tally) b.tally->evaluations += b.count;
  }

 private:
  double factor_;
};
}  // namespace

OVOID_PLUGIN(Stokes, "drag", "stokes", "1.0", "Stokes drag 3 pi mu d_v (Re << 1)")
