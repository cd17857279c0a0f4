// What the glue interface needs of a shell structure (docs/theory/coupling.md): its cells with
// their corners' global vertex numbers, the owned vertices' 6-dof state, their external loads,
// the coupled advance and the cells the fluid may pass. The FEM shell (SPH–FEM) and the SPH shell
// (full SPH, its particles as the vertices) both answer it.
#pragma once
#include <petscsys.h>

#include <array>
#include <vector>

#include "fem/shell_solver.hpp"

namespace undex::coupling {

class CoupledShell {
 public:
  virtual ~CoupledShell() = default;
  // The local cells: the global numbers of their 4 corner vertices (a triangle's third twice),
  // their reference corners (12 values) and thickness. Each cell is local to one rank; cells are
  // numbered in rank order. Not collective.
  virtual PetscErrorCode CellCorners(std::vector<PetscInt>* vertices,
                                     std::vector<double>* reference,
                                     std::vector<double>* thickness) const = 0;
  // The owned vertices: the first one's global number and their count (contiguous in rank
  // order).
  virtual PetscErrorCode OwnedVertexRange(PetscInt* first, PetscInt* count) const = 0;
  // Copies of the owned vertices' displacement (translation, rotation vector) and velocity
  // (v^(n+1/2) after a step; translation, angular velocity): 6 per vertex. Not collective.
  virtual PetscErrorCode OwnedVertexState(std::vector<double>* displacement,
                                          std::vector<double>* velocity) const = 0;
  // Replaces the owned vertices' external forces and moments (6 per vertex), held over the
  // following steps and booked as external work. Not collective.
  virtual PetscErrorCode SetOwnedExternalForce(const std::vector<double>& force) = 0;
  // Advances by exactly dt in equal steps within the stable step; more than max_substeps is an
  // error naming -cpl_subcycle. Collective.
  virtual PetscErrorCode Advance(double dt, PetscInt max_substeps) = 0;
  // The length of the last step (0 before the first: the first kick is a half kick).
  virtual double last_step_dt() const = 0;
  // Per local cell: 1 once the fluid may pass it (eroded; for the SPH shell, a failed corner).
  virtual const std::vector<char>& eroded_cells() const = 0;
  // The step the structure takes (its stable step, or the one fixed by option).
  virtual double time_step() const = 0;
  // The structure's mass, global.
  virtual double total_mass() const = 0;
  // The translational momentum (v^(n+1/2) after a step), global. Collective.
  virtual PetscErrorCode Momentum(std::array<double, 3>* momentum) const = 0;
  // The monitor point's displacement after each step.
  virtual const std::vector<std::array<double, 3>>& monitor_displacements() const = 0;
};

// The FEM shell as the glue sees it.
class FemCoupledShell : public CoupledShell {
 public:
  explicit FemCoupledShell(fem::ShellSolver* shell) : shell_(shell) {}
  PetscErrorCode CellCorners(std::vector<PetscInt>* vertices, std::vector<double>* reference,
                             std::vector<double>* thickness) const override {
    return shell_->CellCorners(vertices, reference, thickness);
  }
  PetscErrorCode OwnedVertexRange(PetscInt* first, PetscInt* count) const override {
    return shell_->OwnedVertexRange(first, count);
  }
  PetscErrorCode OwnedVertexState(std::vector<double>* displacement,
                                  std::vector<double>* velocity) const override {
    return shell_->OwnedVertexState(displacement, velocity);
  }
  PetscErrorCode SetOwnedExternalForce(const std::vector<double>& force) override {
    return shell_->SetOwnedExternalForce(force);
  }
  PetscErrorCode Advance(double dt, PetscInt max_substeps) override {
    return shell_->Advance(dt, max_substeps);
  }
  double last_step_dt() const override { return shell_->last_step_dt(); }
  const std::vector<char>& eroded_cells() const override { return shell_->eroded_cells(); }
  double time_step() const override { return shell_->time_step(); }
  double total_mass() const override { return shell_->total_mass(); }
  PetscErrorCode Momentum(std::array<double, 3>* momentum) const override {
    return shell_->Momentum(momentum);
  }
  const std::vector<std::array<double, 3>>& monitor_displacements() const override {
    return shell_->monitor_displacements();
  }

 private:
  fem::ShellSolver* shell_;
};

}  // namespace undex::coupling
