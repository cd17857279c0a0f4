// The structure of a coupled scene (docs/theory/coupling.md): the -cpl_* options, the FEM shell
// that the scene places, its glue interface particles, the structure's part of the coupled
// step, the structure's history (structure.csv) and its figures and budget in summary.json.
#pragma once
#include <petscsys.h>

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "app/scenes/fluid_scene.hpp"
#include "coupling/glue_interface.hpp"
#include "coupling/sph_shell_coupling.hpp"
#include "fem/shell_solver.hpp"
#include "io/field_output.hpp"
#include "io/json.hpp"
#include "sph/fluid_solver.hpp"
#include "sph_shell/sph_shell_solver.hpp"

namespace undex {

// -cpl_structure: the FEM shell glued to the fluid, a rigid wall of the same geometry (the
// interface particles never move: the cheapest structure), or the SPH shell (full SPH).
enum class StructureModel : int { kFem = 0, kRigid = 1, kSph = 2 };
inline constexpr const char* kStructureModelNames[] = {"fem", "rigid", "sph"};

enum class WallAcceleration { kAuto, kExtrapolated, kLagged };

// -cpl_pair_force: the fluid-wall pair terms along the line of centres (the fluid's own pair
// function) or along the wall's normal (normal flux); auto: normal for the SPH shell.
enum class WallPairForce { kAuto, kCentres, kNormal };

struct CouplingOptions {
  StructureModel model = StructureModel::kFem;
  PetscInt subcycle = 1;  // -cpl_subcycle: at most this many shell steps per fluid step
  PetscInt layers = 0;    // -cpl_layers: interface layers (0: enough for the kernel support)
  // -cpl_wall_acceleration: the wall acceleration of the wall condition extrapolated to the
  // step's end (second order; stable while the fluid's added mass is below a third of the
  // plate's) or lagged (the last step's; first order, stable below the plate's own mass); auto
  // extrapolates for a plate wetted on one side, lags for one wetted on both
  // (docs/theory/coupling.md, "Added mass").
  WallAcceleration wall_acceleration = WallAcceleration::kAuto;
  WallPairForce pair_force = WallPairForce::kAuto;
  // -cpl_wetted_parts: the shell parts the fluid wets (their cells carry the interface particles
  // and make the plate); the other parts are dry, behind it. Empty: every part.
  std::vector<std::string> wetted_parts;
  // -cpl_energy_limit: a run whose coupled energy has changed by more than this fraction of its
  // initial value has gone unstable and stops (0: never).
  double energy_limit = 0.25;
};

// Reads the -cpl_* options; errors name the option and the limit. Collective.
PetscErrorCode ReadCouplingOptions(MPI_Comm comm, CouplingOptions* options);

class SceneStructure {
 public:
  // Reads -cpl_*, -shell_* and -fem_* (or -sph_shell_*), places the scene's plate (its wetted face
  // on the scene's plane), sets up the shell and appends the interface particles to
  // scene->particles. After fluid.SetFromOptions, before fluid.Setup. Collective.
  PetscErrorCode Setup(MPI_Comm comm, FluidScene* scene, const sph::FluidSolver& fluid,
                       materials::MaterialLibrary* materials);
  // After fluid.Setup: the start of the histories and, for the FEM shell, the structure step
  // hooked into the fluid's steps. Collective.
  PetscErrorCode Attach(sph::FluidSolver* fluid, bool restarted = false);
  // The largest fluid step the structure allows (infinite for a rigid wall).
  double MaxStep() const;
  // After a checkpoint: the next step takes the path a run restarted from it takes.
  void AfterCheckpoint() { glue_.ForceStarForestBuild(); }
  // Whether the fluid wets the plate on both sides (a backing fluid behind it): the fluid solver
  // must be told before its set-up (FluidSolver::SetWallsWettedOnBothSides).
  bool wetted_on_both_sides() const { return two_sided_; }
  // Whether the fluid-wall pairs act along the wall's normal (-cpl_pair_force): the fluid solver
  // must be told before its set-up (FluidSolver::SetWallPairsAlongNormal).
  bool wall_pairs_along_normal() const;
  // After each fluid step: one row of the history; stops the run as unstable (CheckEnergy).
  // Collective.
  PetscErrorCode Record(const sph::FluidSolver& fluid);
  // Writes DIR/structure.csv (the whole history) and adds the structure's figures, its budget
  // and the coupled momentum and energy balance to summary.json's objects; prints them on rank
  // 0. Collective.
  PetscErrorCode Summarise(const sph::FluidSolver& fluid, const FluidScene& scene,
                           const std::string& dir, io::Json* figures,
                           std::vector<std::pair<std::string, io::Json>>* budgets);

  // Checkpoint: the shell's state (/shell or /sph_shell), the glue's (/glue) and the structure's
  // history and balances (/structure) in the open parallel file. Collective; false where an HDF5
  // call failed on this rank.
  bool WriteCheckpoint(hid_t file) const;
  // Reads them back after Setup (same options, ranks and mesh), in place of Attach's start of the
  // history; then Attach(fluid, true) hooks the step. Collective.
  PetscErrorCode ReadCheckpoint(hid_t file, const std::string& path);

  const CouplingOptions& options() const { return options_; }
  long n_interface() const { return glue_.n_global(); }
  const coupling::GlueInterface& glue() const { return glue_; }
  // The structure as the companion grid "shell" of fields.h5 (the FEM shell's cells, also for a
  // rigid wall, or the SPH shell's particles). The structure must outlive the writer.
  io::FieldWriter::CompanionGrid FieldGrid(std::function<double()> time) const;

 private:
  // The coupled energy's change since the start against -cpl_energy_limit: beyond it, an error
  // naming the time, the change and the fluid particle of the highest pressure. Collective.
  PetscErrorCode CheckEnergy(const sph::FluidSolver& fluid) const;
  // (energy - initial) / |initial|: the coupled energy's change, relative.
  double EnergyChangeRelative(double energy) const;
  // Every shell cell in the plate's (u, v) plane with its eroded flag, on every rank; and the
  // petals about the charge's axis from them (fem/hole_figures.hpp). Collective / not.
  PetscErrorCode GatherPlaneCells(std::vector<double>* cell_data) const;
  int PetalCountOf(const std::vector<double>& cell_data, double hole_radius) const;
  // The force of the fluid on the structure (sum over the interface particles), global.
  PetscErrorCode InterfaceForce(const sph::FluidSolver& fluid, std::array<double, 3>* force) const;
  // Fluid + structure + lost momentum and energy now. Collective.
  // (momentum at the fluid's time t^(n+1); *energy: the fluid's and what it lost or gave the
  // interface's compression, at t^(n+1); *structure_energy: the shell's at t^n.)
  // (force: InterfaceForce; shell_momentum: the shell's, zero for a rigid wall; StructureSums
  // computes both, once per step for Record's history and the balance.)
  PetscErrorCode Balance(const sph::FluidSolver& fluid, const std::array<double, 3>& force,
                         const std::array<double, 3>& shell_momentum,
                         std::array<double, 3>* momentum, double* energy,
                         double* structure_energy) const;
  PetscErrorCode StructureSums(const sph::FluidSolver& fluid, std::array<double, 3>* force,
                               std::array<double, 3>* shell_momentum) const;
  // The FEM or the SPH shell (not a rigid wall).
  bool moving() const { return options_.model != StructureModel::kRigid; }
  // The SPH shell's fracture figures in the coupled summary (hole from the failed particles).
  PetscErrorCode SphFractureFigures(io::Json* structure, long* n_failed, double* hole_area) const;

  MPI_Comm comm_ = MPI_COMM_NULL;
  CouplingOptions options_;
  fem::ShellSettings settings_;
  fem::ShellSolver shell_;
  // The SPH shell (-cpl_structure sph): its particles (from the same -shell_* options), its
  // numerics and its view as the glue's vertices.
  sph_shell::ShellModel sph_model_;
  sph_shell::ShellNumerics sph_numerics_;
  sph_shell::SphShellSolver sph_;
  coupling::SphCoupledShell sph_coupled_;
  std::unique_ptr<coupling::FemCoupledShell> fem_coupled_;
  coupling::CoupledShell* coupled_ = nullptr;  // the one of the two in use (rigid: the FEM's)
  long local_cells_ = 0;                       // the structure's cells on this rank
  coupling::GlueInterface glue_;
  double area_ = 0.0;             // wetted area of the plate (one side)
  double symmetry_factor_ = 1.0;  // the whole plate over the modelled part
  bool two_sided_ = false;
  // A Gmsh plate (-shell_mesh) in a scene that takes one: every cell flat on the scene's plate
  // plane, at the wetted face plus half its thickness, over the fluid's box, all oriented alike;
  // flips *wetted_sides where the cells' normals point against the plate's. Collective.
  PetscErrorCode CheckMeshOnPlate(MPI_Comm comm, const FluidScene& scene,
                                  const double plate_normal[3],
                                  std::vector<int>* wetted_sides) const;
  // The wetted cells' reference area, all ranks. Collective.
  PetscErrorCode MeshArea(double* area) const;
  // The wetted parts (-cpl_wetted_parts, checked against the structure's parts) and each local
  // cell's flag (wetted_cell_). After the shell's set-up. Collective.
  PetscErrorCode MarkWettedCells(MPI_Comm comm);
  // Whether model particle / part index `part` is wetted.
  bool part_wetted(int part) const {
    return part >= 0 && part < static_cast<int>(wetted_part_.size()) && wetted_part_[part];
  }
  std::array<bool, 2> mirrored_axes_{false, false};
  std::vector<double> cell_area_;                   // reference area of each local cell
  std::vector<char> wetted_part_;                   // per part: 1 if the fluid wets it
  std::vector<char> wetted_cell_;                   // per local cell: 1 if its part is wetted
  std::vector<PetscInt> cell_part_;                 // per local cell: its part's index
  std::vector<std::array<double, 3>> cell_normal_;  // its reference unit normal (e3)
  long largest_crossed_ = 0;           // the most fluid particles behind the wall in one step
  double first_erosion_time_ = 1e308;  // the fluid's time at the step that eroded the first cell
  // History, one row per fluid step (and the initial state): time, the structure's mean
  // velocity (momentum / mass, at the half step for the shell), the fluid's force on it.
  // The coupled balance at the fluid's time: fluid + structure + lost momentum along z and
  // energy (docs/theory/coupling.md, "Conservation").
  std::vector<double> times_, mean_velocity_z_, force_z_, monitor_z_, momentum_z_, energy_;
  std::vector<double> fluid_energy_, structure_energy_;  // the parts of energy_
  std::array<double, 3> initial_momentum_{};
  double initial_energy_ = 0.0, momentum_scale_ = 0.0, last_fluid_energy_ = 0.0;
  double largest_momentum_error_ = 0.0;  // |P(t) - P(0)| along z, largest over the run
};

}  // namespace undex
