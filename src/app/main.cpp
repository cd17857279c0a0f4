// undex: the driver. Options -> scene -> run -> summary. Every choice is a PETSc option.
#include <petscsys.h>

#include "app/driver.hpp"
#include "core/error.hpp"
#include "core/options.hpp"

static const char kHelp[] =
    "undex: underwater contact explosions against ship structures (SPH fluid, SPH/FEM shells).\n"
    "Usage: undex [-options_file cases/<name>/case.yaml] [-option value ...]; -help lists all.\n";

int main(int argc, char** argv) {
  // Options files are loaded after the error handler is in place, so a bad file gets one line.
  std::vector<std::string> options_files = undex::ExtractOptionsFiles(&argc, argv);
  if (PetscInitialize(&argc, &argv, nullptr, kHelp)) return 1;
  PetscErrorCode ierr = undex::InstallErrorHandler();
  if (!ierr) ierr = undex::InsertOptionsFiles(PETSC_COMM_WORLD, options_files, argc, argv);
  if (!ierr) ierr = undex::CheckFiniteNumbers(PETSC_COMM_WORLD);
  if (!ierr) ierr = undex::RunDriver(PETSC_COMM_WORLD, options_files);
  const PetscErrorCode finalize_error = PetscFinalize();
  return (ierr || finalize_error) ? 1 : 0;
}
