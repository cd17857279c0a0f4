// The SPH shell's particles from the structure's options (-shell_*): one particle per vertex of
// the mesh the FEM shell would use (the built-in plate or the Gmsh mesh), with the vertex's share
// of the adjacent cells' area, their area-weighted normal, its part, boundary sets and loads.
#pragma once
#include <petscsys.h>

#include <vector>

#include "fem/shell_solver.hpp"
#include "sph_shell/sph_shell_solver.hpp"

namespace undex {

// Builds the model on every rank (rank 0 reads the mesh, the others receive it). Errors name the
// option: too few particles across the built-in plate, a part thicker than it is wide, a mesh
// without shell cells. Collective.
PetscErrorCode BuildSphShellModel(MPI_Comm comm, const fem::ShellSettings& settings,
                                  sph_shell::ShellModel* model);

// Reads the SPH shell's own numerics (-sph_shell_*) and the shared -shell_nip and
// -shell_shear_correction from the settings. Collective; errors name the option and the limit.
PetscErrorCode ReadSphShellNumerics(MPI_Comm comm, const fem::ShellSettings& settings,
                                    sph_shell::ShellNumerics* numerics);

// The failed particles (damage 1 at the failure fraction of their points; their bonds broken):
// their count and reference area over the model, and where `failed` is given each particle's
// flag (the model's order, every rank). Collective.
PetscErrorCode SphShellFailedParticles(const sph_shell::SphShellSolver& solver,
                                       const sph_shell::ShellModel& model, std::vector<int>* failed,
                                       long* count, double* area);

}  // namespace undex
