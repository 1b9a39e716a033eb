#include "pressure_ksp.hpp"

#include <petscdmda.h>
#include <petscksp.h>

#include <algorithm>

#include "../common/fluid_common.hpp"
#include "ovoid/errors.hpp"
#include "petsc_runtime.hpp"

namespace ovoid::fluid {

const std::vector<std::string>& ksp_types() {
  static const std::vector<std::string> types{"cg", "gmres", "fgmres", "bcgs"};
  return types;
}

const std::vector<std::string>& pc_types() {
#ifdef PETSC_HAVE_HYPRE
  static const std::vector<std::string> types{"hypre", "gamg", "jacobi", "sor", "bjacobi", "icc", "none"};
#else
  static const std::vector<std::string> types{"gamg", "jacobi", "sor", "bjacobi", "icc", "none"};
#endif
  return types;
}

struct KspPressure::Impl {
  MacGrid grid;
  KspChoice choice;
  DM da = nullptr;
  Mat A = nullptr;
  Vec b = nullptr, x = nullptr;
  KSP ksp = nullptr;
  PetscInt xs = 0, ys = 0, zs = 0, xm = 0, ym = 0, zm = 0;  // this rank's cells
  bool user_rtol = false;        // -pressure_ksp_rtol given: it wins over the plugin's
  double rtol = -1;              // the relative tolerance the KSP has now
  int steps_on_setup = 0;        // matrices since the last preconditioner set-up
  int setups = 0;
  bool reusing = false;          // the matrix now has a preconditioner set up for an earlier one
  int fresh_iterations = 0;      // most iterations of a solve with a fresh set-up
  bool stale = false;            // a kept set-up let the iterations grow: set up at the next matrix
  int last_iterations = 0;       // of the last KSPSolve

  ~Impl() {
    if (!petsc_running()) return;  // PETSc already ended at exit: nothing left to free
    KSPDestroy(&ksp);
    VecDestroy(&x);
    VecDestroy(&b);
    MatDestroy(&A);
    DMDestroy(&da);
  }
  void create_grid();
  void create_solver();
  // Row of cell (i, j, k): its faces' eps A d, each on the diagonal and, with
  // minus sign, in the column of the cell across (none at the outlet).
  void set_row(const std::array<FaceField, 3>& faces, int i, int j, int k);
  void renew();  // the next solve sets the preconditioner up anew
  KSPConvergedReason solve_once();
  void set_rhs(const std::vector<double>& imbalance);  // b = -imbalance on this rank's cells
  void get_solution(std::vector<double>& correction) const;
  std::size_t cell(PetscInt i, PetscInt j, PetscInt k) const {
    return grid.cell(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
  }
};

void KspPressure::Impl::create_grid() {
  petsc_check(DMDACreate3d(PETSC_COMM_WORLD, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE,
                           DMDA_STENCIL_STAR, grid.n[0], grid.n[1], grid.n[2], PETSC_DECIDE, PETSC_DECIDE,
                           PETSC_DECIDE, 1, 1, nullptr, nullptr, nullptr, &da),
              "DMDACreate3d (pressure grid)");
  petsc_check(DMSetUp(da), "DMSetUp");
  petsc_check(DMDAGetCorners(da, &xs, &ys, &zs, &xm, &ym, &zm), "DMDAGetCorners");
  petsc_check(DMCreateMatrix(da, &A), "DMCreateMatrix");
  // The pattern is the stencil's, fixed: a value outside it is a bug.
  petsc_check(MatSetOption(A, MAT_NEW_NONZERO_LOCATION_ERR, PETSC_TRUE), "MatSetOption");
  petsc_check(MatSetOption(A, MAT_SPD, PETSC_TRUE), "MatSetOption");
  petsc_check(MatSetOption(A, MAT_SPD_ETERNAL, PETSC_TRUE), "MatSetOption");
  petsc_check(DMCreateGlobalVector(da, &b), "DMCreateGlobalVector");
  petsc_check(VecDuplicate(b, &x), "VecDuplicate");
}

void KspPressure::Impl::create_solver() {
  petsc_check(KSPCreate(PETSC_COMM_WORLD, &ksp), "KSPCreate");
  petsc_check(KSPSetOptionsPrefix(ksp, "pressure_"), "KSPSetOptionsPrefix");
  petsc_check(KSPSetType(ksp, choice.ksp.c_str()), "KSPSetType " + choice.ksp);
  PC pc = nullptr;
  petsc_check(KSPGetPC(ksp, &pc), "KSPGetPC");
  petsc_check(PCSetType(pc, choice.pc.c_str()), "PCSetType " + choice.pc);
#ifdef PETSC_HAVE_HYPRE  // (a PETSc without hypre has no PCHYPRESetType; pc_types() then offers no hypre)
  if (choice.pc == "hypre") petsc_check(PCHYPRESetType(pc, "boomeramg"), "PCHYPRESetType boomeramg");
#endif
  // Converge on the true residual |b - A x| / |b|, as Eigen's CG does, so the
  // plugin's tolerance means the same with every preconditioner; CG measures
  // it with the preconditioner on the left, the others need it on the right.
  if (choice.ksp != "cg") petsc_check(KSPSetPCSide(ksp, PC_RIGHT), "KSPSetPCSide");
  petsc_check(KSPSetNormType(ksp, KSP_NORM_UNPRECONDITIONED), "KSPSetNormType");
  petsc_check(KSPSetFromOptions(ksp), "KSPSetFromOptions (options -pressure_...)");
  PetscBool given = PETSC_FALSE;
  petsc_check(PetscOptionsHasName(nullptr, "pressure_", "-ksp_rtol", &given), "PetscOptionsHasName");
  user_rtol = given;
}

KspPressure::KspPressure(const MacGrid& grid, const KspChoice& choice) : impl_(std::make_unique<Impl>()) {
  ensure_petsc();
  impl_->grid = grid;
  impl_->choice = choice;
  impl_->create_grid();
  impl_->create_solver();
}

KspPressure::~KspPressure() = default;

void KspPressure::Impl::set_row(const std::array<FaceField, 3>& faces, int i, int j, int k) {
  MatStencil row{}, cols[7]{};
  PetscScalar values[7]{};
  row.i = i;
  row.j = j;
  row.k = k;
  int n = 1;  // cols[0]: the diagonal
  double diagonal = 0;
  const std::array<int, 3> c{i, j, k};
  for (int d = 0; d < 3; ++d) {
    if (!grid.solved(d)) continue;
    const FaceField& F = faces[d];
    for (int side = 0; side < 2; ++side) {  // the face below, then the face above along d
      std::array<int, 3> f = c;
      f[d] += side;
      const std::size_t face = grid.face(d, f);
      if (F.fixed[face]) continue;  // wall or inlet: no correction through it
      const double a = F.eps[face] * grid.area[d] * F.d[face];
      diagonal += a;
      if (side == 1 && F.up_cell[face] < 0) continue;  // outlet: p' = 0 beyond it
      std::array<int, 3> across = c;
      across[d] += side == 0 ? -1 : 1;
      cols[n].i = across[0];
      cols[n].j = across[1];
      cols[n].k = across[2];
      values[n++] = -a;
    }
  }
  cols[0] = row;
  values[0] = diagonal;
  petsc_check(MatSetValuesStencil(A, 1, &row, n, cols, values, INSERT_VALUES), "MatSetValuesStencil");
}

void KspPressure::set_matrix(const std::array<FaceField, 3>& faces) {
  Impl& m = *impl_;
  for (PetscInt k = m.zs; k < m.zs + m.zm; ++k)
    for (PetscInt j = m.ys; j < m.ys + m.ym; ++j)
      for (PetscInt i = m.xs; i < m.xs + m.xm; ++i)
        m.set_row(faces, static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
  petsc_check(MatAssemblyBegin(m.A, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  petsc_check(MatAssemblyEnd(m.A, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  // Within a fluid step the matrix is fixed, so its one set-up serves every
  // outer iteration; across steps it changes with porosity and drag, and is
  // set up anew every `pc_reuse_steps` steps, or sooner when the kept one
  // lets the iterations grow (solve()). A preconditioner of a nearby SPD
  // matrix is still SPD: CG converges with it, only perhaps more slowly.
  const bool keep = m.setups > 0 && !m.stale && ++m.steps_on_setup < m.choice.pc_reuse_steps;
  if (!keep) m.renew();
  m.reusing = keep;
  petsc_check(KSPSetReusePreconditioner(m.ksp, m.reusing ? PETSC_TRUE : PETSC_FALSE),
              "KSPSetReusePreconditioner");
  petsc_check(KSPSetOperators(m.ksp, m.A, m.A), "KSPSetOperators");
}

int KspPressure::solve(const std::vector<double>& imbalance, double relative_tolerance,
                       std::vector<double>& correction) {
  Impl& m = *impl_;
  if (!m.user_rtol && relative_tolerance != m.rtol) {
    petsc_check(KSPSetTolerances(m.ksp, relative_tolerance, PETSC_DEFAULT, PETSC_DEFAULT, PETSC_DEFAULT),
                "KSPSetTolerances");
    m.rtol = relative_tolerance;
  }
  m.set_rhs(imbalance);
  KSPConvergedReason reason = m.solve_once();
  int iterations = m.last_iterations;
  if (reason < 0 && m.reusing) {  // a preconditioner kept from earlier steps no longer serves: set it up anew
    m.renew();
    petsc_check(KSPSetReusePreconditioner(m.ksp, PETSC_FALSE), "KSPSetReusePreconditioner");
    petsc_check(KSPSetOperators(m.ksp, m.A, m.A), "KSPSetOperators");
    reason = m.solve_once();
    iterations += m.last_iterations;
  }
  // A kept set-up is worth it while it saves more than it costs in
  // iterations: once a solve needs twice those of a fresh one (and 2 more),
  // the next matrix gets a new set-up.
  if (!m.reusing)
    m.fresh_iterations = std::max(m.fresh_iterations, m.last_iterations);
  else if (m.last_iterations > 2 * m.fresh_iterations + 2)
    m.stale = true;
  if (reason < 0) {
    PetscReal residual = 0;
    KSPGetResidualNorm(m.ksp, &residual);
    throw RunError("fvm: the pressure correction did not converge (KSP " + std::string(KSPConvergedReasons[reason]) +
                   " after " + std::to_string(iterations) + " iterations, residual " + figure(residual) +
                   "); try another [fluid] pressure_pc, pressure_solver = direct, or a smaller coupling interval");
  }
  m.get_solution(correction);
  return iterations;
}

void KspPressure::Impl::renew() {
  reusing = false;
  stale = false;
  steps_on_setup = 0;
  fresh_iterations = 0;
  ++setups;
}

KSPConvergedReason KspPressure::Impl::solve_once() {
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;
  PetscInt n = 0;
  petsc_check(KSPSolve(ksp, b, x), "KSPSolve (pressure correction)");
  petsc_check(KSPGetConvergedReason(ksp, &reason), "KSPGetConvergedReason");
  petsc_check(KSPGetIterationNumber(ksp, &n), "KSPGetIterationNumber");
  last_iterations = static_cast<int>(n);
  return reason;
}

void KspPressure::Impl::set_rhs(const std::vector<double>& imbalance) {
  PetscScalar*** rhs = nullptr;
  petsc_check(DMDAVecGetArray(da, b, &rhs), "DMDAVecGetArray");
  for (PetscInt k = zs; k < zs + zm; ++k)
    for (PetscInt j = ys; j < ys + ym; ++j)
      for (PetscInt i = xs; i < xs + xm; ++i) rhs[k][j][i] = -imbalance[cell(i, j, k)];
  petsc_check(DMDAVecRestoreArray(da, b, &rhs), "DMDAVecRestoreArray");
}

void KspPressure::Impl::get_solution(std::vector<double>& correction) const {
  const PetscScalar*** p = nullptr;
  petsc_check(DMDAVecGetArrayRead(da, x, &p), "DMDAVecGetArrayRead");
  correction.assign(grid.cells(), 0.0);
  for (PetscInt k = zs; k < zs + zm; ++k)
    for (PetscInt j = ys; j < ys + ym; ++j)
      for (PetscInt i = xs; i < xs + xm; ++i) correction[cell(i, j, k)] = p[k][j][i];
  petsc_check(DMDAVecRestoreArrayRead(da, x, &p), "DMDAVecRestoreArrayRead");
}

int KspPressure::setups() const { return impl_->setups; }

}  // namespace ovoid::fluid
