// Pressure-correction equation of SIMPLEC on the MAC grid:
//   sum_faces eps_f A_f d_f (p'_P - p'_N) = -(net outflow of u* + (eps^{n+1} - eps^n) V / dt),
// p' = 0 at the outlet, no correction through walls and the inlet. The matrix
// is symmetric positive definite with a fixed pattern, so the pattern is
// analysed once; the values are set (and factorised) once per fluid step,
// since the converged fields do not depend on d as long as the matrix and
// the velocity correction use the same d.
// Solver choice: with PETSc (OVOID_MPI builds) by default PETSc's KSP
// (pressure_ksp.hpp: CG with BoomerAMG, on a DMDA ready for ranks); Eigen's:
// a sparse Cholesky (SimplicialLDLT, fill-reducing ordering)
// up to `direct_limit` cells - on the seed's 10 x 1 x 30 grid one numeric
// factorisation costs microseconds and solves exactly; above it, conjugate
// gradients with an incomplete-Cholesky preconditioner, whose memory stays
// proportional to the cells in 3-D where Cholesky fill grows fast.
#pragma once
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "mac_grid.hpp"
#ifdef OVOID_HAVE_PETSC
#include "pressure_ksp.hpp"
#endif

namespace ovoid::fluid {

// automatic: Eigen direct up to direct_limit cells, Eigen CG above; ksp: PETSc.
enum class PressureSolver { automatic, direct, iterative, ksp };

class PressureCorrection {
 public:
  PressureCorrection();
  ~PressureCorrection();
  PressureCorrection(PressureCorrection&&) noexcept;
  PressureCorrection& operator=(PressureCorrection&&) noexcept;

  static constexpr std::size_t direct_limit = 20000;

#ifdef OVOID_HAVE_PETSC
  // `ksp` is read only for PressureSolver::ksp.
  void build(const MacGrid& grid, PressureSolver choice, const KspChoice& ksp = {});
  const KspPressure* ksp() const { return ksp_.get(); }
#else
  void build(const MacGrid& grid, PressureSolver choice);
#endif
  // Fills the matrix from the face coefficients d and factorises it (direct)
  // or builds the preconditioner (CG). Throws ovoid::RunError on failure.
  void factorize(const std::array<FaceField, 3>& faces);
  // Solves for p' (one per cell) from the cell imbalance (m^3/s) with the
  // last factorised matrix; returns the solver's iterations (1 if direct).
  int solve(const std::vector<double>& imbalance, double relative_tolerance,
            std::vector<double>& correction);
  bool direct() const { return direct_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool direct_ = true;
#ifdef OVOID_HAVE_PETSC
  std::unique_ptr<KspPressure> ksp_;  // null: Eigen's solvers
#endif
};

}  // namespace ovoid::fluid
