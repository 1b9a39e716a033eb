// The fvm's pressure-correction equation solved by PETSc's KSP (CG with
// BoomerAMG) on as many ranks as mpirun starts, each rank setting and
// reading its own cells of the DMDA. Rank 0 gathers the solution and
// compares it with Eigen's sparse Cholesky of the same matrix on one
// process (the reference), and writes what it found:
//   ksp_probe OUT.json
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <vector>

#include <nlohmann/json.hpp>

#include "ksp_test_support.hpp"
#include "pressure_ksp.hpp"

using namespace ovoid::fluid;
using namespace ovoid::fluid::ksp_test;

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const Coefficients c = bed_coefficients(12, 10, 16, 7);
  const std::vector<double> b = random_imbalance(c.grid.cells(), 11);
  KspPressure ksp(c.grid, KspChoice{"cg", "hypre", 1});  // starts PETSc, and MPI under mpirun
  ksp.set_matrix(c.faces);
  std::vector<double> mine;
  const int iterations = ksp.solve(b, 1e-8, mine);  // this rank's cells, 0 elsewhere
  int rank = 0, ranks = 1;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  double owned = 0;
  for (double x : mine) owned += x != 0;
  std::vector<double> p(mine.size()), owned_by(static_cast<std::size_t>(ranks));
  MPI_Allreduce(mine.data(), p.data(), static_cast<int>(mine.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  MPI_Gather(&owned, 1, MPI_DOUBLE, owned_by.data(), 1, MPI_DOUBLE, 0, MPI_COMM_WORLD);
  if (rank != 0) return 0;
  const Solved direct = solve(c, PressureSolver::direct, {}, b, 1e-8);
  double worst = 0, scale = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    worst = std::max(worst, std::fabs(p[i] - direct.p[i]));
    scale = std::max(scale, std::fabs(direct.p[i]));
  }
  std::vector<double> r = apply_faces(c, p);
  for (std::size_t i = 0; i < r.size(); ++i) r[i] += b[i];  // A p' = -b
  nlohmann::json out;
  out["ranks"] = ranks;
  out["cells"] = p.size();
  out["cells_per_rank"] = owned_by;
  out["iterations"] = iterations;
  out["difference"] = worst / scale;
  out["residual"] = norm(r) / norm(b);
  std::ofstream(argv[1]) << out.dump(2) << "\n";
  return 0;
}
