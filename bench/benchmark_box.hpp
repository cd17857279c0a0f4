// The periodic 3D box the SPH benchmarks time (issue 2 item 9): n^3 particles of air on a
// simple-cubic lattice with a 1% velocity perturbation (the scene's h/dx = 1.3), the solver set
// up from the options and advanced `warmup` steps. The caller owns both objects; the solver
// keeps a pointer to the materials. Collective.
#pragma once
#include <petscsys.h>

#include <string>
#include <utility>

#include "app/scenes/fluid_scene.hpp"
#include "materials/material_library.hpp"
#include "sph/fluid_solver.hpp"

inline PetscErrorCode SetUpBenchmarkBox(MPI_Comm comm, PetscInt n, PetscInt warmup,
                                        undex::materials::MaterialLibrary* materials,
                                        undex::sph::FluidSolver* solver) {
  undex::FluidScene scene;
  PetscFunctionBeginUser;
  PetscCall(materials->SetFromOptions(comm));
  PetscCall(PetscOptionsSetValue(nullptr, "-box_n", std::to_string(n).c_str()));
  PetscCall(PetscOptionsSetValue(nullptr, "-box_dim", "3"));
  PetscCall(PetscOptionsSetValue(nullptr, "-box_perturbation", "0.01"));
  PetscCall(CreateFluidScene(comm, "periodic_box", *materials, &scene));
  PetscCall(solver->SetFromOptions(comm));
  PetscCall(solver->Setup(materials, scene.domain, std::move(scene.particles)));
  for (PetscInt step = 0; step < warmup; ++step) PetscCall(solver->Step(1e30));
  PetscFunctionReturn(0);
}
