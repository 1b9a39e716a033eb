#include "pressure_correction.hpp"

// GCC 12 reports its own AVX-512 intrinsics (inlined by Eigen's packet code,
// with OVOID_NATIVE on such a machine) as maybe uninitialized: a known false
// positive of that compiler, silenced for Eigen alone.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#pragma GCC diagnostic pop

#include <algorithm>
#include <string>

#include "../common/fluid_common.hpp"
#include "ovoid/errors.hpp"
#ifdef OVOID_HAVE_PETSC
#include "petsc_runtime.hpp"
#endif

namespace ovoid::fluid {

namespace {
using SpMat = Eigen::SparseMatrix<double>;

// A face that carries a correction, with the matrix slots it adds into.
struct FaceSlot {
  int dir = 0;
  std::size_t face = 0;
  std::ptrdiff_t low_diag = -1, up_diag = -1;    // value slots of (L,L), (U,U)
  std::ptrdiff_t low_up = -1, up_low = -1;       // (L,U), (U,L); -1 at the outlet
};
}  // namespace

struct PressureCorrection::Impl {
  MacGrid grid;
  SpMat A;
  std::vector<FaceSlot> slots;
  Eigen::VectorXd rhs, x;
  Eigen::SimplicialLDLT<SpMat> cholesky;
  Eigen::ConjugateGradient<SpMat, Eigen::Lower | Eigen::Upper, Eigen::IncompleteCholesky<double>> cg;

  std::ptrdiff_t slot(std::size_t r, std::size_t c) {
    return &A.coeffRef(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) - A.valuePtr();
  }
};

PressureCorrection::PressureCorrection() : impl_(std::make_unique<Impl>()) {}
PressureCorrection::~PressureCorrection() = default;
PressureCorrection::PressureCorrection(PressureCorrection&&) noexcept = default;
PressureCorrection& PressureCorrection::operator=(PressureCorrection&&) noexcept = default;

#ifdef OVOID_HAVE_PETSC
void PressureCorrection::build(const MacGrid& g, PressureSolver choice, const KspChoice& ksp) {
  if (choice == PressureSolver::ksp) {
    // KspPressure solves on every rank of the DMDA, each its own cells; the
    // fvm's scene still runs whole on each rank, so it must be one.
    ensure_petsc();
    PetscMPIInt ranks = 1;
    MPI_Comm_size(PETSC_COMM_WORLD, &ranks);
    if (ranks > 1)
      throw RunError("fvm: the scene runs on " + std::to_string(ranks) +
                     " MPI ranks, but ovoid does not split a gas scene over ranks yet; run it without mpirun "
                     "(one rank)");
    ksp_ = std::make_unique<KspPressure>(g, ksp);
    direct_ = false;
    return;
  }
  ksp_.reset();
#else
void PressureCorrection::build(const MacGrid& g, PressureSolver choice) {
#endif
  Impl& m = *impl_;
  m.grid = g;
  const std::size_t n = g.cells();
  std::vector<Eigen::Triplet<double>> pattern;
  std::vector<std::array<std::ptrdiff_t, 2>> ends;  // cells (L, U) per slot, U = -1 at the outlet
  m.slots.clear();
  for (int d = 0; d < 3; ++d)
    for (std::size_t f = 0; f < g.faces(d); ++f) {
      const auto ijk = g.face_ijk(d, f);
      if (g.fixed(d, ijk)) continue;
      auto low = ijk;
      low[d] -= 1;
      const auto L = static_cast<std::ptrdiff_t>(g.cell(low));
      const std::ptrdiff_t U = g.is_outlet(d, ijk) ? -1 : static_cast<std::ptrdiff_t>(g.cell(ijk));
      pattern.emplace_back(L, L, 0.0);
      if (U >= 0) {
        pattern.emplace_back(U, U, 0.0);
        pattern.emplace_back(L, U, 0.0);
        pattern.emplace_back(U, L, 0.0);
      }
      m.slots.push_back({d, f});
      ends.push_back({L, U});
    }
  m.A.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  m.A.setFromTriplets(pattern.begin(), pattern.end());
  m.A.makeCompressed();
  for (std::size_t s = 0; s < m.slots.size(); ++s) {
    const auto [L, U] = ends[s];
    const auto l = static_cast<std::size_t>(L);
    m.slots[s].low_diag = m.slot(l, l);
    if (U < 0) continue;
    const auto u = static_cast<std::size_t>(U);
    m.slots[s].up_diag = m.slot(u, u);
    m.slots[s].low_up = m.slot(l, u);
    m.slots[s].up_low = m.slot(u, l);
  }
  m.rhs.setZero(static_cast<Eigen::Index>(n));
  m.x.setZero(static_cast<Eigen::Index>(n));
  direct_ = choice == PressureSolver::direct ||
            (choice == PressureSolver::automatic && n <= direct_limit);
  if (direct_) m.cholesky.analyzePattern(m.A);
}

void PressureCorrection::factorize(const std::array<FaceField, 3>& faces) {
#ifdef OVOID_HAVE_PETSC
  if (ksp_) return ksp_->set_matrix(faces);
#endif
  Impl& m = *impl_;
  double* v = m.A.valuePtr();
  std::fill(v, v + m.A.nonZeros(), 0.0);
  for (const FaceSlot& s : m.slots) {
    const FaceField& F = faces[s.dir];
    const double c = F.eps[s.face] * m.grid.area[s.dir] * F.d[s.face];
    v[s.low_diag] += c;
    if (s.up_diag < 0) continue;
    v[s.up_diag] += c;
    v[s.low_up] -= c;
    v[s.up_low] -= c;
  }
  if (direct_) {
    m.cholesky.factorize(m.A);
    if (m.cholesky.info() != Eigen::Success)
      throw RunError("fvm: the pressure-correction matrix is not positive definite "
                     "(porosity or drag out of range?)");
  } else {
    m.cg.compute(m.A);
    if (m.cg.info() != Eigen::Success)
      throw RunError("fvm: incomplete Cholesky of the pressure-correction matrix failed; "
                     "try [fluid] pressure_solver = direct");
  }
}

int PressureCorrection::solve(const std::vector<double>& imbalance, double relative_tolerance,
                              std::vector<double>& correction) {
#ifdef OVOID_HAVE_PETSC
  if (ksp_) return ksp_->solve(imbalance, relative_tolerance, correction);
#endif
  Impl& m = *impl_;
  for (std::size_t i = 0; i < imbalance.size(); ++i) m.rhs[static_cast<Eigen::Index>(i)] = -imbalance[i];
  int iterations = 1;
  if (direct_) {
    m.x = m.cholesky.solve(m.rhs);
  } else {
    m.cg.setTolerance(relative_tolerance);
    m.cg.setMaxIterations(static_cast<Eigen::Index>(10 * m.rhs.size() + 100));
    m.x = m.cg.solve(m.rhs);
    iterations = static_cast<int>(m.cg.iterations());
    if (m.cg.info() != Eigen::Success)
      throw RunError("fvm: pressure correction did not converge in " + std::to_string(iterations) +
                     " CG iterations (error " + figure(m.cg.error()) +
                     "); try [fluid] pressure_solver = direct or a smaller coupling interval");
  }
  correction.assign(m.x.data(), m.x.data() + m.x.size());
  return iterations;
}

}  // namespace ovoid::fluid
