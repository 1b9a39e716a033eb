// The one place where ovoid starts and stops PETSc (and through it MPI).
// PETSc is started lazily, once per process, by the first solver that needs
// it (`ensure_petsc`), so scenes without the fvm solver's KSP never touch
// MPI, and a program started without mpirun runs as an MPI singleton.
// When the kernel starts MPI itself (mpirun), PETSc finds it running and
// leaves MPI's end to whoever began it.
#pragma once
#include <petscsys.h>

#include <string>

namespace ovoid::fluid {

// Starts PETSc on PETSC_COMM_WORLD if it is not running yet (PetscInitialized
// false): without PETSc's signal handlers (the kernel's SIGINT/SIGTERM/SIGHUP
// handlers write the checkpoint) and without .petscrc files, with the
// environment's PETSC_OPTIONS; registers the end at process exit. Throws
// ovoid::RunError if PETSc cannot start.
void ensure_petsc();

// True while PETSc objects may be created or destroyed (started, not ended).
bool petsc_running();

// Throws ovoid::RunError("fvm: PETSc WHAT failed: <PETSc's message>") unless
// `code` is 0.
void petsc_check(PetscErrorCode code, const std::string& what);

}  // namespace ovoid::fluid
