// The absent fluid: packing and settling scenes without gas. It requests no
// cells, so the kernel allocates no grid, loads no drag law and skips the
// couple, fluid and fluid-force phases.
#pragma once
#include "ovoid/fluid.hpp"

namespace ovoid::fluid {

class NoFluid : public FluidSolver {
 public:
  static void declare(ParamSpecs&) {}  // no parameters
  NoFluid(const ParamSet&, const PluginContext&) {}

  GridRequest grid() const override { return {}; }
  void initialise(const FluidContext&, CellStore&) override {}
  void advance(const FluidContext&, CellStore&, double) override {}
  void monitors(const CellStore&, Figures&) const override {}
  double porosity_floor() const override { return 0; }  // no cells to clamp
};

}  // namespace ovoid::fluid
