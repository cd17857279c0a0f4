// The structure of a coupled scene; see scene_structure.hpp.
#include "app/scene_structure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "analytic/taylor_plate.hpp"
#include "app/sph_shell_model.hpp"
#include "core/all_gather.hpp"
#include "core/options.hpp"
#include "fem/hole_figures.hpp"
#include "fem/shell_output.hpp"
#include "io/hdf5_io.hpp"
#include "sph/kernels.hpp"
#include "sph_shell/shell_particle_output.hpp"

namespace undex {

PetscErrorCode ReadCouplingOptions(MPI_Comm comm, CouplingOptions* options) {
  static const char* const kWallAccelerationNames[] = {"auto", "extrapolated", "lagged"};
  static const char* const kPairForceNames[] = {"auto", "centres", "normal"};
  PetscInt model = static_cast<PetscInt>(options->model);
  PetscInt wall_acceleration = static_cast<PetscInt>(options->wall_acceleration);
  PetscInt pair_force = static_cast<PetscInt>(options->pair_force);
  constexpr PetscInt kMostParts = 256;  // (one more than the most accepted: a longer list is seen)
  char* part_names[kMostParts];
  PetscInt n_part_names = kMostParts;
  PetscBool parts_given = PETSC_FALSE;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "cpl_", "Fluid-structure coupling", nullptr);
  PetscCall(PetscOptionsEList("-structure",
                              "The structure: the FEM shell glued to the fluid, a rigid wall of "
                              "the same geometry, or the SPH shell",
                              nullptr, kStructureModelNames, 3, kStructureModelNames[model], &model,
                              nullptr));
  PetscCall(PetscOptionsInt("-subcycle", "Largest number of shell steps per fluid step", nullptr,
                            options->subcycle, &options->subcycle, nullptr));
  PetscCall(PetscOptionsInt("-layers",
                            "Interface particle layers behind each wetted face (0: enough for "
                            "the kernel support, ceil(2 eta))",
                            nullptr, options->layers, &options->layers, nullptr));
  PetscCall(PetscOptionsEList("-wall_acceleration",
                              "The wall acceleration in the wall condition: extrapolated to the "
                              "step's end, or lagged (the last step's; auto: lagged for a plate "
                              "wetted on both sides)",
                              nullptr, kWallAccelerationNames, 3,
                              kWallAccelerationNames[wall_acceleration], &wall_acceleration,
                              nullptr));
  PetscCall(PetscOptionsEList("-pair_force",
                              "The fluid-wall pair force: along the line of centres (the fluid's "
                              "pair terms) or along the wall's normal (normal flux; auto: normal "
                              "for the SPH shell, centres for the FEM shell and the rigid wall)",
                              nullptr, kPairForceNames, 3, kPairForceNames[pair_force], &pair_force,
                              nullptr));
  PetscCall(PetscOptionsStringArray("-wetted_parts",
                                    "The shell parts the fluid wets, comma-separated (their "
                                    "cells carry the interface particles; the others are dry, "
                                    "behind the wetted face; default: every part)",
                                    nullptr, part_names, &n_part_names, &parts_given));
  PetscCall(PetscOptionsReal("-energy_limit",
                             "Stop as unstable when the coupled energy has changed by more than "
                             "this fraction of its initial value (0: never)",
                             nullptr, options->energy_limit, &options->energy_limit, nullptr));
  PetscOptionsEnd();
  PetscCheck(options->energy_limit >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-cpl_energy_limit = %g is not allowed: must be >= 0 (0: never)",
             options->energy_limit);
  PetscBool parts_named = PETSC_FALSE;
  PetscCall(PetscOptionsHasName(nullptr, "cpl_", "-wetted_parts", &parts_named));
  PetscCheck(!parts_named || (parts_given && n_part_names > 0), comm, PETSC_ERR_USER_INPUT,
             "-cpl_wetted_parts is empty: name at least one shell part (e.g. -cpl_wetted_parts "
             "plate)");
  PetscCheck(n_part_names < kMostParts, comm, PETSC_ERR_USER_INPUT,
             "-cpl_wetted_parts lists %d or more parts: at most %d", (int)kMostParts,
             (int)kMostParts - 1);
  if (parts_given) {
    options->wetted_parts.clear();
    for (PetscInt k = 0; k < n_part_names; ++k) {
      options->wetted_parts.emplace_back(part_names[k]);
      PetscCall(PetscFree(part_names[k]));
    }
  }
  options->model = static_cast<StructureModel>(model);
  options->wall_acceleration = static_cast<WallAcceleration>(wall_acceleration);
  options->pair_force = static_cast<WallPairForce>(pair_force);
  PetscCheck(options->subcycle >= 1 && options->subcycle <= 1000, comm, PETSC_ERR_USER_INPUT,
             "-cpl_subcycle = %d is not allowed: must be in 1..1000", (int)options->subcycle);
  PetscCheck(options->layers >= 0 && options->layers <= 10, comm, PETSC_ERR_USER_INPUT,
             "-cpl_layers = %d is not allowed: must be in 0..10 (0: automatic)",
             (int)options->layers);
  PetscFunctionReturn(0);
}

PetscErrorCode SceneStructure::Setup(MPI_Comm comm, FluidScene* scene,
                                     const sph::FluidSolver& fluid,
                                     materials::MaterialLibrary* materials) {
  PetscFunctionBeginUser;
  comm_ = comm;
  const FluidScene::StructureReference& reference = *scene->structure;
  PetscCall(ReadCouplingOptions(comm, &options_));
  const bool sph = options_.model == StructureModel::kSph;
  // (a case file may hold both solvers' numerics: the unused ones' error says why)
  const std::string model = kStructureModelNames[static_cast<int>(options_.model)];
  if (options_.model != StructureModel::kFem)
    ExplainUnusedOptions("fem_",
                         "the FEM shell's options are not read with -cpl_structure " + model);
  if (!sph)
    ExplainUnusedOptions("sph_shell_",
                         "the SPH shell's options are not read with "
                         "-cpl_structure " +
                             model);
  if (sph) {
    PetscCall(fem::ReadShellStructure(comm, &settings_, materials));
    PetscCall(ReadSphShellNumerics(comm, settings_, &sph_numerics_));
  } else {
    PetscCall(fem::ReadShellSettings(comm, &settings_, materials));
  }
  // The scene places the plate: its geometry options would be ignored.
  std::vector<const char*> placed = {"-shell_plate_size", "-shell_plate_origin",
                                     "-shell_plate_axis_u", "-shell_plate_axis_v",
                                     "-shell_monitor_point"};
  if (reference.plate.cells[0] > 0) {
    placed.push_back("-shell_plate_cells");
    placed.push_back("-shell_plate_elements");
  }
  for (const char* option : placed) {
    PetscBool given = PETSC_FALSE;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, option, &given));
    PetscCheck(!given, comm, PETSC_ERR_USER_INPUT,
               "%s is not allowed in scene '%s': the scene places the plate (its size, position "
               "and monitor point follow the scene's fluid)",
               option, scene->name.c_str());
  }
  PetscCheck(sph || settings_.analysis == fem::ShellAnalysis::kExplicit, comm, PETSC_ERR_USER_INPUT,
             "-fem_analysis is not allowed to be static or implicit in scene '%s': the coupled "
             "step is explicit",
             scene->name.c_str());
  const bool mesh = !settings_.mesh_file.empty();
  PetscCheck(!mesh || reference.accepts_mesh, comm, PETSC_ERR_USER_INPUT,
             "-shell_mesh is not allowed in scene '%s': the scene places the built-in plate",
             scene->name.c_str());
  PetscCheck(!mesh || reference.wetted_sides.size() == 1, comm, PETSC_ERR_USER_INPUT,
             "-plate_backing is not allowed with -shell_mesh in scene '%s': the backing is placed "
             "behind the built-in plate (use -plate_backing void)",
             scene->name.c_str());
  // The scene's plate: its (first) wetted face on the scene's plane, the mid-surface half the
  // thickness behind it.
  // (cell counts of 0: the user's -shell_plate_cells)
  const PetscInt cells[2] = {settings_.plate.cells[0], settings_.plate.cells[1]};
  settings_.plate = reference.plate;
  for (int k = 0; k < 2; ++k)
    if (reference.plate.cells[k] <= 0) settings_.plate.cells[k] = cells[k];
  settings_.plate.triangles = settings_.plate.triangles || reference.plate.triangles;
  // A scene's one-cell plate (a piston) is two cells across for the SPH shell, which needs 3
  // particles across for its gradients.
  for (int k = 0; k < 2 && sph; ++k)
    if (reference.plate.cells[k] == 1) settings_.plate.cells[k] = 2;
  const double* u = settings_.plate.axis_u;
  const double* v = settings_.plate.axis_v;
  const double e3[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                        u[0] * v[1] - u[1] * v[0]};
  const double shift = -reference.wetted_sides[0] * 0.5 * settings_.thickness;
  for (int d = 0; d < 3; ++d) {
    settings_.plate.origin[d] += shift * e3[d];
    settings_.monitor_point[d] =
        reference.monitor_point ? (*reference.monitor_point)[d] + shift * e3[d]
                                : settings_.plate.origin[d] + 0.5 * settings_.plate.size[0] * u[d] +
                                      0.5 * settings_.plate.size[1] * v[d];
  }
  symmetry_factor_ = std::pow(2.0, reference.symmetry_planes);
  mirrored_axes_ = reference.mirrored_axes;
  // (a Gmsh mesh's boundary sets are its own: the user's -shell_bc_<set> hold it)
  std::vector<std::pair<std::string, std::array<bool, 6>>> fixed;
  if (!mesh) fixed = reference.fixed_dofs;
  fixed.insert(fixed.end(), settings_.fixed_dofs.begin(), settings_.fixed_dofs.end());
  settings_.fixed_dofs = fixed;
  area_ = settings_.plate.size[0] * settings_.plate.size[1];
  if (sph) {
    // The SPH shell: its particles at the mesh's vertices; its first kick is a half kick.
    PetscCall(BuildSphShellModel(comm, settings_, &sph_model_));
    PetscCall(sph_.Setup(comm, sph_model_, sph_numerics_));
    PetscCall(sph_coupled_.Setup(comm, sph_model_, &sph_));
    coupled_ = &sph_coupled_;
  } else {
    PetscCall(shell_.Setup(comm, settings_));
    shell_.StartWithHalfKick();
    fem_coupled_ = std::make_unique<coupling::FemCoupledShell>(&shell_);
    coupled_ = fem_coupled_.get();
  }
  {
    std::vector<PetscInt> vertices;
    std::vector<double> reference_corners, thickness;
    PetscCall(coupled_->CellCorners(&vertices, &reference_corners, &thickness));
    local_cells_ = static_cast<long>(thickness.size());
    cell_area_.assign(thickness.size(), 0.0);
    cell_normal_.assign(thickness.size(), {0.0, 0.0, 0.0});
    for (std::size_t cell = 0; cell < thickness.size(); ++cell) {
      // (the diagonals' cross product; a triangle's fourth corner is its third: a x (c - b))
      const double* x = &reference_corners[12 * cell];
      const double a[3] = {x[6] - x[0], x[7] - x[1], x[8] - x[2]};
      const double b[3] = {x[9] - x[3], x[10] - x[4], x[11] - x[5]};
      const double n[3] = {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                           a[0] * b[1] - a[1] * b[0]};
      const double length = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      cell_area_[cell] = 0.5 * length;
      for (int d = 0; d < 3; ++d) cell_normal_[cell][d] = n[d] / std::max(length, 1e-300);
    }
  }
  PetscCall(MarkWettedCells(comm));
  std::vector<int> wetted_sides = reference.wetted_sides;
  if (mesh) {
    PetscCall(CheckMeshOnPlate(comm, *scene, e3, &wetted_sides));
    PetscCall(MeshArea(&area_));
  }

  coupling::GlueSettings glue;
  glue.spacing = scene->spacing;
  glue.smoothing_length_factor = fluid.options().h_factor;
  glue.n_layers =
      options_.layers > 0
          ? static_cast<int>(options_.layers)
          : static_cast<int>(std::ceil(sph::kKernelSupport * glue.smoothing_length_factor));
  glue.wetted_sides = wetted_sides;
  glue.wetted_cells = wetted_cell_;
  two_sided_ = reference.wetted_sides.size() == 2;
  glue.lagged_wall_acceleration =
      options_.wall_acceleration == WallAcceleration::kLagged ||
      (options_.wall_acceleration == WallAcceleration::kAuto && two_sided_);
  glue.material = reference.material;
  glue.rest_density = reference.rest_density;
  glue.rest_energy = reference.rest_energy;
  long long largest = -1, global_largest = -1;
  for (std::int64_t id : scene->particles.id) largest = std::max<long long>(largest, id);
  PetscCallMPI(MPI_Allreduce(&largest, &global_largest, 1, MPI_LONG_LONG, MPI_MAX, comm));
  PetscCall(glue_.Create(comm, *coupled_, glue, global_largest + 1, &scene->particles));
  PetscFunctionReturn(0);
}

PetscErrorCode SceneStructure::CheckMeshOnPlate(MPI_Comm comm, const FluidScene& scene,
                                                const double plate_normal[3],
                                                std::vector<int>* wetted_sides) const {
  // Every cell flat on the scene's plate plane: its corners at the wetted face plus half its
  // part's thickness (the mid-surface), its normal along the plate's (one orientation for all),
  // its centroid over the fluid's box.
  std::vector<PetscInt> vertices;
  std::vector<double> corners, thickness;
  PetscFunctionBeginUser;
  PetscCall(coupled_->CellCorners(&vertices, &corners, &thickness));
  const FluidScene::StructureReference& reference = *scene.structure;
  const double tolerance = 1e-3 * scene.spacing;
  const sph::DomainSpec& domain = scene.domain;
  // (rank-local: the first offending cell's global number, what it breaks and its values)
  long bad = -1, kind = 0;
  double values[3] = {0.0, 0.0, 0.0};
  int orientation = 0;  // +1: cells along the plate normal, -1 against it, 2: both
  long first_cell = 0, local_cells = static_cast<long>(thickness.size());
  PetscCallMPI(MPI_Exscan(&local_cells, &first_cell, 1, MPI_LONG, MPI_SUM, comm_));
  int rank = 0;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  if (rank == 0) first_cell = 0;
  for (std::size_t cell = 0; cell < thickness.size() && bad < 0; ++cell) {
    const double* x = &corners[12 * cell];
    if (!wetted_cell_[cell]) {
      // A dry cell: no corner in front of the wetted face, where the water is (the side
      // wetted_sides[0] of the face: wetted_sides[0] * height > 0).
      for (int i = 0; i < 4 && bad < 0; ++i) {
        double height = 0.0;
        for (int d = 0; d < 3; ++d)
          height += (x[3 * i + d] - reference.plate.origin[d]) * plate_normal[d];
        if (reference.wetted_sides[0] * height > tolerance)
          bad = first_cell + static_cast<long>(cell), kind = 4,
          values[0] = reference.wetted_sides[0] * height,
          values[1] = static_cast<double>(cell_part_[cell]);
      }
      continue;
    }
    const std::array<double, 3>& n = cell_normal_[cell];
    const double along = n[0] * plate_normal[0] + n[1] * plate_normal[1] + n[2] * plate_normal[2];
    const double mid_plane = -reference.wetted_sides[0] * 0.5 * thickness[cell];
    double centroid[3] = {0.0, 0.0, 0.0};  // (of the corners: a triangle's third counts twice)
    for (int i = 0; i < 4; ++i)
      for (int d = 0; d < 3; ++d) centroid[d] += 0.25 * x[3 * i + d];
    for (int i = 0; i < 4 && bad < 0; ++i) {
      double height = 0.0;
      for (int d = 0; d < 3; ++d)
        height += (x[3 * i + d] - reference.plate.origin[d]) * plate_normal[d];
      if (std::fabs(height - mid_plane) > tolerance)
        bad = first_cell + static_cast<long>(cell), kind = 1, values[0] = height,
        values[1] = mid_plane, values[2] = thickness[cell];
    }
    if (bad < 0 && std::fabs(along) < 1.0 - 1e-6)
      bad = first_cell + static_cast<long>(cell), kind = 2, values[0] = along;
    for (int d = 0; d < 2 && bad < 0; ++d)
      if (centroid[d] < domain.lower[d] || centroid[d] > domain.upper[d])
        bad = first_cell + static_cast<long>(cell), kind = 3, values[0] = centroid[0],
        values[1] = centroid[1];
    const int sign = along > 0.0 ? 1 : -1;
    orientation = orientation == 0 ? sign : orientation == sign ? sign : 2;
  }
  // The first offence over the ranks (lowest global cell).
  long first = bad < 0 ? std::numeric_limits<long>::max() : bad;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &first, 1, MPI_LONG, MPI_MIN, comm_));
  int owner = bad >= 0 && bad == first ? 1 : 0;
  double report[4] = {owner ? static_cast<double>(kind) : 0.0, owner ? values[0] : 0.0,
                      owner ? values[1] : 0.0, owner ? values[2] : 0.0};
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, report, 4, MPI_DOUBLE, MPI_SUM, comm_));
  const std::string& file = settings_.mesh_file;
  PetscCheck(
      report[0] != 1.0, comm, PETSC_ERR_USER_INPUT,
      "-shell_mesh %s: cell %ld is off the plate's plane: its corners must lie %g m from the "
      "wetted face (half the thickness %g m behind it), one lies %g m from it",
      file.c_str(), first, report[2], report[3], report[1]);
  PetscCheck(report[0] != 2.0, comm, PETSC_ERR_USER_INPUT,
             "-shell_mesh %s: cell %ld is not flat on the plate's plane (its normal's cosine to "
             "the plate's is %g)",
             file.c_str(), first, report[1]);
  PetscCheck(report[0] != 3.0, comm, PETSC_ERR_USER_INPUT,
             "-shell_mesh %s: cell %ld (centroid x = %g, y = %g) lies outside the water box's top "
             "face [%g, %g] x [%g, %g]: it has no fluid below it",
             file.c_str(), first, report[1], report[2], domain.lower[0], domain.upper[0],
             domain.lower[1], domain.upper[1]);
  const std::size_t dry_part = report[0] == 4.0 ? static_cast<std::size_t>(report[2]) : 0;
  PetscCheck(report[0] != 4.0, comm, PETSC_ERR_USER_INPUT,
             "-shell_mesh %s: cell %ld of the dry part '%s' (not in -cpl_wetted_parts) reaches "
             "%g m into the water: a dry part must lie behind the wetted face, outside the water "
             "box",
             file.c_str(), first,
             dry_part < settings_.parts.size() ? settings_.parts[dry_part].name.c_str() : "?",
             report[1]);
  int orientations[2] = {orientation == 1 || orientation == 2,
                         orientation == -1 || orientation == 2};
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, orientations, 2, MPI_INT, MPI_MAX, comm_));
  PetscCheck(!(orientations[0] && orientations[1]), comm, PETSC_ERR_USER_INPUT,
             "-shell_mesh %s: its cells are not all oriented alike (some normals point along the "
             "plate's normal, some against it): orient the surface consistently",
             file.c_str());
  // The wetted side relative to each cell's own normal (the glue's sides are the cells').
  if (orientations[1])
    for (int& side : *wetted_sides) side = -side;
  PetscFunctionReturn(0);
}

PetscErrorCode SceneStructure::MeshArea(double* area) const {
  PetscFunctionBeginUser;
  double local = 0.0;
  for (std::size_t cell = 0; cell < cell_area_.size(); ++cell)
    if (wetted_cell_[cell]) local += cell_area_[cell];
  PetscCallMPI(MPI_Allreduce(&local, area, 1, MPI_DOUBLE, MPI_SUM, comm_));
  PetscFunctionReturn(0);
}

PetscErrorCode SceneStructure::MarkWettedCells(MPI_Comm comm) {
  PetscFunctionBeginUser;
  const std::size_t n_parts = settings_.parts.size();
  wetted_part_.assign(n_parts, options_.wetted_parts.empty() ? 1 : 0);
  std::string known;
  for (const fem::ShellPart& part : settings_.parts)
    known += (known.empty() ? "" : ", ") + part.name;
  for (const std::string& name : options_.wetted_parts) {
    std::size_t k = 0;
    while (k < n_parts && settings_.parts[k].name != name) ++k;
    PetscCheck(k < n_parts, comm, PETSC_ERR_USER_INPUT,
               "-cpl_wetted_parts: %s has no shell part '%s' (its parts: %s)",
               settings_.mesh_file.empty() ? "the built-in plate" : settings_.mesh_file.c_str(),
               name.c_str(), known.c_str());
    wetted_part_[k] = 1;
  }
  // Each local cell's part, in CellCorners' order.
  cell_part_.clear();
  if (options_.model == StructureModel::kSph) {
    for (long c : sph_coupled_.local_cells()) cell_part_.push_back(sph_model_.cell_part[c]);
  } else {
    cell_part_ = shell_.cell_parts();
  }
  PetscCheck(static_cast<long>(cell_part_.size()) == local_cells_, PETSC_COMM_SELF, PETSC_ERR_PLIB,
             "SceneStructure: %zu cell parts for %ld cells", cell_part_.size(), local_cells_);
  wetted_cell_.resize(cell_part_.size());
  for (std::size_t cell = 0; cell < cell_part_.size(); ++cell)
    wetted_cell_[cell] = part_wetted(static_cast<int>(cell_part_[cell])) ? 1 : 0;
  PetscFunctionReturn(0);
}

PetscErrorCode SceneStructure::Attach(sph::FluidSolver* fluid, bool restarted) {
  PetscFunctionBeginUser;
  if (moving()) {
    fluid->SetStructureStep([this, fluid](double dt) -> PetscErrorCode {
      return glue_.Step(dt, options_.subcycle, fluid, coupled_);
    });
  }
  if (restarted) PetscFunctionReturn(0);  // (the history came with the checkpoint)
  std::array<double, 3> force, shell_momentum;
  PetscCall(StructureSums(*fluid, &force, &shell_momentum));
  PetscCall(Balance(*fluid, force, shell_momentum, &initial_momentum_, &initial_energy_, nullptr));
  last_fluid_energy_ = initial_energy_;
  momentum_scale_ = std::sqrt(initial_momentum_[0] * initial_momentum_[0] +
                              initial_momentum_[1] * initial_momentum_[1] +
                              initial_momentum_[2] * initial_momentum_[2]);
  PetscCall(Record(*fluid));
  PetscFunctionReturn(0);
}

double SceneStructure::MaxStep() const {
  if (options_.model == StructureModel::kRigid) return std::numeric_limits<double>::infinity();
  return static_cast<double>(options_.subcycle) * coupled_->time_step();
}

bool SceneStructure::wall_pairs_along_normal() const {
  return options_.pair_force == WallPairForce::kNormal ||
         (options_.pair_force == WallPairForce::kAuto && options_.model == StructureModel::kSph);
}

io::FieldWriter::CompanionGrid SceneStructure::FieldGrid(std::function<double()> time) const {
  if (options_.model == StructureModel::kSph)
    return sph_shell::ShellParticlesFieldGrid(sph_, std::move(time));
  return fem::ShellFieldGrid(shell_, std::move(time));
}

PetscErrorCode SceneStructure::InterfaceForce(const sph::FluidSolver& fluid,
                                              std::array<double, 3>* force) const {
  const sph::Particles& p = fluid.particles();
  double local[3] = {0.0, 0.0, 0.0};
  PetscFunctionBeginUser;
  for (std::size_t i = fluid.n_fluid_owned(); i < p.n_owned; ++i) {
    local[0] += p.ax[i];
    local[1] += p.ay[i];
    local[2] += p.az[i];
  }
  PetscCallMPI(MPI_Allreduce(local, force->data(), 3, MPI_DOUBLE, MPI_SUM, comm_));
  PetscFunctionReturn(0);
}

PetscErrorCode SceneStructure::StructureSums(const sph::FluidSolver& fluid,
                                             std::array<double, 3>* force,
                                             std::array<double, 3>* shell_momentum) const {
  PetscFunctionBeginUser;
  PetscCall(InterfaceForce(fluid, force));
  *shell_momentum = {0.0, 0.0, 0.0};
  if (moving()) PetscCall(coupled_->Momentum(shell_momentum));
  PetscFunctionReturn(0);
}

PetscErrorCode SceneStructure::Balance(const sph::FluidSolver& fluid,
                                       const std::array<double, 3>& force,
                                       const std::array<double, 3>& shell_momentum,
                                       std::array<double, 3>* momentum, double* energy,
                                       double* structure_energy) const {
  sph::Budget budget;
  PetscFunctionBeginUser;
  PetscCall(fluid.ComputeBudget(&budget));
  const sph::Budget& lost = fluid.lost_budget();
  for (int d = 0; d < 3; ++d) (*momentum)[d] = budget.momentum[d] + lost.momentum[d];
  // The fluid's energy now; the shell's energies are those of its last committed state, one step
  // behind (Record pairs them with the fluid's energy of that time).
  *energy = budget.total_energy() + lost.total_energy() + fluid.interface_compression_work();
  if (structure_energy) *structure_energy = 0.0;
  if (moving()) {
    // The shell's momentum at the fluid's time t^(n+1): M v^(n+1/2) + (dt/2) F^(n+1), the half
    // kick the leapfrog gives next (docs/theory/coupling.md, "Conservation").
    for (int d = 0; d < 3; ++d)
      (*momentum)[d] += shell_momentum[d] + 0.5 * coupled_->last_step_dt() * force[d];
  }
  if (structure_energy && options_.model == StructureModel::kFem) {
    const fem::ShellEnergies& shell = shell_.energies();
    *structure_energy = shell.kinetic + shell.internal + shell.hourglass + shell.damped;
  }
  if (structure_energy && options_.model == StructureModel::kSph) {
    const sph_shell::ShellEnergies& shell = sph_.energies();
    *structure_energy = shell.kinetic + shell.internal + shell.mode_control + shell.damped;
  }
  PetscFunctionReturn(0);
}

double SceneStructure::EnergyChangeRelative(double energy) const {
  return (energy - initial_energy_) / std::max(std::abs(initial_energy_), 1e-300);
}

PetscErrorCode SceneStructure::CheckEnergy(const sph::FluidSolver& fluid) const {
  PetscFunctionBeginUser;
  const double change = std::abs(EnergyChangeRelative(energy_.back()));
  if (!(options_.energy_limit > 0.0) || !(change > options_.energy_limit)) PetscFunctionReturn(0);
  // Where: the fluid particle of the highest pressure (among equals, the first owned one of the
  // lowest rank).
  const sph::Particles& p = fluid.particles();
  struct {
    double pressure;
    int rank;
  } mine = {-std::numeric_limits<double>::infinity(), 0}, best;
  std::size_t worst = 0;
  for (std::size_t i = 0; i < fluid.n_fluid_owned(); ++i)
    if (p.pressure[i] > mine.pressure) {
      mine.pressure = p.pressure[i];
      worst = i;
    }
  PetscCallMPI(MPI_Comm_rank(comm_, &mine.rank));
  PetscCallMPI(MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm_));
  double where[4] = {0.0, 0.0, 0.0, 0.0};
  if (mine.rank == best.rank && fluid.n_fluid_owned() > 0) {
    where[0] = static_cast<double>(p.id[worst]);
    where[1] = p.x[worst];
    where[2] = p.y[worst];
    where[3] = p.z[worst];
  }
  PetscCallMPI(MPI_Bcast(where, 4, MPI_DOUBLE, best.rank, comm_));
  SETERRQ(comm_, PETSC_ERR_NOT_CONVERGED,
          "unstable at step %ld, t = %g: the coupled energy has changed by %.3g of its initial "
          "value, above -cpl_energy_limit = %g; fluid particle %lld at (%g, %g, %g) has the "
          "highest pressure, %g Pa; the last good checkpoint is kept (a plate light against the "
          "water's added mass: refine the fluid, or see docs/theory/coupling.md, \"Added mass\")",
          fluid.step_count(), fluid.time(), change, options_.energy_limit,
          static_cast<long long>(where[0]), where[1], where[2], where[3], best.pressure);
}

PetscErrorCode SceneStructure::Record(const sph::FluidSolver& fluid) {
  std::array<double, 3> force, momentum;
  double energy = 0.0;
  PetscFunctionBeginUser;
  std::array<double, 3> shell_momentum;
  PetscCall(StructureSums(fluid, &force, &shell_momentum));
  double mean_velocity = 0.0, monitor = 0.0, time = fluid.time();
  if (moving()) {
    mean_velocity = shell_momentum[2] / coupled_->total_mass();
    // The shell's velocity is v^(n+1/2): recorded at the half step.
    time -= 0.5 * coupled_->last_step_dt();
    const std::vector<std::array<double, 3>>& history = coupled_->monitor_displacements();
    if (!history.empty()) monitor = history.back()[2];
  }
  largest_crossed_ = std::max(largest_crossed_, fluid.crossed_wall());
  if (moving() && !(first_erosion_time_ < 1e300)) {
    int eroded_here = 0, eroded = 0;
    const std::vector<char>& flags = coupled_->eroded_cells();
    for (std::size_t cell = 0; cell < flags.size(); ++cell)
      eroded_here |= flags[cell] && wetted_cell_[cell] ? 1 : 0;
    PetscCallMPI(MPI_Allreduce(&eroded_here, &eroded, 1, MPI_INT, MPI_MAX, comm_));
    if (eroded) first_erosion_time_ = fluid.time();
  }
  times_.push_back(time);
  mean_velocity_z_.push_back(mean_velocity);
  force_z_.push_back(force[2]);
  monitor_z_.push_back(monitor);
  double structure_energy = 0.0;
  PetscCall(Balance(fluid, force, shell_momentum, &momentum, &energy, &structure_energy));
  momentum_z_.push_back(momentum[2]);
  // The energy of the coupled system at the shell's committed time: the FEM shell's energies are
  // those of the fluid's last step (t^n), the SPH shell's those of the step's end (t^(n+1), its
  // kinetic energy at the velocity the next kick starts from).
  const double fluid_energy = options_.model == StructureModel::kSph ? energy : last_fluid_energy_;
  energy_.push_back(fluid_energy + structure_energy);
  fluid_energy_.push_back(fluid_energy);
  structure_energy_.push_back(structure_energy);
  last_fluid_energy_ = energy;
  PetscCall(CheckEnergy(fluid));
  if (moving()) {
    largest_momentum_error_ =
        std::max(largest_momentum_error_, std::abs(momentum[2] - initial_momentum_[2]));
  }
  PetscFunctionReturn(0);
}

namespace {

// The structure's history columns and scalars, in the order of the checkpoint's /structure.
constexpr int kHistoryColumns = 8;
constexpr const char* kScalarNames[] = {
    "initial_momentum_x",     "initial_momentum_y", "initial_momentum_z",
    "initial_energy",         "momentum_scale",     "last_fluid_energy",
    "largest_momentum_error", "largest_crossed",    "first_erosion_time"};

}  // namespace

bool SceneStructure::WriteCheckpoint(hid_t file) const {
  bool good = true;
  if (options_.model == StructureModel::kFem && shell_.WriteCheckpoint(file, &good) != 0)
    good = false;
  if (options_.model == StructureModel::kSph && sph_.WriteCheckpoint(file, &good) != 0)
    good = false;
  if (moving()) good = glue_.WriteState(file) && good;
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  const std::vector<double>* columns[kHistoryColumns] = {
      &times_,      &mean_velocity_z_, &force_z_,      &monitor_z_,
      &momentum_z_, &energy_,          &fluid_energy_, &structure_energy_};
  const std::size_t rows = times_.size();
  std::vector<double> history(kHistoryColumns * rows);
  for (std::size_t k = 0; k < rows; ++k)
    for (int c = 0; c < kHistoryColumns; ++c) history[kHistoryColumns * k + c] = (*columns[c])[k];
  const double scalars[] = {initial_momentum_[0],    initial_momentum_[1],
                            initial_momentum_[2],    initial_energy_,
                            momentum_scale_,         last_fluid_energy_,
                            largest_momentum_error_, static_cast<double>(largest_crossed_),
                            first_erosion_time_};
  io::Hdf5Id group(H5Gcreate2(file, "structure", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  good = group.valid() && good;
  good = good && io::WriteRows(group.get(), "history", H5T_NATIVE_DOUBLE, history.data(),
                               rank == 0 ? rows : 0, kHistoryColumns, 0, rows) >= 0;
  for (std::size_t k = 0; k < std::size(kScalarNames); ++k)
    good = good && io::WriteScalarAttribute(group.get(), kScalarNames[k], H5T_NATIVE_DOUBLE,
                                            &scalars[k]) >= 0;
  good = group.Close() >= 0 && good;
  return good;
}

PetscErrorCode SceneStructure::ReadCheckpoint(hid_t file, const std::string& path) {
  PetscFunctionBeginUser;
  if (options_.model == StructureModel::kFem) PetscCall(shell_.ReadCheckpoint(file, path));
  if (options_.model == StructureModel::kSph) {
    PetscCall(sph_.ReadCheckpoint(file, path));
    PetscCall(sph_coupled_.UpdateOpenCells());
  }
  if (moving()) PetscCall(glue_.ReadState(file, path));
  io::Hdf5Id group(H5Gopen2(file, "structure", H5P_DEFAULT));
  std::vector<hsize_t> dims;
  bool same_type = false;
  PetscCheck(group.valid() &&
                 io::DatasetInfo(group.get(), "history", H5T_NATIVE_DOUBLE, &dims, &same_type) &&
                 dims.size() == 2 && dims[1] == kHistoryColumns && same_type,
             comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-restart: %s has no structure history (written by a run without a structure?)",
             path.c_str());
  const std::size_t rows = dims[0];
  std::vector<double> history(kHistoryColumns * rows);
  double scalars[std::size(kScalarNames)];
  bool good = io::ReadRows(group.get(), "history", H5T_NATIVE_DOUBLE, history.data(), rows,
                           kHistoryColumns, 0) >= 0;
  for (std::size_t k = 0; k < std::size(kScalarNames); ++k)
    good = io::ReadScalarAttribute(group.get(), kScalarNames[k], H5T_NATIVE_DOUBLE, &scalars[k]) >=
               0 &&
           good;
  PetscCheck(good, comm_, PETSC_ERR_FILE_READ, "-restart: cannot read the structure state of %s",
             path.c_str());
  std::vector<double>* columns[kHistoryColumns] = {&times_,        &mean_velocity_z_, &force_z_,
                                                   &monitor_z_,    &momentum_z_,      &energy_,
                                                   &fluid_energy_, &structure_energy_};
  for (int c = 0; c < kHistoryColumns; ++c) {
    columns[c]->resize(rows);
    for (std::size_t k = 0; k < rows; ++k) (*columns[c])[k] = history[kHistoryColumns * k + c];
  }
  initial_momentum_ = {scalars[0], scalars[1], scalars[2]};
  initial_energy_ = scalars[3];
  momentum_scale_ = scalars[4];
  last_fluid_energy_ = scalars[5];
  largest_momentum_error_ = scalars[6];
  largest_crossed_ = static_cast<long>(scalars[7]);
  first_erosion_time_ = scalars[8];
  PetscFunctionReturn(0);
}

int SceneStructure::PetalCountOf(const std::vector<double>& cell_data, double hole_radius) const {
  // The charge's axis in (u, v); with one symmetry plane the part is turned so that it lies on
  // v >= 0 (fem/hole_figures.hpp).
  double axis_uv[2] = {0.0, 0.0};
  for (int d = 0; d < 3; ++d) {
    const double offset = settings_.monitor_point[d] - settings_.plate.origin[d];
    axis_uv[0] += offset * settings_.plate.axis_u[d];
    axis_uv[1] += offset * settings_.plate.axis_v[d];
  }
  // A symmetry plane on the plate's upper u (v) edge: mirror u (v) so that the part lies on the
  // positive side of the axis.
  const double flip[2] = {
      mirrored_axes_[0] && axis_uv[0] > 0.5 * settings_.plate.size[0] ? -1.0 : 1.0,
      mirrored_axes_[1] && axis_uv[1] > 0.5 * settings_.plate.size[1] ? -1.0 : 1.0};
  std::vector<fem::PlaneCell> cells(cell_data.size() / 9);
  const bool turn = mirrored_axes_[0] && !mirrored_axes_[1];
  for (std::size_t cell = 0; cell < cells.size(); ++cell) {
    for (int i = 0; i < 4; ++i) {
      const double u = flip[0] * (cell_data[9 * cell + 2 * i] - axis_uv[0]);
      const double v = flip[1] * (cell_data[9 * cell + 2 * i + 1] - axis_uv[1]);
      cells[cell].u[i] = turn ? -v : u;
      cells[cell].v[i] = turn ? u : v;
    }
    cells[cell].eroded = cell_data[9 * cell + 8] > 0.5;
  }
  const fem::PlateSymmetry symmetry =
      mirrored_axes_[0] && mirrored_axes_[1]   ? fem::PlateSymmetry::kQuarter
      : mirrored_axes_[0] || mirrored_axes_[1] ? fem::PlateSymmetry::kHalf
                                               : fem::PlateSymmetry::kWhole;
  return fem::PetalCount(cells, 0.0, 0.0, hole_radius, symmetry);
}

PetscErrorCode SceneStructure::GatherPlaneCells(std::vector<double>* cell_data) const {
  // Every wetted cell's corners in the plate's (u, v) plane and its eroded flag (9 values), on
  // every rank.
  std::vector<PetscInt> vertices;
  std::vector<double> corners, thickness, local;
  PetscFunctionBeginUser;
  PetscCall(coupled_->CellCorners(&vertices, &corners, &thickness));
  const std::vector<char>& eroded = coupled_->eroded_cells();
  for (std::size_t cell = 0; cell < thickness.size(); ++cell) {
    if (!wetted_cell_[cell]) continue;  // (the hole is in the wetted plate)
    for (int i = 0; i < 4; ++i) {
      const double* x = &corners[12 * cell + 3 * i];
      double u = 0.0, v = 0.0;
      for (int d = 0; d < 3; ++d) {
        u += (x[d] - settings_.plate.origin[d]) * settings_.plate.axis_u[d];
        v += (x[d] - settings_.plate.origin[d]) * settings_.plate.axis_v[d];
      }
      local.push_back(u);
      local.push_back(v);
    }
    local.push_back(eroded[cell] ? 1.0 : 0.0);
  }
  PetscCall(AllGatherConcatenated(comm_, local, cell_data));
  PetscFunctionReturn(0);
}

PetscErrorCode SceneStructure::SphFractureFigures(io::Json* structure, long* n_failed,
                                                  double* hole_area) const {
  long broken = 0;
  double crack_length = 0.0;
  PetscFunctionBeginUser;
  PetscCall(sph_.BrokenBonds(&broken, &crack_length));
  // (the hole: the failed particles of the wetted parts; the dry parts' are counted apart)
  std::vector<int> failed;
  long all_failed = 0;
  double all_area = 0.0;
  PetscCall(SphShellFailedParticles(sph_, sph_model_, &failed, &all_failed, &all_area));
  *n_failed = 0;
  *hole_area = 0.0;
  for (std::size_t i = 0; i < failed.size(); ++i) {
    if (!failed[i] || !part_wetted(sph_model_.part[i])) continue;
    ++*n_failed;
    *hole_area += sph_model_.area[i];
  }
  structure->Set("dry_failed_particles", all_failed - *n_failed);
  const double* where = sph_.first_break_position();
  structure->Set("broken_bonds", broken)
      .Set("crack_length", symmetry_factor_ * crack_length)
      .Set("failed_particles", *n_failed)
      .Set("first_break_time",
           sph_.first_break_time() >= 0.0 ? io::Json(sph_.first_break_time()) : io::Json())
      .Set("first_break_position", io::Json::ArrayOf({where[0], where[1], where[2]}));
  PetscFunctionReturn(0);
}

PetscErrorCode SceneStructure::Summarise(const sph::FluidSolver& fluid, const FluidScene& scene,
                                         const std::string& dir, io::Json* figures,
                                         std::vector<std::pair<std::string, io::Json>>* budgets) {
  int rank = 0;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  const std::string path = dir + "/structure.csv";
  FILE* file = rank == 0 ? std::fopen(path.c_str(), "w") : nullptr;
  int written = rank != 0 || file != nullptr;
  PetscCallMPI(MPI_Bcast(&written, 1, MPI_INT, 0, comm_));
  PetscCheck(written, comm_, PETSC_ERR_FILE_OPEN, "-output_dir %s: cannot write %s", dir.c_str(),
             path.c_str());
  if (rank == 0) {
    std::fprintf(file,
                 "time,mean_velocity_z,force_z,monitor_uz,momentum_z,energy,fluid_energy,"
                 "structure_energy\n");
    for (std::size_t k = 0; k < times_.size(); ++k)
      std::fprintf(file, "%.10e,%.10e,%.10e,%.10e,%.17e,%.17e,%.17e,%.17e\n", times_[k],
                   mean_velocity_z_[k], force_z_[k], monitor_z_[k], momentum_z_[k], energy_[k],
                   fluid_energy_[k], structure_energy_[k]);
    std::fclose(file);
  }
  const bool fem = options_.model == StructureModel::kFem;
  const bool sph = options_.model == StructureModel::kSph;
  long global_cells = local_cells_;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &global_cells, 1, MPI_LONG, MPI_SUM, comm_));
  const auto peak = std::max_element(mean_velocity_z_.begin(), mean_velocity_z_.end());
  const std::size_t peak_index = static_cast<std::size_t>(peak - mean_velocity_z_.begin());
  const double peak_force = *std::max_element(force_z_.begin(), force_z_.end());
  io::Json structure = io::Json::Object();
  structure.Set("model", kStructureModelNames[static_cast<int>(options_.model)])
      .Set("interface_particles", glue_.n_global())
      .Set("cells", global_cells)
      .Set("wetted_area", area_)
      .Set("peak_wall_pressure", peak_force / area_)
      .Set("star_forest_builds", glue_.n_star_forest_builds());
  {
    // (the largest over the ranks, as timings_s)
    double seconds[2] = {glue_.build_seconds(), glue_.update_seconds()};
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, seconds, 2, MPI_DOUBLE, MPI_MAX, comm_));
    structure.Set("star_forest_build_seconds", seconds[0]).Set("glue_update_seconds", seconds[1]);
  }
  if (fem) PetscCall(fem::ShellFiguresJson(shell_, &structure));
  if (sph) PetscCall(sph_shell::ShellParticlesFiguresJson(sph_, &structure));
  if (moving()) {
    structure.Set("peak_mean_velocity_z", *peak)
        .Set("time_of_peak_mean_velocity", times_[peak_index]);
  }
  if (moving()) {
    // The hole: the eroded cells' reference area (the SPH shell: its failed particles'), in the
    // whole plate (2^n times the modelled part), and its equivalent radius sqrt(A / pi).
    // (wetted cells only; the dry parts' eroded cells are counted apart)
    double eroded_area = 0.0;
    long eroded_cells = 0, dry_eroded = 0;
    const std::vector<char>& eroded = coupled_->eroded_cells();
    for (std::size_t cell = 0; cell < eroded.size(); ++cell) {
      if (!eroded[cell]) continue;
      if (!wetted_cell_[cell]) {
        ++dry_eroded;
        continue;
      }
      eroded_area += cell_area_[cell];
      ++eroded_cells;
    }
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &eroded_area, 1, MPI_DOUBLE, MPI_SUM, comm_));
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &eroded_cells, 1, MPI_LONG, MPI_SUM, comm_));
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &dry_eroded, 1, MPI_LONG, MPI_SUM, comm_));
    structure.Set(sph ? "dry_open_cells" : "dry_cells_eroded", dry_eroded);
    // The centre's deflection up to the first erosion (after it the centre node may belong to a
    // petal or a disc flying off), and the largest deflection of the intact plate at the end.
    double largest_deflection = 0.0;
    for (std::size_t k = 0; k < monitor_z_.size(); ++k)
      if (times_[k] <= first_erosion_time_)
        largest_deflection = std::max(largest_deflection, std::abs(monitor_z_[k]));
    double intact_deflection = 0.0;
    long n_failed = 0;
    double failed_area = 0.0;
    if (sph) {
      // (the largest displacement along the plate's normal of a particle that has not failed)
      PetscCall(SphFractureFigures(&structure, &n_failed, &failed_area));
      const double* u = settings_.plate.axis_u;
      const double* v = settings_.plate.axis_v;
      const sph_shell::Vector3 e3(u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                                  u[0] * v[1] - u[1] * v[0]);
      const std::vector<char> failed = sph_.OwnedFailed();
      for (long i = 0; i < sph_.owned_particles(); ++i)
        if (!failed[i] && part_wetted(sph_model_.part[sph_.owned_global()[i]]))
          intact_deflection = std::max(
              intact_deflection, std::abs((sph_.position(i) - sph_.reference_position(i)).dot(e3)));
      PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &intact_deflection, 1, MPI_DOUBLE, MPI_MAX, comm_));
    } else {
      std::vector<double> corners, velocities, plastic, damage, flags, resultants;
      std::vector<PetscInt> vertices;
      std::vector<double> reference, thickness;
      PetscCall(shell_.CellFields(&corners, &velocities, &plastic, &damage, &flags, &resultants));
      PetscCall(shell_.CellCorners(&vertices, &reference, &thickness));
      const double* u = settings_.plate.axis_u;
      const double* v = settings_.plate.axis_v;
      const double e3[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                            u[0] * v[1] - u[1] * v[0]};
      for (std::size_t cell = 0; cell < flags.size(); ++cell) {
        if (flags[cell] > 0.5 || !wetted_cell_[cell]) continue;
        for (int i = 0; i < 12; i += 3) {
          double along = 0.0;
          for (int d = 0; d < 3; ++d)
            along += (corners[12 * cell + i + d] - reference[12 * cell + i + d]) * e3[d];
          intact_deflection = std::max(intact_deflection, std::abs(along));
        }
      }
      PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &intact_deflection, 1, MPI_DOUBLE, MPI_MAX, comm_));
    }
    double max_plastic_strain = 0.0, max_damage = 0.0;
    if (fem) PetscCall(shell_.MaxPlasticStrain(&max_plastic_strain));
    if (sph) PetscCall(sph_.MaxPlasticStrainAndDamage(&max_plastic_strain, &max_damage));
    // (the SPH shell's hole is the failed particles' area; the cells open to the fluid, those
    // with a failed corner, cover it and a rim of about half a spacing)
    const double hole_area = symmetry_factor_ * (sph ? failed_area : eroded_area);
    const double hole_radius = std::sqrt(hole_area / 3.14159265358979323846);
    std::vector<double> plane_cells;
    PetscCall(GatherPlaneCells(&plane_cells));
    const int petals = PetalCountOf(plane_cells, hole_radius);
    double first_erosion = std::numeric_limits<double>::infinity();
    if (fem) {
      std::vector<std::array<double, 4>> eroded_records;
      PetscCall(shell_.ErodedElements(&eroded_records));
      for (const auto& record : eroded_records) first_erosion = std::min(first_erosion, record[0]);
    }
    if (sph && sph_.first_break_time() >= 0.0) first_erosion = sph_.first_break_time();
    if (sph) {
      structure.Set("open_cells", eroded_cells)
          .Set("open_cell_area", symmetry_factor_ * eroded_area);
      eroded_cells = n_failed;
    }
    // The damage stage reached (docs/theory/coupling.md, "Damage figures").
    const char* stage = eroded_cells == 0 ? (max_plastic_strain > 0.0 ? "bulging" : "elastic")
                        : petals >= 2     ? "petalling"
                                          : "discing";
    structure.Set("hole_area", hole_area)
        .Set("hole_radius", hole_radius)
        .Set("petals", static_cast<long>(petals))
        .Set("damage_stage", stage)
        .Set("first_erosion_time", eroded_cells > 0 ? io::Json(first_erosion) : io::Json())
        .Set("interface_particles_removed", glue_.n_removed())
        .Set("centre_deflection_peak", largest_deflection)
        .Set("centre_deflection_final", monitor_z_.back())
        .Set("largest_intact_deflection_final", intact_deflection);
    PetscCall(PetscPrintf(comm_,
                          "  plate: centre deflection peak %.4e m, final %.4e m; %ld %s, hole "
                          "radius %.4e m (whole plate), %d petals (%s); max plastic strain %.4f\n",
                          largest_deflection, monitor_z_.back(), eroded_cells,
                          sph ? "particles failed" : "cells eroded", hole_radius, petals, stage,
                          max_plastic_strain));
  }
  structure.Set("leaked_particles", largest_crossed_);
  // Where the two partitions put the structure: its cells (DMPlex) and its interface particles
  // (the fluid's RCB) per rank, at the end.
  {
    int n_ranks = 1;
    PetscCallMPI(MPI_Comm_size(comm_, &n_ranks));
    const long local[2] = {local_cells_,
                           static_cast<long>(fluid.particles().n_owned - fluid.n_fluid_owned())};
    std::vector<long> all(2 * n_ranks);
    PetscCallMPI(MPI_Allgather(local, 2, MPI_LONG, all.data(), 2, MPI_LONG, comm_));
    io::Json cells = io::Json::Array(), interface = io::Json::Array();
    for (int r = 0; r < n_ranks; ++r) {
      cells.Push(all[2 * r]);
      interface.Push(all[2 * r + 1]);
    }
    structure.Set("cells_per_rank", cells).Set("interface_particles_per_rank", interface);
  }
  figures->Set("structure", structure);
  PetscCall(PetscPrintf(comm_,
                        "structure (%s): %ld interface particles, %ld cells; peak wall pressure "
                        "%.4e Pa\n",
                        kStructureModelNames[static_cast<int>(options_.model)], glue_.n_global(),
                        global_cells, peak_force / area_));
  if (scene.taylor) {
    const FluidScene::TaylorReference& wave = *scene.taylor;
    io::Json taylor = io::Json::Object();
    taylor.Set("peak_pressure", wave.peak_pressure)
        .Set("decay_time", wave.decay_time)
        .Set("arrival_time", wave.arrival_time)
        .Set("wall_pressure_ratio", peak_force / area_ / (2.0 * wave.peak_pressure));
    if (moving()) {
      analytic::TaylorPlate theory{wave.peak_pressure, wave.decay_time,
                                   coupled_->total_mass() / area_,
                                   wave.density * wave.sound_speed + wave.backing_impedance};
      // The plate's velocity peaks where the pressure on it has fallen back to the ambient (the
      // water cavitates, the plate coasts): the first time after the force's peak at which the
      // force is within 1% of the peak's rise of its initial value.
      const std::size_t force_peak = static_cast<std::size_t>(
          std::max_element(force_z_.begin(), force_z_.end()) - force_z_.begin());
      std::size_t cavitation = force_z_.size() - 1;
      for (std::size_t k = force_peak; k < force_z_.size(); ++k) {
        if (force_z_[k] - force_z_.front() <= 0.01 * (peak_force - force_z_.front())) {
          cavitation = k;
          break;
        }
      }
      const double t_peak = times_[cavitation] - wave.arrival_time;
      taylor.Set("psi", theory.psi())
          .Set("areal_mass", theory.areal_mass)
          .Set("v_max", *peak)
          .Set("v_max_taylor", theory.PeakVelocity())
          .Set("v_max_error", *peak / theory.PeakVelocity() - 1.0)
          .Set("t_peak", t_peak)
          .Set("t_peak_taylor", theory.PeakTime());
      PetscCall(PetscPrintf(comm_,
                            "  Taylor (psi = %.3g): v_max %.4e m/s, theory %.4e m/s (%+.2f%%); "
                            "t_peak %.4e s, theory %.4e s\n",
                            theory.psi(), *peak, theory.PeakVelocity(),
                            100.0 * (*peak / theory.PeakVelocity() - 1.0), t_peak,
                            theory.PeakTime()));
    } else {
      PetscCall(PetscPrintf(comm_, "  rigid wall: peak pressure / 2P = %.4f\n",
                            peak_force / area_ / (2.0 * wave.peak_pressure)));
    }
    figures->Set("taylor", taylor);
  }
  if (scene.reflection) {
    // A plane shock reflected off the plate: the wall pressure's time average (trapezoidal) over
    // the scene's plateau window against the exact reflected pressure of the water's EOS, and its
    // RMS spread about that average.
    const FluidScene::ReflectionReference& wave = *scene.reflection;
    double duration = 0.0, integral = 0.0, square_integral = 0.0;
    for (std::size_t k = 1; k < times_.size(); ++k) {
      const double start = std::max(times_[k - 1], wave.plateau_start);
      const double end = std::min(times_[k], wave.plateau_end);
      if (!(end > start)) continue;
      const double p_a = force_z_[k - 1] / area_, p_b = force_z_[k] / area_;
      const double dt = times_[k] - times_[k - 1];
      const double p_start = p_a + (p_b - p_a) * (start - times_[k - 1]) / dt;
      const double p_end = p_a + (p_b - p_a) * (end - times_[k - 1]) / dt;
      duration += end - start;
      integral += 0.5 * (p_start + p_end) * (end - start);
      square_integral += 0.5 * (p_start * p_start + p_end * p_end) * (end - start);
    }
    const double exact = wave.reflected_pressure - wave.ambient_pressure;
    io::Json reflection = io::Json::Object();
    reflection.Set("ambient_pressure", wave.ambient_pressure)
        .Set("incident_pressure", wave.incident_pressure)
        .Set("incident_velocity", wave.incident_velocity)
        .Set("incident_shock_speed", wave.incident_shock_speed)
        .Set("exact_reflected_pressure", wave.reflected_pressure)
        .Set("exact_reflected_shock_speed", wave.reflected_shock_speed)
        .Set("exact_reflection_factor", exact / wave.incident_pressure)
        .Set("arrival_time", wave.arrival_time)
        .Set("plateau_start", wave.plateau_start)
        .Set("plateau_end", wave.plateau_end)
        .Set("plateau_covered", duration / (wave.plateau_end - wave.plateau_start));
    if (duration > 0.0) {
      const double mean = integral / duration;
      const double spread = std::sqrt(std::max(square_integral / duration - mean * mean, 0.0));
      const double error = (mean - wave.reflected_pressure) / exact;
      reflection.Set("wall_pressure", mean)
          .Set("wall_pressure_spread", spread / exact)
          .Set("error", error);
      PetscCall(PetscPrintf(comm_,
                            "  reflected shock: wall pressure %.4e Pa, exact %.4e Pa (%+.2f%%, "
                            "spread %.2f%%); reflection factor %.4f\n",
                            mean, wave.reflected_pressure, 100.0 * error, 100.0 * spread / exact,
                            exact / wave.incident_pressure));
    } else {
      reflection.Set("wall_pressure", io::Json()).Set("error", io::Json());
    }
    figures->Set("reflection", reflection);
  }
  std::array<double, 3> momentum;
  double energy = 0.0, structure_energy = 0.0;
  std::array<double, 3> force, shell_momentum;
  PetscCall(StructureSums(fluid, &force, &shell_momentum));
  PetscCall(Balance(fluid, force, shell_momentum, &momentum, &energy, &structure_energy));
  double largest_energy_change = 0.0;
  for (double value : energy_)
    largest_energy_change = std::max(largest_energy_change, std::abs(value - initial_energy_));
  energy = energy_.back();
  io::Json coupled = io::Json::Object();
  coupled.Set("energy_initial", initial_energy_)
      .Set("energy_final", energy)
      .Set("energy_change_relative", EnergyChangeRelative(energy))
      .Set("largest_energy_change_relative",
           largest_energy_change / std::max(std::abs(initial_energy_), 1e-300))
      .Set("interface_compression_work", fluid.interface_compression_work());
  if (fem) budgets->emplace_back("structure", fem::ShellEnergyJson(shell_));
  if (sph) budgets->emplace_back("structure", sph_shell::ShellParticlesEnergyJson(sph_));
  if (moving()) {
    coupled.Set("momentum_initial_z", initial_momentum_[2])
        .Set("momentum_final_z", momentum[2])
        .Set("momentum_error_relative", momentum_scale_ > 0.0
                                            ? io::Json(largest_momentum_error_ / momentum_scale_)
                                            : io::Json());
  }
  budgets->emplace_back("coupled", coupled);
  PetscFunctionReturn(0);
}

}  // namespace undex
