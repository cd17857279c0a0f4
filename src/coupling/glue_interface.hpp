// The glue interface between the SPH fluid and a shell structure (docs/theory/coupling.md):
// interface particles attached to the shell's cells at fixed parametric coordinates, in layers
// behind each wetted face, spaced like the fluid; their kinematics come from the cell's vertices
// (mid-surface motion plus rotation times offset) and their forces go back to the vertices as
// forces and moments by the transpose of the same interpolation. Both directions are one PETSc
// star forest whose roots are the shell's owned vertices (DMPlex partition) and whose leaves are
// the owned interface particles' corner slots (the fluid's RCB partition), rebuilt whenever the
// fluid redistributes its particles.
#pragma once
#include <petscsf.h>

#include <array>
#include <cstdint>
#include <vector>

#include "coupling/coupled_shell.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/particles.hpp"

namespace undex::coupling {

struct GlueSettings {
  double spacing = 0.0;  // the fluid's particle spacing dx: along the surface and between layers
  int n_layers = 3;      // layers behind each wetted face (enough for the kernel support)
  // The wetted sides: +1 the side the cell normal e3 points to, -1 the other (one or both).
  std::vector<int> wetted_sides;
  // Per local cell (CellCorners' order): 1 where the cell carries interface particles, 0 for a
  // dry cell (a stiffener behind the wetted plate); empty: every cell is wetted.
  std::vector<char> wetted_cells;
  double smoothing_length_factor = 1.3;  // h = eta dx, as the fluid's
  int material = 0;                      // the material of the fluid the interface faces
  double rest_density = 1000.0;          // its rest state (the interface particles' own)
  double rest_energy = 0.0;
  // The wall acceleration given to the wall condition: the last step's (lagged) instead of its
  // linear extrapolation to the step's end (docs/theory/coupling.md, "Added mass").
  bool lagged_wall_acceleration = false;
};

// Where an interface particle sits on its cell (the same on every rank: the table is indexed by
// id - first_id).
struct Attachment {
  std::array<PetscInt, 4> corners{};  // global vertex numbers (a triangle's third twice)
  std::array<double, 4> weights{};    // the shape functions N_a at the particle's (xi, eta)
  std::array<double, 3> offset{};     // o: particle minus mid-surface point, reference
  std::array<double, 3> normal{};     // n0: into the particle's fluid, reference
  PetscInt cell = 0;                  // the shell cell's global index (cells in rank order)
};

class GlueInterface {
 public:
  GlueInterface() = default;
  ~GlueInterface();
  GlueInterface(const GlueInterface&) = delete;
  GlueInterface& operator=(const GlueInterface&) = delete;

  // Appends the interface particles of this rank's wetted shell cells to *particles (kind
  // interface, at the reference geometry, ids consecutive from first_id over the ranks in rank
  // order) and replicates their attachment table on every rank. Collective.
  PetscErrorCode Create(MPI_Comm comm, const CoupledShell& shell, const GlueSettings& settings,
                        std::int64_t first_id, sph::Particles* particles);

  // The coupled step's structure part (sph::FluidSolver::StructureStep): the forces of the owned
  // interface particles at the start of the step go to the shell's vertices, the shell advances
  // by dt (at most max_substeps steps), and the owned interface particles take the shell's
  // end-of-step kinematics. Collective.
  PetscErrorCode Step(double dt, PetscInt max_substeps, sph::FluidSolver* fluid,
                      CoupledShell* shell);

  // Checkpoint: the group /glue of the open parallel file: the owned vertices' last accelerations
  // and that step's length (the wall acceleration's extrapolation), the cells whose particles are
  // gone and the removed count. Collective; false where an HDF5 call failed on this rank.
  bool WriteState(hid_t file) const;
  // Reads them back (after Create, on the ranks and mesh that wrote them). Collective.
  PetscErrorCode ReadState(hid_t file, const std::string& path);

  long n_global() const { return static_cast<long>(table_.size()); }
  // Interface particles removed with their eroded cells so far (global).
  long n_removed() const { return n_removed_; }
  std::int64_t first_id() const { return first_id_; }
  // Star-forest builds so far: at the first step, after a checkpoint (ForceStarForestBuild) and
  // where a fluid redistribution changed the owned interface particles (migration, erosion);
  // a redistribution that only reorders them maps the forest's leaves to their new places.
  long n_star_forest_builds() const { return n_builds_; }
  // The next step builds the star forest anew from the particles' order (after a checkpoint:
  // a run restarted from it builds it there too, so the two sum the forces in the same order).
  void ForceStarForestBuild() { force_build_ = true; }
  // Wall-clock seconds spent in the star-forest set-up and in its updates (this rank).
  double build_seconds() const { return build_seconds_; }
  double update_seconds() const { return update_seconds_; }

 private:
  PetscErrorCode BuildStarForest(const sph::FluidSolver& fluid);
  // After a fluid redistribution: maps the forest's leaves to the owned interface particles'
  // new places where every rank holds the same ones as at the build, else builds the forest.
  // Collective.
  PetscErrorCode UpdateLeaves(const sph::FluidSolver& fluid);
  PetscErrorCode SendForces(const sph::FluidSolver& fluid, CoupledShell* shell);
  // Removes the interface particles of the cells eroded since the last call, so that the fluid
  // vents through the hole. Collective.
  PetscErrorCode RemoveEroded(sph::FluidSolver* fluid, const CoupledShell& shell);

  MPI_Comm comm_ = MPI_COMM_NULL;
  std::int64_t first_id_ = 0;
  bool lagged_ = false;  // GlueSettings::lagged_wall_acceleration
  std::vector<Attachment> table_;
  std::vector<std::array<double, 3>> table_mid_;  // reference mid-surface point of each particle
  // The star forests of the forces (6 values per vertex) and of the kinematics (18).
  PetscSF force_forest_ = nullptr, kinematics_forest_ = nullptr;
  long fluid_rebuilds_seen_ = -1;
  long n_builds_ = 0;
  PetscInt n_vertices_ = 0;                  // owned shell vertices (roots)
  PetscInt first_vertex_ = 0;                // the first one's global number
  std::vector<std::size_t> leaf_particle_;   // owned particle slot of each group of 4 leaves
  std::vector<std::int32_t> slot_of_entry_;  // by id - first_id: its leaf group, -1: not owned
  bool force_build_ = true;
  // The owned vertices' accelerations of the last structure step (centred at its start) and the
  // step's length: the slope that extrapolates the wall acceleration.
  std::vector<double> acceleration_before_, acceleration_after_;
  double previous_interval_ = 0.0;
  PetscInt first_cell_ = 0;        // global index of this rank's first shell cell
  std::vector<char> eroded_seen_;  // this rank's cells whose particles are gone
  long n_removed_ = 0;
  double build_seconds_ = 0.0, update_seconds_ = 0.0;
};

}  // namespace undex::coupling
