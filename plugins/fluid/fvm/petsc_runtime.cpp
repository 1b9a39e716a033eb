#include "petsc_runtime.hpp"

#include <cstdlib>
#include <mutex>

#include "ovoid/errors.hpp"

namespace ovoid::fluid {

namespace {
// PETSc's own message of the first error of a failing call (its traceback
// printer is replaced, so a failure reaches the user once, as a RunError).
std::string last_petsc_error;  // NOLINT: PETSc's calls run on one thread

PetscErrorCode keep_message(MPI_Comm, int, const char* function, const char*, PetscErrorCode code,
                            PetscErrorType kind, const char* message, void*) {
  if (kind == PETSC_ERROR_INITIAL)
    last_petsc_error = std::string(message ? message : "") + " (in " + (function ? function : "?") + ")";
  return code;
}

// A process started without mpirun is an OpenMPI singleton. By default such
// a process forks a helper daemon (orted) and probes every transport, which
// takes most of a second; a single rank needs neither. Each default is set
// only when the user has not set it, and never under mpirun.
void singleton_defaults() {
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK")) return;
  setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
  setenv("OMPI_MCA_pml", "ob1", 0);
  setenv("OMPI_MCA_btl", "self", 0);
}

// Ends PETSc at process exit, unless MPI was already ended by its owner (a
// PETSc end after MPI_Finalize would be an MPI call after the end). PETSc
// ends MPI here only if it started it.
void end_petsc() {
  PetscBool up = PETSC_FALSE, down = PETSC_FALSE;
  int mpi_down = 0;
  if (PetscInitialized(&up) || !up || PetscFinalized(&down) || down) return;
  if (MPI_Finalized(&mpi_down) != MPI_SUCCESS || mpi_down) return;
  PetscFinalize();
}

void start_petsc() {
  singleton_defaults();
  // PetscInitialize keeps argv for the life of PETSc: static storage.
  static char name[] = "ovoid", no_signals[] = "-no_signal_handler", no_rc[] = "-skip_petscrc";
  static char* args[] = {name, no_signals, no_rc, nullptr};
  static int argc = 3;
  static char** argv = args;
  if (PetscInitialize(&argc, &argv, nullptr, nullptr) != 0)
    throw RunError("fvm: PETSc could not start (MPI initialisation failed); run with mpirun or "
                   "check the MPI installation, or use [fluid] pressure_solver = auto");
  PetscPushErrorHandler(keep_message, nullptr);
  std::atexit(end_petsc);
}
}  // namespace

void ensure_petsc() {
  static std::once_flag once;
  PetscBool up = PETSC_FALSE;
  PetscInitialized(&up);
  if (up) {  // started by someone else (the kernel under mpirun): theirs to end
    std::call_once(once, [] { PetscPushErrorHandler(keep_message, nullptr); });
    return;
  }
  std::call_once(once, start_petsc);
}

bool petsc_running() {
  PetscBool up = PETSC_FALSE, down = PETSC_FALSE;
  PetscInitialized(&up);
  PetscFinalized(&down);
  return up && !down;
}

void petsc_check(PetscErrorCode code, const std::string& what) {
  if (code == 0) return;
  std::string message = last_petsc_error;
  last_petsc_error.clear();
  if (message.empty()) {
    const char* text = nullptr;
    PetscErrorMessage(code, &text, nullptr);
    message = text ? text : "error " + std::to_string(code);
  }
  throw RunError("fvm: PETSc " + what + " failed: " + message);
}

}  // namespace ovoid::fluid
