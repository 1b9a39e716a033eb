# OVOID_MPI: the fvm pressure equation is solved by PETSc's KSP over MPI
# (Debian: petsc-dev, which brings OpenMPI and hypre). Defines the target
# ovoid::petsc (PETSc with its MPI) when on; off keeps Eigen's solvers alone.
option(OVOID_MPI "solve the fvm pressure equation with PETSc KSP over MPI (needs petsc-dev)" ON)
if(OVOID_MPI)
  find_package(PkgConfig)
  if(PkgConfig_FOUND)
    # Debian's petsc-dev installs both PETSc.pc and petsc.pc (the same file).
    pkg_search_module(PETSC IMPORTED_TARGET PETSc petsc)
  endif()
  if(NOT PETSC_FOUND)
    message(FATAL_ERROR "OVOID_MPI is ON but PETSc was not found through pkg-config (PETSc.pc). "
                        "Install the packages petsc-dev and pkg-config (scripts/install-deps.sh), "
                        "or configure with -DOVOID_MPI=OFF to build without MPI (Eigen solvers only).")
  endif()
  # PETSc's headers include mpi.h, which its .pc file does not point to.
  # The C interface alone (no C++ bindings) is what PETSc uses.
  set(MPI_CXX_SKIP_MPICXX ON)
  find_package(MPI COMPONENTS CXX)
  if(NOT MPI_CXX_FOUND)
    message(FATAL_ERROR "OVOID_MPI is ON but no MPI was found; install petsc-dev (it brings "
                        "libopenmpi-dev) or configure with -DOVOID_MPI=OFF.")
  endif()
  add_library(ovoid_petsc INTERFACE)
  target_link_libraries(ovoid_petsc INTERFACE PkgConfig::PETSC MPI::MPI_CXX)
  target_compile_definitions(ovoid_petsc INTERFACE OVOID_HAVE_PETSC=1)
  add_library(ovoid::petsc ALIAS ovoid_petsc)
  message(STATUS "ovoid: PETSc ${PETSC_VERSION} (fvm pressure solve by KSP)")
endif()
