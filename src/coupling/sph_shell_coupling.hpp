// The SPH shell as the glue interface sees it (full SPH; docs/theory/coupling.md, "The SPH
// shell: normal flux"): its particles are the vertices of the mesh cells it was built from, the
// cells carry the interface particles, a particle's rotation is the one that turns its reference
// normal into its director, and a cell opens to the fluid once one of its corner particles has
// failed (its bonds broken).
#pragma once
#include <vector>

#include "coupling/coupled_shell.hpp"
#include "sph_shell/sph_shell_solver.hpp"

namespace undex::coupling {

class SphCoupledShell : public CoupledShell {
 public:
  // The solver set up from `model` (whose cells are the wall). Collective.
  PetscErrorCode Setup(MPI_Comm comm, const sph_shell::ShellModel& model,
                       sph_shell::SphShellSolver* solver);

  PetscErrorCode CellCorners(std::vector<PetscInt>* vertices, std::vector<double>* reference,
                             std::vector<double>* thickness) const override;
  PetscErrorCode OwnedVertexRange(PetscInt* first, PetscInt* count) const override;
  PetscErrorCode OwnedVertexState(std::vector<double>* displacement,
                                  std::vector<double>* velocity) const override;
  PetscErrorCode SetOwnedExternalForce(const std::vector<double>& force) override;
  PetscErrorCode Advance(double dt, PetscInt max_substeps) override;
  double last_step_dt() const override { return solver_->last_step_dt(); }
  const std::vector<char>& eroded_cells() const override { return open_; }
  double time_step() const override { return solver_->time_step(); }
  double total_mass() const override { return solver_->total_mass(); }
  PetscErrorCode Momentum(std::array<double, 3>* momentum) const override {
    return solver_->Momentum(momentum);
  }
  const std::vector<std::array<double, 3>>& monitor_displacements() const override {
    return solver_->monitor_displacements();
  }

  // The local cells' model indices (CellCorners' order).
  const std::vector<long>& local_cells() const { return local_cells_; }
  // Refreshes the open cells from the particles' failed flags (after a restart). Collective.
  PetscErrorCode UpdateOpenCells();

 private:
  MPI_Comm comm_ = MPI_COMM_NULL;
  sph_shell::SphShellSolver* solver_ = nullptr;
  const sph_shell::ShellModel* model_ = nullptr;
  std::vector<PetscInt> number_;   // per model particle: its vertex number (rank order)
  PetscInt first_vertex_ = 0;      // this rank's first
  std::vector<long> local_cells_;  // the model's cells local here (their first corner owned)
  std::vector<char> open_;         // per local cell
  long failed_seen_ = 0;           // failed particles (global) at the last update
};

}  // namespace undex::coupling
