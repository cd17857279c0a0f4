// Helpers around the PETSc options database shared by every module.
#pragma once
#include <petscsys.h>

#include <string>
#include <vector>

namespace undex {

// Inserts the options files named by -options_file (YAML when the name ends in .yaml/.yml,
// PETSc's plain format otherwise) and then re-inserts the command line, so that the command line
// wins over a file. Collective on comm. Errors name the file.
PetscErrorCode InsertOptionsFiles(MPI_Comm comm, const std::vector<std::string>& files, int argc,
                                  char** argv);

// Removes "-options_file FILE" pairs from argv (in place) and returns the files, in order, so
// that the driver can load them itself after installing its error handler.
std::vector<std::string> ExtractOptionsFiles(int* argc, char** argv);

// Fails with "-name = value is not allowed" for the first option whose value, or an item of its
// comma-separated list, is a number that is not finite (inf, -inf, nan in any spelling strtod
// reads): no option takes one, and one read unchecked would poison a run. Collective on comm.
PetscErrorCode CheckFiniteNumbers(MPI_Comm comm);

// Fails with "unknown option -name" for the first option in the database that no module read.
// Collective on comm.
PetscErrorCode CheckAllOptionsUsed(MPI_Comm comm);
// Adds a reason to CheckAllOptionsUsed's error for an unused option whose name starts with
// `prefix` (without the dash), e.g. the other structure solver's options: "fem_" with "the FEM
// shell's options are not read with -cpl_structure sph". Not collective (every rank registers
// the same).
void ExplainUnusedOptions(const std::string& prefix, const std::string& reason);

// Reads a comma-separated list of names (e.g. -materials air,water). Not found leaves `names`
// unchanged. Collective.
PetscErrorCode OptionsGetNameList(PetscOptionItems* items, const char* option, const char* help,
                                  std::vector<std::string>* names, PetscBool* set);

// "a,b,c" of the names, for help texts and messages.
std::string JoinNames(const std::vector<std::string>& names);

}  // namespace undex
