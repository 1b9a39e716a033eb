// The pressure-correction equation solved by PETSc's KSP (CG with hypre
// BoomerAMG by default). The matrix lives on a 3-D DMDA over the fvm grid's
// cells (star stencil, width 1) on PETSC_COMM_WORLD, each rank setting the
// rows of the cells it owns (MatSetValuesStencil), so the same code serves a
// grid decomposed over ranks. The matrix is the one of pressure_correction.hpp:
// p' = 0 at the outlet, no correction through walls and the inlet.
// The KSP has the options prefix `pressure_`: PETSC_OPTIONS such as
// "-pressure_ksp_monitor" or "-pressure_pc_type gamg" reach it.
#pragma once
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "mac_grid.hpp"

namespace ovoid::fluid {

struct KspChoice {
  std::string ksp = "cg";     // a KSPType: cg, gmres, fgmres, bcgs
  std::string pc = "hypre";   // a PCType; hypre means BoomerAMG
  int pc_reuse_steps = 1;     // fluid steps one preconditioner set-up serves
};

// The KSP types and preconditioners the run file accepts (the first is the default).
const std::vector<std::string>& ksp_types();
const std::vector<std::string>& pc_types();

class KspPressure {
 public:
  // Starts PETSc if needed (ensure_petsc). Throws ovoid::RunError on failure.
  KspPressure(const MacGrid& grid, const KspChoice& choice);
  ~KspPressure();
  KspPressure(const KspPressure&) = delete;
  KspPressure& operator=(const KspPressure&) = delete;

  // Sets the matrix values from the face coefficients d (the pattern stays);
  // the preconditioner is set up at the next solve, or reused.
  void set_matrix(const std::array<FaceField, 3>& faces);
  // Solves for p' from the cell imbalance (m^3/s) to the relative true
  // residual |b - A p'| / |b| < relative_tolerance, from p' = 0; returns
  // the iterations. Throws ovoid::RunError if KSP did not converge.
  int solve(const std::vector<double>& imbalance, double relative_tolerance,
            std::vector<double>& correction);
  // Total preconditioner set-ups so far (for tests and benchmarks).
  int setups() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace ovoid::fluid
