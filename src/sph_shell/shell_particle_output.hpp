// SPH shell output: its particles as a grid of every frame of fields.h5 (positions,
// displacement, velocity, director, plastic strain, damage, stress resultants) with its XDMF
// Polyvertex grid for ParaView, and its figures and energy budget in summary.json.
#pragma once
#include <petscsys.h>

#include <functional>
#include <string>

#include "io/field_output.hpp"
#include "io/json.hpp"
#include "sph_shell/sph_shell_solver.hpp"

namespace undex::sph_shell {

// Writes the particles' current fields as group `group_path` (missing parents created) of the
// open parallel HDF5 file, with the attribute time; *ok false where an HDF5 call failed on this
// rank. Collective.
PetscErrorCode WriteShellParticlesGroup(hid_t file, const std::string& group_path,
                                        const SphShellSolver& solver, double time, bool* ok);
// The XDMF <Grid> (Polyvertex) of such a group of n_particles particles.
std::string ShellParticlesXdmfGrid(const std::string& name, const std::string& h5_file_name,
                                   const std::string& group_path, long n_particles,
                                   const double* time);
// The particles as the companion grid "shell" of the run's fields.h5. The solver must outlive
// the writer.
io::FieldWriter::CompanionGrid ShellParticlesFieldGrid(const SphShellSolver& solver,
                                                       std::function<double()> time);

// summary.json: figures.structure's shared keys (particles, mass, steps, time_step,
// stable_time_step, max_plastic_strain, max_damage) into *figures. Collective.
PetscErrorCode ShellParticlesFiguresJson(const SphShellSolver& solver, io::Json* figures);
// summary.json: budgets.structure (initial_kinetic_energy, kinetic_energy, internal_energy,
// mode_control_energy, external_work, damped_energy) [J]. Not collective.
io::Json ShellParticlesEnergyJson(const SphShellSolver& solver);

}  // namespace undex::sph_shell
