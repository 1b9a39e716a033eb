// MPI's start and end, owned by the kernel when a run is launched by mpirun
// (mpiexec). A run started without it is one rank and never touches MPI,
// so it needs no MPI at all and stays what it was. PETSc (the fvm plugin's
// petsc_runtime) then finds MPI running and leaves its end to this session.
#pragma once
#include <string>

namespace ovoid {

class MpiSession {
 public:
  // Starts MPI (threads: funnelled, only the team's leader calls MPI) when
  // the process was launched by mpirun; otherwise does nothing.
  MpiSession();
  ~MpiSession();  // MPI_Finalize, if this session started MPI
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  static int rank() { return rank_; }
  static int size() { return size_; }
  // The environment of a process that mpirun launched (Open MPI, PMIx, MPICH).
  static bool launched_by_mpirun();
  // Why this process cannot run as one of several ranks ("" when it can):
  // a build without MPI launched by mpirun would run the whole scene once
  // per process, each writing the same files.
  static std::string problem();

 private:
  bool started_ = false;
  static int rank_, size_;
};

}  // namespace ovoid
