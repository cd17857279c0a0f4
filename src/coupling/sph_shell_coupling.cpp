// The SPH shell as the glue interface sees it; see sph_shell_coupling.hpp.
#include "coupling/sph_shell_coupling.hpp"

#include <algorithm>
#include <cmath>

#include "core/all_gather.hpp"

namespace undex::coupling {

PetscErrorCode SphCoupledShell::Setup(MPI_Comm comm, const sph_shell::ShellModel& model,
                                      sph_shell::SphShellSolver* solver) {
  PetscFunctionBeginUser;
  comm_ = comm;
  solver_ = solver;
  model_ = &model;
  int rank = 0, n_ranks = 1;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCallMPI(MPI_Comm_size(comm, &n_ranks));
  PetscCheck(!model.cells.empty() && model.cells.size() == 4 * model.cell_part.size(), comm,
             PETSC_ERR_ARG_WRONG, "SphCoupledShell::Setup: the model has no cells");
  // Vertex numbers: the particles of rank 0 in the model's order, then rank 1's, ...
  const std::vector<int>& owners = solver->owners();
  std::vector<PetscInt> count(n_ranks, 0), offset(n_ranks, 0);
  for (int owner : owners) ++count[owner];
  for (int r = 1; r < n_ranks; ++r) offset[r] = offset[r - 1] + count[r - 1];
  first_vertex_ = offset[rank];
  number_.assign(owners.size(), 0);
  for (std::size_t g = 0; g < owners.size(); ++g) number_[g] = offset[owners[g]]++;
  local_cells_.clear();
  for (std::size_t c = 0; c < model.cell_part.size(); ++c)
    if (owners[model.cells[4 * c]] == rank) local_cells_.push_back(static_cast<long>(c));
  open_.assign(local_cells_.size(), 0);
  failed_seen_ = 0;
  PetscFunctionReturn(0);
}

PetscErrorCode SphCoupledShell::CellCorners(std::vector<PetscInt>* vertices,
                                            std::vector<double>* reference,
                                            std::vector<double>* thickness) const {
  PetscFunctionBeginUser;
  const std::size_t n = local_cells_.size();
  vertices->assign(4 * n, 0);
  reference->assign(12 * n, 0.0);
  thickness->assign(n, 0.0);
  for (std::size_t k = 0; k < n; ++k) {
    const long c = local_cells_[k];
    for (int i = 0; i < 4; ++i) {
      const long g = model_->cells[4 * c + i];
      (*vertices)[4 * k + i] = number_[g];
      for (int d = 0; d < 3; ++d) (*reference)[12 * k + 3 * i + d] = model_->position[3 * g + d];
    }
    (*thickness)[k] = model_->parts[model_->cell_part[c]].thickness;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SphCoupledShell::OwnedVertexRange(PetscInt* first, PetscInt* count) const {
  PetscFunctionBeginUser;
  *first = first_vertex_;
  *count = static_cast<PetscInt>(solver_->owned_particles());
  PetscFunctionReturn(0);
}

PetscErrorCode SphCoupledShell::OwnedVertexState(std::vector<double>* displacement,
                                                 std::vector<double>* velocity) const {
  PetscFunctionBeginUser;
  const long n = solver_->owned_particles();
  displacement->assign(6 * n, 0.0);
  velocity->assign(6 * n, 0.0);
  for (long i = 0; i < n; ++i) {
    const sph_shell::Vector3 u = solver_->position(i) - solver_->reference_position(i);
    // The rotation vector of the smallest rotation taking the reference normal to the director
    // (about their cross product): it turns an offset along the normal onto the director.
    const sph_shell::Vector3 n0 = solver_->reference_normal(i), d = solver_->director(i);
    const sph_shell::Vector3 axis = n0.cross(d);
    const double sine = axis.norm(), cosine = n0.dot(d);
    sph_shell::Vector3 theta = axis;
    if (sine > 1e-300) theta *= std::atan2(sine, cosine) / sine;
    const sph_shell::Vector3 v = solver_->velocity(i), spin = solver_->spin(i);
    for (int k = 0; k < 3; ++k) {
      (*displacement)[6 * i + k] = u[k];
      (*displacement)[6 * i + 3 + k] = theta[k];
      (*velocity)[6 * i + k] = v[k];
      (*velocity)[6 * i + 3 + k] = spin[k];
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SphCoupledShell::SetOwnedExternalForce(const std::vector<double>& force) {
  PetscFunctionBeginUser;
  PetscCheck(force.size() == 6 * static_cast<std::size_t>(solver_->owned_particles()),
             PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ,
             "SphCoupledShell::SetOwnedExternalForce: %zu values for %ld particles", force.size(),
             solver_->owned_particles());
  solver_->SetOwnedCouplingLoads(force);
  PetscFunctionReturn(0);
}

PetscErrorCode SphCoupledShell::Advance(double dt, PetscInt max_substeps) {
  PetscFunctionBeginUser;
  const double stable = solver_->time_step();
  const PetscInt substeps =
      std::max<PetscInt>(1, static_cast<PetscInt>(std::ceil(dt / stable * (1.0 - 1e-12))));
  PetscCheck(substeps <= max_substeps, comm_, PETSC_ERR_USER_INPUT,
             "coupled step dt = %g s needs %d SPH shell steps of the stable %g s, more than "
             "-cpl_subcycle = %d",
             dt, (int)substeps, stable, (int)max_substeps);
  PetscCall(solver_->BookCouplingLoadChange());
  for (PetscInt k = 0; k < substeps; ++k) PetscCall(solver_->Step(dt / substeps));
  PetscCall(UpdateOpenCells());
  PetscFunctionReturn(0);
}

PetscErrorCode SphCoupledShell::UpdateOpenCells() {
  PetscFunctionBeginUser;
  const std::vector<char> failed_here = solver_->OwnedFailed();
  long count = 0;
  for (char flag : failed_here) count += flag ? 1 : 0;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &count, 1, MPI_LONG, MPI_SUM, comm_));
  if (count == failed_seen_) PetscFunctionReturn(0);
  failed_seen_ = count;
  // (failed particles stay failed: the open cells only grow)
  std::vector<long> mine, failed;
  for (std::size_t i = 0; i < failed_here.size(); ++i)
    if (failed_here[i]) mine.push_back(solver_->owned_global()[i]);
  PetscCall(AllGatherConcatenated(comm_, mine, &failed));
  std::sort(failed.begin(), failed.end());
  for (std::size_t k = 0; k < local_cells_.size(); ++k)
    for (int i = 0; i < 4 && !open_[k]; ++i)
      open_[k] =
          std::binary_search(failed.begin(), failed.end(), model_->cells[4 * local_cells_[k] + i])
              ? 1
              : 0;
  PetscFunctionReturn(0);
}

}  // namespace undex::coupling
