#include "parallel/ranks/mpi_session.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef OVOID_HAVE_MPI
#include <mpi.h>
#endif

namespace ovoid {

int MpiSession::rank_ = 0;
int MpiSession::size_ = 1;

bool MpiSession::launched_by_mpirun() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE", "MPI_LOCALNRANKS"})
    if (std::getenv(v)) return true;
  return false;
}

std::string MpiSession::problem() {
#ifdef OVOID_HAVE_MPI
  return "";
#else
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* n = std::getenv(v); n && std::atoi(n) > 1)
      return "this ovoid was built without MPI (OVOID_MPI=OFF) but mpirun started " + std::string(n) +
             " processes; run it without mpirun, or build with OVOID_MPI=ON";
  return "";
#endif
}

MpiSession::MpiSession() {
#ifdef OVOID_HAVE_MPI
  int up = 0;
  MPI_Initialized(&up);
  if (up || !launched_by_mpirun()) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw std::runtime_error("MPI could not start under mpirun");
  started_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

MpiSession::~MpiSession() {
#ifdef OVOID_HAVE_MPI
  if (!started_) return;
  int down = 0;
  MPI_Finalized(&down);
  if (!down) MPI_Finalize();
  rank_ = 0;
  size_ = 1;
#endif
}

}  // namespace ovoid
