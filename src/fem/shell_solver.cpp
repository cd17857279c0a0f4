// The explicit FEM shell solver driver: assembly loops, lumped mass, boundary sets, loads and
// central-difference stepping on TSBASICSYMPLECTIC; see shell_solver.hpp.
#include "fem/shell_solver.hpp"

#include "core/all_gather.hpp"
#include "fem/gmsh_reader.hpp"
#include "fem/shell_triangle.hpp"

#include <algorithm>
#include <cmath>

namespace undex::fem {

ShellSolver::~ShellSolver() {
  Vec* vectors[] = {
      &state_,           &mass_,        &free_mask_,          &external_force_,    &load_,
      &load_previous_,   &increment_,   &committed_position_, &velocity_previous_, &local_position_,
      &local_committed_, &local_force_, &local_load_,         &global_work_};
  for (Vec* vector : vectors) (void)VecDestroy(vector);
  (void)VecDestroy(&ones_);
  (void)VecDestroy(&point_load_);
  (void)ISDestroy(&position_is_);
  (void)ISDestroy(&momentum_is_);
  (void)TSDestroy(&ts_);
  (void)DMDestroy(&dm_);
}

PetscErrorCode ShellSolver::Setup(MPI_Comm comm, const ShellSettings& settings) {
  PetscFunctionBeginUser;
  comm_ = comm;
  settings_ = settings;
  if (settings_.mesh_file.empty()) {
    PetscCall(CreatePlateMesh(comm, settings_.plate, &dm_));
  } else {
    std::vector<std::string> part_names;
    for (const ShellPart& part : settings_.parts) part_names.push_back(part.name);
    PetscCall(CreateGmshMesh(comm, settings_.mesh_file, part_names, settings_.set_names, &dm_));
  }
  PetscCall(SetShellSection(dm_));

  // Local cells and their vertices (uninterpolated mesh: the cone is the 3 or 4 vertices).
  PetscSection local_section, coordinate_section;
  Vec coordinates;
  const PetscScalar* coordinate_array;
  PetscInt cell_start, cell_end, vertex_start, vertex_end;
  PetscCall(DMGetLocalSection(dm_, &local_section));
  PetscCall(DMPlexGetHeightStratum(dm_, 0, &cell_start, &cell_end));
  PetscCall(DMPlexGetDepthStratum(dm_, 0, &vertex_start, &vertex_end));
  PetscCall(DMGetCoordinateSection(dm_, &coordinate_section));
  PetscCall(DMGetCoordinatesLocal(dm_, &coordinates));
  PetscCall(VecGetArrayRead(coordinates, &coordinate_array));
  n_cells_ = cell_end - cell_start;
  PetscInt storage;
  PetscCall(PetscSectionGetStorageSize(local_section, &storage));
  n_local_nodes_ = storage / 6;
  reference_.assign(3 * n_local_nodes_, 0.0);
  for (PetscInt vertex = vertex_start; vertex < vertex_end; ++vertex) {
    PetscInt offset, coordinate_offset;
    PetscCall(PetscSectionGetOffset(local_section, vertex, &offset));
    PetscCall(PetscSectionGetOffset(coordinate_section, vertex, &coordinate_offset));
    for (int d = 0; d < 3; ++d)
      reference_[3 * (offset / 6) + d] = coordinate_array[coordinate_offset + d];
  }
  PetscCall(VecRestoreArrayRead(coordinates, &coordinate_array));
  cell_nodes_.resize(4 * n_cells_);
  cell_part_.assign(n_cells_, 0);
  cell_is_triangle_.assign(n_cells_, 0);
  DMLabel part_label;
  PetscCall(DMGetLabel(dm_, "part", &part_label));
  for (PetscInt cell = cell_start; cell < cell_end; ++cell) {
    if (part_label) {
      PetscInt value;
      PetscCall(DMLabelGetValue(part_label, cell, &value));
      cell_part_[cell - cell_start] = value >= 0 ? value : 0;
    }
    const PetscInt* cone;
    PetscInt cone_size;
    PetscCall(DMPlexGetConeSize(dm_, cell, &cone_size));
    PetscCheck(cone_size == 3 || cone_size == 4, PETSC_COMM_SELF, PETSC_ERR_SUP,
               "shell mesh: cell %" PetscInt_FMT " has %" PetscInt_FMT
               " vertices; only triangles and quadrilaterals are supported",
               cell, cone_size);
    PetscCall(DMPlexGetCone(dm_, cell, &cone));
    // The element loops see 4 corners per cell: a triangle a, b, c has corners a, b, c, c (corner
    // shares 1/3, 1/3, 1/6, 1/6), which keeps one array layout for both element kinds.
    cell_is_triangle_[cell - cell_start] = cone_size == 3 ? 1 : 0;
    for (int i = 0; i < 4; ++i) {
      PetscInt offset;
      PetscCall(PetscSectionGetOffset(local_section, cone[std::min<PetscInt>(i, cone_size - 1)],
                                      &offset));
      cell_nodes_[4 * (cell - cell_start) + i] = offset / 6;
    }
  }
  PetscCall(MPIU_Allreduce(&n_cells_, &global_cells_, 1, MPIU_INT, MPI_SUM, comm));

  // Integration points and histories.
  const int n_points = static_cast<int>(settings_.n_thickness_points);
  thickness_abscissae_.resize(n_points);
  thickness_weights_.resize(n_points);
  GaussLegendre(n_points, thickness_abscissae_.data(), thickness_weights_.data());
  points_.assign(static_cast<size_t>(n_cells_) * n_points, materials::SolidPointState());
  points_trial_ = points_;
  elements_.assign(n_cells_, ShellElementState());
  elements_trial_ = elements_;
  eroded_.assign(n_cells_, 0);
  cell_work_.assign(n_cells_, 0.0);
  cell_work_trial_.assign(n_cells_, 0.0);
  cell_failed_points_.assign(n_cells_, 0);
  cell_pressure_factor_.assign(n_cells_, 1.0);
  cell_charge_distance_.clear();
  for (PetscInt cell = 0; cell < n_cells_; ++cell) {
    double centroid[3] = {0.0, 0.0, 0.0};
    for (int i = 0; i < 4; ++i)
      for (int d = 0; d < 3; ++d)
        centroid[d] += CornerShares(cell)[i] * reference_[3 * cell_nodes_[4 * cell + i] + d];
    cell_pressure_factor_[cell] = PressureProfileFactor(settings_, centroid);
    if (settings_.pressure_profile == PressureProfile::kCharge) {
      double distance_squared = 0.0;
      for (int d = 0; d < 3; ++d)
        distance_squared +=
            (centroid[d] - settings_.charge.centre[d]) * (centroid[d] - settings_.charge.centre[d]);
      cell_charge_distance_.push_back(std::sqrt(distance_squared));
    }
  }
  part_wave_speed_.clear();
  for (const ShellPart& part : settings_.parts)
    part_wave_speed_.push_back(materials::ElasticWaveSpeed(part.material));

  // Vectors.
  PetscCall(DMCreateGlobalVector(dm_, &mass_));
  Vec* globals[] = {&prescribed_velocity_, &free_mask_, &external_force_,     &load_,
                    &load_previous_,       &increment_, &committed_position_, &velocity_previous_,
                    &global_work_};
  for (Vec* vector : globals) PetscCall(VecDuplicate(mass_, vector));
  for (Vec* vector : globals) PetscCall(VecZeroEntries(*vector));
  PetscCall(DMCreateLocalVector(dm_, &local_position_));
  PetscCall(VecDuplicate(local_position_, &local_committed_));
  PetscCall(VecDuplicate(local_position_, &local_force_));
  PetscCall(VecDuplicate(local_position_, &local_load_));
  PetscCall(VecZeroEntries(local_committed_));
  PetscCall(ComputeMass());
  PetscCall(ApplyBoundarySets());
  PetscCall(AssemblePointLoads());
  PetscCall(FindMonitorNode());

  // State [q; v] and the splits.
  PetscInt n_owned, state_start;
  PetscCall(VecGetLocalSize(mass_, &n_owned));
  PetscCall(VecCreateMPI(comm, 2 * n_owned, PETSC_DETERMINE, &state_));
  PetscCall(VecGetOwnershipRange(state_, &state_start, nullptr));
  PetscCall(ISCreateStride(comm, n_owned, state_start, 1, &position_is_));
  PetscCall(ISCreateStride(comm, n_owned, state_start + n_owned, 1, &momentum_is_));
  PetscCall(VecZeroEntries(state_));
  {
    Vec velocity;
    PetscCall(VecGetSubVector(state_, momentum_is_, &velocity));
    PetscScalar* array;
    PetscCall(VecGetArray(velocity, &array));
    for (PetscInt i = 0; i < n_owned; ++i)
      array[i] = i % 6 < 3 ? settings_.initial_velocity[i % 6] : 0.0;
    PetscCall(VecRestoreArray(velocity, &array));
    PetscCall(VecPointwiseMult(velocity, velocity, free_mask_));
    PetscCall(VecAXPY(velocity, 1.0, prescribed_velocity_));
    PetscCall(VecCopy(velocity, velocity_previous_));
    PetscCall(VecRestoreSubVector(state_, momentum_is_, &velocity));
  }

  // Stable step from the initial geometry: dt = safety * min(L_e) / c, c = sqrt(E/(rho(1-nu^2))).
  double min_time = 1e300;
  PetscInt first_invalid = -1;
  double largest_warpage = 0.0;       // ShellElementWarpage over the quads
  PetscInt warped_quads[2] = {0, 0};  // quads beyond the warning level; all quads
  const double kWarpageWarning = 0.01;
  for (PetscInt cell = 0; cell < n_cells_; ++cell) {
    double x[4][3], area, length, normal[3];
    for (int i = 0; i < 4; ++i)
      for (int d = 0; d < 3; ++d) x[i][d] = reference_[3 * cell_nodes_[4 * cell + i] + d];
    CellGeometry(cell, x, &area, &length, normal);
    const bool valid =
        cell_is_triangle_[cell] ? area > 0.0 && length > 0.0 : ShellElementIsValid(x);
    if (!valid && first_invalid < 0) first_invalid = cell;
    if (!cell_is_triangle_[cell]) {
      const double cell_warpage = ShellElementWarpage(x);
      largest_warpage = std::max(largest_warpage, cell_warpage);
      warped_quads[0] += cell_warpage > kWarpageWarning ? 1 : 0;
      warped_quads[1] += 1;
    }
    min_time =
        std::min(min_time, cell_time_scale_[cell] * length / part_wave_speed_[cell_part_[cell]]);
  }
  PetscInt any_invalid = first_invalid >= 0 ? 1 : 0;
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &any_invalid, 1, MPIU_INT, MPI_MAX, comm));
  PetscCheck(!any_invalid, comm, PETSC_ERR_USER_INPUT,
             "%s%s: the mesh has an inverted, non-convex or degenerate quadrilateral",
             settings_.mesh_file.empty() ? "built-in plate" : "-shell_mesh ",
             settings_.mesh_file.c_str());
  // Warped quads: the flat element is too stiff on them (docs/theory/shell.md); the twisted beam
  // at warpage 0.024 / 0.012 / 0.006 is 33% / 9.5% / 0.4% too stiff in-plane.
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &largest_warpage, 1, MPI_DOUBLE, MPI_MAX, comm));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, warped_quads, 2, MPIU_INT, MPI_SUM, comm));
  PetscCheck(largest_warpage <= settings_.warpage_limit, comm, PETSC_ERR_USER_INPUT,
             "%s%s: a quadrilateral is warped by %g (corner distance from its mean plane over "
             "sqrt(area)), above -fem_warpage_limit = %g: the flat Belytschko-Tsay quad cannot "
             "represent it (refine, or use triangles)",
             settings_.mesh_file.empty() ? "built-in plate" : "-shell_mesh ",
             settings_.mesh_file.c_str(), largest_warpage, settings_.warpage_limit);
  if (warped_quads[0] > 0)
    PetscCall(PetscPrintf(comm,
                          "undex: warning: %s%s: %d of %d quadrilaterals warped beyond %g "
                          "(largest %g): the flat quad is too stiff there (the twisted beam at "
                          "0.012 is 9.5%% too stiff); refine or use triangles\n",
                          settings_.mesh_file.empty() ? "built-in plate" : "-shell_mesh ",
                          settings_.mesh_file.c_str(), (int)warped_quads[0], (int)warped_quads[1],
                          kWarpageWarning, largest_warpage));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &min_time, 1, MPI_DOUBLE, MPI_MIN, comm));
  stable_dt_ = settings_.dt_safety * min_time;
  const double limit = min_time;
  PetscCheck(settings_.analysis != ShellAnalysis::kExplicit || settings_.fixed_dt <= limit, comm,
             PETSC_ERR_USER_INPUT,
             "-fem_dt = %g is not allowed: above the stable limit %g s (min L_e / c)",
             settings_.fixed_dt, limit);
  dt_ = settings_.fixed_dt > 0.0 ? settings_.fixed_dt : stable_dt_;
  if (settings_.analysis == ShellAnalysis::kImplicit && settings_.fixed_dt <= 0.0)
    dt_ = 20.0 * stable_dt_;
  last_step_dt_ = dt_;

  PetscCall(TSCreate(comm, &ts_));
  PetscCall(TSSetOptionsPrefix(ts_, "fem_"));
  PetscCall(TSSetType(ts_, TSBASICSYMPLECTIC));
  PetscCall(TSBasicSymplecticSetType(ts_, TSBASICSYMPLECTICSIEULER));
  PetscCall(TSRHSSplitSetIS(ts_, "position", position_is_));
  PetscCall(TSRHSSplitSetIS(ts_, "momentum", momentum_is_));
  PetscCall(TSRHSSplitSetRHSFunction(ts_, "position", nullptr, PositionRHS, this));
  PetscCall(TSRHSSplitSetRHSFunction(ts_, "momentum", nullptr, MomentumRHS, this));
  PetscCall(TSSetApplicationContext(ts_, this));
  PetscCall(TSSetPostStep(ts_, PostStep));
  PetscCall(TSSetTimeStep(ts_, dt_));
  PetscCall(TSSetExactFinalTime(ts_, TS_EXACTFINALTIME_MATCHSTEP));
  PetscCall(TSSetFromOptions(ts_));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::ComputeMass() {
  PetscFunctionBeginUser;
  PetscCall(VecZeroEntries(local_force_));
  PetscScalar* mass;
  PetscCall(VecGetArray(local_force_, &mass));
  element_mass_.resize(2 * n_cells_);
  cell_time_scale_.assign(n_cells_, 1.0);
  double local_added = 0.0;
  double local_total = 0.0;
  for (PetscInt cell = 0; cell < n_cells_; ++cell) {
    double x[4][3], area, length, normal[3];
    for (int i = 0; i < 4; ++i)
      for (int d = 0; d < 3; ++d) x[i][d] = reference_[3 * cell_nodes_[4 * cell + i] + d];
    CellGeometry(cell, x, &area, &length, normal);
    const ShellPart& part = settings_.parts[cell_part_[cell]];
    const double rho = part.material.density, t = part.thickness;
    // Lumped: a quarter of rho t A per node (a third per node of a triangle); rotational inertia
    // scaled up from rho t^3/12 so that rotations never limit the step: I = m max(t^2/12, A/8).
    // Mass scaling: an element whose stable step safety * L_e / c is below -fem_mass_scaling_dt
    // gets its density raised by (target / step)^2, which lengthens its step to the target.
    double factor = 1.0;
    const double element_step = settings_.dt_safety * length / part_wave_speed_[cell_part_[cell]];
    if (settings_.mass_scaling_dt > 0.0 && element_step < settings_.mass_scaling_dt)
      factor = std::pow(settings_.mass_scaling_dt / element_step, 2);
    cell_time_scale_[cell] = std::sqrt(factor);
    const double nodal_mass = 0.25 * rho * t * area * factor;  // per corner of a quad
    local_added += (factor - 1.0) * rho * t * area;
    const double inertia = nodal_mass * std::max(t * t / 12.0, area / 8.0);
    element_mass_[2 * cell] = nodal_mass;
    element_mass_[2 * cell + 1] = inertia;
    local_total += 4.0 * nodal_mass;
    for (int i = 0; i < 4; ++i) {
      PetscScalar* node = mass + 6 * cell_nodes_[4 * cell + i];
      const double corner_factor = 4.0 * CornerShares(cell)[i];
      for (int d = 0; d < 3; ++d) {
        node[d] += corner_factor * nodal_mass;
        node[3 + d] += corner_factor * inertia;
      }
    }
  }
  PetscCall(VecRestoreArray(local_force_, &mass));
  PetscCall(VecZeroEntries(mass_));
  PetscCall(DMLocalToGlobal(dm_, local_force_, ADD_VALUES, mass_));
  PetscCall(MPIU_Allreduce(&local_total, &total_mass_, 1, MPI_DOUBLE, MPI_SUM, comm_));
  PetscCall(MPIU_Allreduce(&local_added, &added_mass_, 1, MPI_DOUBLE, MPI_SUM, comm_));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::ForEachOwnedSetVertex(
    const std::string& set_name, PetscInt owned_start,
    const std::function<void(PetscInt)>& visit) const {
  PetscSection global_section;
  DMLabel label;
  IS points = nullptr;
  PetscFunctionBeginUser;
  PetscCall(DMGetGlobalSection(dm_, &global_section));
  PetscCall(DMGetLabel(dm_, set_name.c_str(), &label));
  if (label) PetscCall(DMLabelGetStratumIS(label, 1, &points));
  if (!points) PetscFunctionReturn(0);
  PetscInt n_points;
  const PetscInt* point_array;
  PetscCall(ISGetLocalSize(points, &n_points));
  PetscCall(ISGetIndices(points, &point_array));
  for (PetscInt p = 0; p < n_points; ++p) {
    PetscInt dof, offset;
    PetscCall(PetscSectionGetDof(global_section, point_array[p], &dof));
    PetscCall(PetscSectionGetOffset(global_section, point_array[p], &offset));
    if (dof <= 0 || offset < 0) continue;  // owned elsewhere
    visit(offset - owned_start);
  }
  PetscCall(ISRestoreIndices(points, &point_array));
  PetscCall(ISDestroy(&points));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::ApplyBoundarySets() {
  PetscInt owned_start;
  PetscFunctionBeginUser;
  PetscCall(VecSet(free_mask_, 1.0));
  PetscCall(VecGetOwnershipRange(free_mask_, &owned_start, nullptr));
  PetscScalar* mask;
  PetscCall(VecGetArray(free_mask_, &mask));
  for (const auto& [set_name, fixed] : settings_.fixed_dofs) {
    DMLabel label;
    PetscCall(DMGetLabel(dm_, set_name.c_str(), &label));
    PetscCheck(label, comm_, PETSC_ERR_USER_INPUT, "-shell_bc_%s: no boundary set named %s",
               set_name.c_str(), set_name.c_str());
    const std::array<bool, 6>& dofs = fixed;
    PetscCall(ForEachOwnedSetVertex(set_name, owned_start, [&](PetscInt first) {
      for (int d = 0; d < 6; ++d)
        if (dofs[d]) mask[first + d] = 0.0;
    }));
  }
  PetscScalar* prescribed;
  PetscCall(VecGetArray(prescribed_velocity_, &prescribed));
  for (const auto& [set_name, velocity] : settings_.prescribed_velocities) {
    const std::array<double, 3>& value = velocity;
    PetscCall(ForEachOwnedSetVertex(set_name, owned_start, [&](PetscInt first) {
      for (int d = 0; d < 3; ++d) {
        mask[first + d] = 0.0;
        prescribed[first + d] = value[d];
      }
    }));
  }
  PetscCall(VecRestoreArray(prescribed_velocity_, &prescribed));
  PetscCall(VecRestoreArray(free_mask_, &mask));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::AssemblePointLoads() {
  PetscInt owned_start;
  PetscFunctionBeginUser;
  if (settings_.point_loads.empty()) PetscFunctionReturn(0);
  PetscCall(VecDuplicate(mass_, &point_load_));
  PetscCall(VecZeroEntries(point_load_));
  PetscCall(VecGetOwnershipRange(point_load_, &owned_start, nullptr));
  PetscScalar* load;
  PetscCall(VecGetArray(point_load_, &load));
  for (const auto& [set_name, force] : settings_.point_loads) {
    const auto& value = force;
    PetscCall(ForEachOwnedSetVertex(set_name, owned_start, [&](PetscInt first) {
      for (int d = 0; d < 3; ++d) load[first + d] += value[d];
    }));
  }
  PetscCall(VecRestoreArray(point_load_, &load));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::FindMonitorNode() {
  PetscSection global_section;
  PetscInt owned_start, vertex_start, vertex_end;
  PetscSection local_section;
  PetscFunctionBeginUser;
  PetscCall(DMGetGlobalSection(dm_, &global_section));
  PetscCall(DMGetLocalSection(dm_, &local_section));
  PetscCall(VecGetOwnershipRange(mass_, &owned_start, nullptr));
  PetscCall(DMPlexGetDepthStratum(dm_, 0, &vertex_start, &vertex_end));
  struct {
    double distance;
    int rank;
  } best = {1e300, 0}, global_best;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  best.rank = rank;
  PetscInt best_offset = -1;
  for (PetscInt vertex = vertex_start; vertex < vertex_end; ++vertex) {
    PetscInt global_offset, local_offset;
    PetscCall(PetscSectionGetOffset(global_section, vertex, &global_offset));
    if (global_offset < 0) continue;
    PetscCall(PetscSectionGetOffset(local_section, vertex, &local_offset));
    double distance = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double delta = reference_[3 * (local_offset / 6) + d] - settings_.monitor_point[d];
      distance += delta * delta;
    }
    // Ties go to the smallest global offset, so the choice does not depend on the partition.
    if (distance < best.distance - 1e-14 ||
        (std::fabs(distance - best.distance) <= 1e-14 && global_offset < best_offset)) {
      best.distance = distance;
      best_offset = global_offset;
    }
  }
  PetscCallMPI(MPI_Allreduce(&best, &global_best, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm_));
  monitor_owner_offset_ = global_best.rank == rank ? best_offset - owned_start : -1;
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::RecordMonitor(double time) {
  PetscFunctionBeginUser;
  double displacement[3] = {0.0, 0.0, 0.0};
  Vec position;
  PetscCall(VecGetSubVector(state_, position_is_, &position));
  if (monitor_owner_offset_ >= 0) {
    const PetscScalar* array;
    PetscCall(VecGetArrayRead(position, &array));
    for (int d = 0; d < 3; ++d) displacement[d] = array[monitor_owner_offset_ + d];
    PetscCall(VecRestoreArrayRead(position, &array));
  }
  PetscCall(VecRestoreSubVector(state_, position_is_, &position));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, displacement, 3, MPI_DOUBLE, MPI_SUM, comm_));
  monitor_times_.push_back(time);
  monitor_displacements_.push_back({displacement[0], displacement[1], displacement[2]});
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::PositionRHS(TS, PetscReal, Vec velocity, Vec rate, void*) {
  PetscFunctionBeginUser;
  PetscCall(VecCopy(velocity, rate));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::MomentumRHS(TS, PetscReal time, Vec position, Vec rate, void* context) {
  PetscFunctionBeginUser;
  PetscCall(static_cast<ShellSolver*>(context)->ComputeForces(time, position, rate));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::ComputeForces(PetscReal time, Vec position, Vec acceleration) {
  PetscFunctionBeginUser;
  // Increment since the committed state, and the current configuration with ghosts.
  PetscCall(VecWAXPY(increment_, -1.0, committed_position_, position));
  PetscCall(VecCopy(position, global_work_));
  PetscCall(DMGlobalToLocal(dm_, global_work_, INSERT_VALUES, local_position_));
  PetscCall(VecZeroEntries(local_force_));
  // Surface loads (pressure, area load) only when there are any: otherwise the load is the
  // external nodal-force Vec alone, and its assembly is skipped.
  const double pressure = PressureAt(settings_, time);
  const bool charge = settings_.pressure_profile == PressureProfile::kCharge;
  // The water's radiation term -Z v_n with the lagged normal velocity v^(n-1/2) (the damping's).
  const double impedance = settings_.pressure_impedance;
  const bool surface_loads = pressure != 0.0 || charge || impedance > 0.0 ||
                             settings_.area_load[0] != 0.0 || settings_.area_load[1] != 0.0 ||
                             settings_.area_load[2] != 0.0;
  const double lagged_dt = last_step_dt();
  if (surface_loads) PetscCall(VecZeroEntries(local_load_));
  const PetscScalar *u, *u_committed;
  PetscScalar *force, *load;
  PetscCall(VecGetArrayRead(local_position_, &u));
  PetscCall(VecGetArrayRead(local_committed_, &u_committed));
  PetscCall(VecGetArray(local_force_, &force));
  PetscCall(VecGetArray(local_load_, &load));

  ShellElementParameters parameters;
  parameters.n_thickness_points = static_cast<int>(settings_.n_thickness_points);
  parameters.thickness_abscissae = thickness_abscissae_.data();
  parameters.thickness_weights = thickness_weights_.data();
  parameters.shear_correction = settings_.shear_correction;
  parameters.hourglass_form = settings_.hourglass_form;
  parameters.hourglass_coefficient = settings_.hourglass_coefficient;
  parameters.triangle_shear_alpha = settings_.triangle_shear_alpha;
  parameters.drilling_stiffness = settings_.drilling_stiffness;
  const int n_points = parameters.n_thickness_points;
  double internal = 0.0, hourglass = 0.0, min_time = 1e300;
  for (PetscInt cell = 0; cell < n_cells_; ++cell) {
    const ShellPart& part = settings_.parts[cell_part_[cell]];
    parameters.thickness = part.thickness;
    parameters.material = &part.material;
    double x[4][3], increments[4][6], x_midpoint[4][3];
    for (int i = 0; i < 4; ++i) {
      const PetscInt node = cell_nodes_[4 * cell + i];
      for (int d = 0; d < 3; ++d) x[i][d] = reference_[3 * node + d] + u[6 * node + d];
      for (int d = 0; d < 6; ++d) increments[i][d] = u[6 * node + d] - u_committed[6 * node + d];
      for (int d = 0; midpoint_strains_ && d < 3; ++d)
        x_midpoint[i][d] = x[i][d] - 0.5 * increments[i][d];
    }
    const double(*strain_coordinates)[3] = midpoint_strains_ ? x_midpoint : nullptr;
    if (eroded_[cell]) {
      // Removed from the assembly: no force or load. The forces it had at the last step still do
      // work over this increment (trapezoidal rule with a zero new force), then nothing.
      double work = 0.0;
      for (int i = 0; i < 4; ++i)
        for (int d = 0; d < 6; ++d)
          work += 0.5 *
                  (elements_[cell].stress_nodal_force[i][d] +
                   elements_[cell].hourglass_nodal_force[i][d]) *
                  increments[i][d];
      internal += work;
      cell_work_trial_[cell] = work;
      elements_trial_[cell] = ShellElementState();
      continue;
    }
    ShellElementResult result;
    if (cell_is_triangle_[cell]) {
      ShellTriangleForces(parameters, x, increments, last_step_dt_,
                          &points_[static_cast<size_t>(cell) * n_points], elements_[cell],
                          &points_trial_[static_cast<size_t>(cell) * n_points],
                          &elements_trial_[cell], &result, strain_coordinates);
    } else {
      ShellElementForces(parameters, x, increments, last_step_dt_, &element_mass_[2 * cell],
                         &points_[static_cast<size_t>(cell) * n_points], elements_[cell],
                         &points_trial_[static_cast<size_t>(cell) * n_points],
                         &elements_trial_[cell], &result, strain_coordinates);
    }
    internal += result.internal_work;
    hourglass += result.hourglass_work;
    cell_failed_points_[cell] = result.failed_points;
    cell_work_trial_[cell] = result.internal_work + result.hourglass_work;
    min_time = std::min(min_time, cell_time_scale_[cell] * result.characteristic_length /
                                      part_wave_speed_[cell_part_[cell]]);
    // The element's pressure: the profile's (or the charge law's at its distance), less the
    // water's radiation term and not below 0 where an impedance is given.
    double cell_pressure = charge
                               ? ChargePressure(settings_.charge, cell_charge_distance_[cell], time)
                               : pressure * cell_pressure_factor_[cell];
    if (surface_loads && impedance > 0.0) {
      double normal_velocity = 0.0;
      for (int i = 0; lagged_dt > 0.0 && i < 4; ++i)
        for (int d = 0; d < 3; ++d)
          normal_velocity +=
              CornerShares(cell)[i] * increments[i][d] * result.normal[d] / lagged_dt;
      cell_pressure = std::max(cell_pressure - impedance * normal_velocity, 0.0);
    }
    for (int i = 0; i < 4; ++i) {
      const PetscInt node = cell_nodes_[4 * cell + i];
      for (int d = 0; d < 6; ++d) force[6 * node + d] -= result.nodal_force[i][d];
      // Pressure along the normal and the area load: a quarter of the element's per node (a third
      // per node of a triangle).
      for (int d = 0; surface_loads && d < 3; ++d)
        load[6 * node + d] += CornerShares(cell)[i] * result.area *
                              (cell_pressure * result.normal[d] + settings_.area_load[d]);
    }
  }
  PetscCall(VecRestoreArray(local_load_, &load));
  PetscCall(VecRestoreArray(local_force_, &force));
  PetscCall(VecRestoreArrayRead(local_committed_, &u_committed));
  PetscCall(VecRestoreArrayRead(local_position_, &u));
  trial_internal_ = internal;
  trial_hourglass_ = hourglass;
  trial_stable_dt_ = settings_.dt_safety * min_time;

  // Assemble: internal (negative) forces into `acceleration`, loads into load_.
  PetscCall(VecZeroEntries(acceleration));
  PetscCall(DMLocalToGlobal(dm_, local_force_, ADD_VALUES, acceleration));
  if (surface_loads) {
    PetscCall(VecZeroEntries(load_));
    PetscCall(DMLocalToGlobal(dm_, local_load_, ADD_VALUES, load_));
    PetscCall(VecAXPY(load_, 1.0, external_force_));
  } else {
    PetscCall(VecCopy(external_force_, load_));
  }
  if (point_load_) PetscCall(VecAXPY(load_, 1.0, point_load_));
  if (load_factor_ != 1.0) PetscCall(VecScale(load_, load_factor_));
  PetscCall(VecAXPY(acceleration, 1.0, load_));
  // External work over the increment (trapezoidal in the load).
  PetscScalar work_now, work_previous;
  PetscCall(VecDot(load_, increment_, &work_now));
  PetscCall(VecDot(load_previous_, increment_, &work_previous));
  trial_external_ = 0.5 * (work_now + work_previous);
  // Mass-proportional damping with the lagged velocity v^(n-1/2) = increment / dt.
  trial_damped_ = 0.0;
  if (settings_.damping > 0.0) {
    PetscCall(VecPointwiseMult(global_work_, mass_, increment_));
    PetscScalar damped;
    PetscCall(VecDot(global_work_, increment_, &damped));
    trial_damped_ = settings_.damping * damped / last_step_dt_;
    PetscCall(VecAXPY(acceleration, -settings_.damping / last_step_dt_, global_work_));
  }
  PetscCall(VecPointwiseDivide(acceleration, acceleration, mass_));
  // Variable steps: central difference advances v^(n-1/2) -> v^(n+1/2) over (dt_(n-1) + dt_n)/2,
  // while TSBASICSYMPLECTIC multiplies the rate by dt_n: scale the rate accordingly.
  PetscReal step;
  PetscCall(TSGetTimeStep(ts_, &step));
  const double previous_step = last_step_dt();
  if (scale_rate_ && step > 0.0 && std::fabs(step - previous_step) > 1e-12 * step)
    PetscCall(VecScale(acceleration, 0.5 * (previous_step + step) / step));
  PetscCall(VecPointwiseMult(acceleration, acceleration, free_mask_));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &trial_internal_, 1, MPI_DOUBLE, MPI_SUM, comm_));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &trial_hourglass_, 1, MPI_DOUBLE, MPI_SUM, comm_));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &trial_stable_dt_, 1, MPI_DOUBLE, MPI_MIN, comm_));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::PostStep(TS ts) {
  void* context;
  PetscReal time;
  PetscFunctionBeginUser;
  PetscCall(TSGetApplicationContext(ts, &context));
  PetscCall(TSGetTime(ts, &time));
  PetscCall(static_cast<ShellSolver*>(context)->CommitStep(time));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::CommitStep(PetscReal time) {
  PetscFunctionBeginUser;
  PetscCheck(
      std::isfinite(trial_internal_) && std::isfinite(trial_hourglass_) && trial_stable_dt_ > 0.0,
      comm_, PETSC_ERR_NOT_CONVERGED,
      "shell solver: non-finite or collapsed state at step %d, t = %g s (unstable; try a "
      "smaller -fem_dt_safety)",
      (int)steps_, (double)time);
  // The step just taken evaluated forces at q^n (the trial state): commit it.
  std::swap(points_, points_trial_);
  std::swap(elements_, elements_trial_);
  energies_.internal += trial_internal_;
  for (PetscInt cell = 0; cell < n_cells_; ++cell) cell_work_[cell] += cell_work_trial_[cell];
  PetscCall(ErodeFailedElements(time));
  energies_.hourglass += trial_hourglass_;
  energies_.external_work += trial_external_;
  energies_.damped += trial_damped_;
  PetscCall(VecAXPY(committed_position_, 1.0, increment_));
  PetscCall(VecCopy(local_position_, local_committed_));
  PetscCall(VecCopy(load_, load_previous_));
  // Kinetic energy at t^n: (1/2) m v^(n-1/2) . v^(n+1/2), the quantity leapfrog conserves.
  Vec velocity;
  PetscCall(VecGetSubVector(state_, momentum_is_, &velocity));
  PetscCall(VecPointwiseMult(global_work_, mass_, velocity));
  PetscScalar kinetic;
  PetscCall(VecDot(global_work_, velocity_previous_, &kinetic));
  energies_.kinetic = 0.5 * kinetic;
  PetscCall(VecCopy(velocity, velocity_previous_));
  PetscCall(VecRestoreSubVector(state_, momentum_is_, &velocity));
  ++steps_;
  PetscReal previous_time = monitor_times_.empty() ? 0.0 : monitor_times_.back();
  last_step_dt_ = time - previous_time > 0.0 ? time - previous_time : last_step_dt_;
  PetscCall(RecordMonitor(time));
  // The stable step shrinks with the elements; a fixed step is kept.
  stable_dt_ = trial_stable_dt_;
  if (settings_.fixed_dt <= 0.0 && stable_dt_ < dt_) dt_ = stable_dt_;
  const double step = NextStep(time);
  if (step > 1e-9 * dt_) PetscCall(TSSetTimeStep(ts_, step));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::ErodeFailedElements(double time) {
  PetscFunctionBeginUser;
  if (settings_.erosion_fraction <= 0.0) PetscFunctionReturn(0);
  const int n_points = static_cast<int>(settings_.n_thickness_points);
  const int threshold =
      std::max(1, static_cast<int>(std::ceil(settings_.erosion_fraction * n_points - 1e-9)));
  const PetscScalar* u;
  PetscCall(VecGetArrayRead(local_committed_, &u));
  double eroded_work = 0.0;
  for (PetscInt cell = 0; cell < n_cells_; ++cell) {
    // The committed points are those of the last force evaluation, which counted the failed ones.
    if (eroded_[cell] || cell_failed_points_[cell] < threshold) continue;
    eroded_[cell] = 1;
    eroded_work += cell_work_[cell];
    std::array<double, 4> record = {time, 0.0, 0.0, 0.0};
    for (int i = 0; i < 4; ++i) {
      const PetscInt node = cell_nodes_[4 * cell + i];
      for (int d = 0; d < 3; ++d)
        record[1 + d] += CornerShares(cell)[i] * (reference_[3 * node + d] + u[6 * node + d]);
    }
    local_eroded_.push_back(record);
  }
  PetscCall(VecRestoreArrayRead(local_committed_, &u));
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &eroded_work, 1, MPI_DOUBLE, MPI_SUM, comm_));
  energies_.eroded += eroded_work;
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::PointDisplacements(
    std::vector<std::pair<std::string, std::array<double, 3>>>* displacements) const {
  PetscInt owned_start;
  PetscFunctionBeginUser;
  displacements->clear();
  PetscCall(VecGetOwnershipRange(mass_, &owned_start, nullptr));
  Vec position;
  const PetscScalar* u;
  PetscCall(VecGetSubVector(state_, position_is_, &position));
  PetscCall(VecGetArrayRead(position, &u));
  for (const std::string& set_name : settings_.set_names) {
    PetscInt owned = 0;
    double values[3] = {0.0, 0.0, 0.0};
    PetscCall(ForEachOwnedSetVertex(set_name, owned_start, [&](PetscInt first) {
      ++owned;
      for (int d = 0; d < 3; ++d) values[d] = u[first + d];
    }));
    PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &owned, 1, MPIU_INT, MPI_SUM, comm_));
    PetscCall(MPIU_Allreduce(MPI_IN_PLACE, values, 3, MPI_DOUBLE, MPI_SUM, comm_));
    if (owned == 1) displacements->push_back({set_name, {values[0], values[1], values[2]}});
  }
  PetscCall(VecRestoreArrayRead(position, &u));
  PetscCall(VecRestoreSubVector(state_, position_is_, &position));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::ErodedElements(std::vector<std::array<double, 4>>* eroded) const {
  PetscFunctionBeginUser;
  PetscCall(AllGatherConcatenated(comm_, local_eroded_, eroded));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::StaticResidual(SNES, Vec displacement, Vec residual, void* context) {
  PetscFunctionBeginUser;
  ShellSolver* solver = static_cast<ShellSolver*>(context);
  // R = F_int(u) - F_ext on free dofs (the negative of M * acceleration), R = u on fixed dofs.
  PetscCall(solver->ComputeForces(solver->static_time_, displacement, residual));
  PetscCall(VecPointwiseMult(residual, residual, solver->mass_));
  PetscCall(VecScale(residual, -1.0));
  PetscCall(VecWAXPY(solver->global_work_, -1.0, solver->free_mask_, solver->ones_));
  PetscCall(VecPointwiseMult(solver->global_work_, solver->global_work_, displacement));
  PetscCall(VecAXPY(residual, 1.0, solver->global_work_));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::PrepareStaticOperators() {
  PetscFunctionBeginUser;
  PetscCheck(settings_.damping == 0.0, comm_, PETSC_ERR_USER_INPUT,
             "-shell_damping is for explicit dynamic relaxation; it must be 0 with -fem_analysis "
             "static or implicit");
  // The drilling spring keeps the rotations about the element normals, which nothing else
  // resists on a flat mesh, from making the stiffness singular.
  PetscCheck(settings_.drilling_stiffness > 0.0, comm_, PETSC_ERR_USER_INPUT,
             "-fem_drilling_stiffness = 0 is not allowed with -fem_analysis static or implicit: "
             "must be > 0 (the drilling rotations make the stiffness singular)");
  settings_.hourglass_form = HourglassForm::kStiffness;  // a viscous form has no static meaning
  scale_rate_ = false;
  // Increments of a Newton iteration are whole load steps: measure them at the midpoint.
  midpoint_strains_ = true;
  if (!ones_) PetscCall(VecDuplicate(mass_, &ones_));
  PetscCall(VecSet(ones_, 1.0));
  PetscCall(DMSetBasicAdjacency(dm_, PETSC_FALSE, PETSC_TRUE));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::CreateStiffnessColoring(Mat jacobian) {
  MatColoring coloring;
  ISColoring is_coloring;
  PetscFunctionBeginUser;
  PetscCall(MatFDColoringDestroy(&stiffness_coloring_));
  PetscCall(MatColoringCreate(jacobian, &coloring));
  PetscCall(MatColoringSetType(coloring, MATCOLORINGGREEDY));
  PetscCall(MatColoringSetDistance(coloring, 2));
  PetscCall(MatColoringApply(coloring, &is_coloring));
  PetscCall(MatColoringDestroy(&coloring));
  PetscCall(MatFDColoringCreate(jacobian, is_coloring, &stiffness_coloring_));
  PetscCall(MatFDColoringSetFunction(
      stiffness_coloring_, (PetscErrorCode(*)(void))(void (*)(void))StaticResidual, this));
  // Differencing steps 1.5e-8 max(|u_j|, 1) (m, rad): PETSc's default floor (1.5e-6 of that)
  // puts the steps of small rotations below the round-off of the residual, which leaves the
  // bending and drilling columns of the Jacobian noise. -fem_mat_fd_coloring_umin overrides.
  PetscCall(MatFDColoringSetParameters(stiffness_coloring_, PETSC_DEFAULT, 1.0));
  PetscCall(PetscObjectSetOptionsPrefix((PetscObject)stiffness_coloring_, "fem_"));
  PetscCall(MatFDColoringSetFromOptions(stiffness_coloring_));
  PetscCall(MatFDColoringSetUp(jacobian, is_coloring, stiffness_coloring_));
  PetscCall(ISColoringDestroy(&is_coloring));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::SolveStatic(double time) {
  SNES snes;
  KSP ksp;
  PC pc;
  Mat jacobian;
  Vec displacement, residual;
  PetscFunctionBeginUser;
  static_time_ = time;
  PetscCall(PrepareStaticOperators());
  PetscCall(DMCreateMatrix(dm_, &jacobian));
  PetscCall(CreateStiffnessColoring(jacobian));
  PetscCall(DMCreateGlobalVector(dm_, &displacement));
  PetscCall(VecDuplicate(displacement, &residual));
  {
    Vec position;
    PetscCall(VecGetSubVector(state_, position_is_, &position));
    PetscCall(VecCopy(position, displacement));
    PetscCall(VecRestoreSubVector(state_, position_is_, &position));
  }
  PetscCall(SNESCreate(comm_, &snes));
  PetscCall(SNESSetOptionsPrefix(snes, "fem_"));
  PetscCall(SNESSetFunction(snes, nullptr, StaticResidual, this));
  PetscCall(SNESSetJacobian(snes, jacobian, jacobian, SNESComputeJacobianDefaultColor,
                            stiffness_coloring_));
  PetscCall(SNESGetKSP(snes, &ksp));
  PetscCall(KSPSetType(ksp, KSPPREONLY));
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(PCSetType(pc, PCLU));
  PetscCall(SNESSetTolerances(snes, 1e-12, 1e-10, 1e-12, 50, 10000));
  // Full Newton steps by default: the backtracking line search judges a step by the 2-norm of a
  // residual that mixes forces and moments, and cut good steps to 5% on a curved roof (50
  // iterations instead of 6). -fem_snes_linesearch_type bt brings it back.
  {
    SNESLineSearch line_search;
    PetscCall(SNESGetLineSearch(snes, &line_search));
    PetscCall(SNESLineSearchSetType(line_search, SNESLINESEARCHBASIC));
  }
  PetscCall(SNESSetFromOptions(snes));
  if (monitor_times_.empty()) PetscCall(RecordMonitor(0.0));
  static_newton_iterations_.clear();
  const double start_time = monitor_times_.back();
  const PetscInt n_steps = settings_.static_steps;
  for (PetscInt step = 1; step <= n_steps; ++step) {
    // Load increment `step`: the loads at `time` times step / n_steps, from the committed state.
    load_factor_ = static_cast<double>(step) / n_steps;
    PetscCall(SNESSolve(snes, nullptr, displacement));
    SNESConvergedReason reason;
    PetscInt iterations;
    PetscCall(SNESGetConvergedReason(snes, &reason));
    PetscCall(SNESGetIterationNumber(snes, &iterations));
    PetscCheck(reason > 0, comm_, PETSC_ERR_NOT_CONVERGED,
               "-fem_analysis static: Newton did not converge in load increment %d of %d (SNES "
               "reason %d; raise -fem_static_steps)",
               (int)step, (int)n_steps, (int)reason);
    static_newton_iterations_.push_back(iterations);
    // The solution becomes the state (velocities zero); re-evaluate there (the differencing moved
    // the trial state) and commit it as a step.
    Vec position;
    PetscCall(VecGetSubVector(state_, position_is_, &position));
    PetscCall(VecCopy(displacement, position));
    PetscCall(VecRestoreSubVector(state_, position_is_, &position));
    PetscCall(ComputeForces(static_time_, displacement, residual));
    PetscCall(CommitStep(start_time + (time - start_time) * load_factor_));
  }
  load_factor_ = 1.0;
  PetscCall(VecDestroy(&residual));
  PetscCall(VecDestroy(&displacement));
  PetscCall(MatFDColoringDestroy(&stiffness_coloring_));
  PetscCall(MatDestroy(&jacobian));
  PetscCall(SNESDestroy(&snes));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::ImplicitResidual(TS, PetscReal time, Vec u, Vec, Vec a, Vec residual,
                                             void* context) {
  PetscFunctionBeginUser;
  ShellSolver* solver = static_cast<ShellSolver*>(context);
  // R = M a + F_int(u) - F_ext(t) on free dofs; u (+ the weak rotational spring) on fixed dofs.
  solver->static_time_ = time;
  PetscCall(StaticResidual(nullptr, u, residual, solver));
  PetscCall(VecPointwiseMult(solver->global_work_, solver->mass_, a));
  PetscCall(VecPointwiseMult(solver->global_work_, solver->global_work_, solver->free_mask_));
  PetscCall(VecAXPY(residual, 1.0, solver->global_work_));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::ImplicitJacobian(TS, PetscReal time, Vec u, Vec, Vec, PetscReal,
                                             PetscReal shift_a, Mat jacobian, Mat, void* context) {
  PetscFunctionBeginUser;
  ShellSolver* solver = static_cast<ShellSolver*>(context);
  // J = K(u) (colored finite differences of the static residual) + shift_a M on free dofs.
  solver->static_time_ = time;
  PetscCall(MatFDColoringApply(jacobian, solver->stiffness_coloring_, u, nullptr));
  PetscCall(VecPointwiseMult(solver->global_work_, solver->mass_, solver->free_mask_));
  PetscCall(VecScale(solver->global_work_, shift_a));
  PetscCall(MatDiagonalSet(jacobian, solver->global_work_, ADD_VALUES));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::ImplicitPostStep(TS ts) {
  void* context;
  PetscReal time;
  Vec u, v;
  PetscFunctionBeginUser;
  PetscCall(TSGetApplicationContext(ts, &context));
  PetscCall(TSGetTime(ts, &time));
  ShellSolver* solver = static_cast<ShellSolver*>(context);
  PetscCall(TS2GetSolution(ts, &u, &v));
  // Re-evaluate at the converged state (the Jacobian's differencing moved the trial state), then
  // copy (u, v) into the state vector and commit as the explicit scheme does.
  Vec residual;
  PetscCall(VecDuplicate(u, &residual));
  PetscCall(solver->ComputeForces(time, u, residual));
  PetscCall(VecDestroy(&residual));
  Vec part;
  PetscCall(VecGetSubVector(solver->state_, solver->position_is_, &part));
  PetscCall(VecCopy(u, part));
  PetscCall(VecRestoreSubVector(solver->state_, solver->position_is_, &part));
  PetscCall(VecGetSubVector(solver->state_, solver->momentum_is_, &part));
  PetscCall(VecCopy(v, part));
  PetscCall(VecRestoreSubVector(solver->state_, solver->momentum_is_, &part));
  PetscCall(VecCopy(v, solver->velocity_previous_));
  PetscCall(solver->CommitStep(time));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::RunImplicit(double end_time) {
  TS ts;
  Mat jacobian;
  Vec residual;
  PetscFunctionBeginUser;
  if (monitor_times_.empty()) {
    PetscCall(RecordMonitor(0.0));
    PetscScalar initial;
    PetscCall(VecPointwiseMult(global_work_, mass_, velocity_previous_));
    PetscCall(VecDot(global_work_, velocity_previous_, &initial));
    energies_.initial_kinetic = energies_.kinetic = 0.5 * initial;
  }
  PetscCall(PrepareStaticOperators());
  PetscCall(DMCreateMatrix(dm_, &jacobian));
  PetscCall(CreateStiffnessColoring(jacobian));
  PetscCall(DMCreateGlobalVector(dm_, &implicit_u_));
  PetscCall(VecDuplicate(implicit_u_, &implicit_v_));
  PetscCall(VecDuplicate(implicit_u_, &residual));
  Vec part;
  PetscCall(VecGetSubVector(state_, position_is_, &part));
  PetscCall(VecCopy(part, implicit_u_));
  PetscCall(VecRestoreSubVector(state_, position_is_, &part));
  PetscCall(VecCopy(velocity_previous_, implicit_v_));
  PetscCall(TSCreate(comm_, &ts));
  PetscCall(TSSetOptionsPrefix(ts, "fem_"));
  PetscCall(TSSetType(ts, TSALPHA2));
  PetscCall(TSSetI2Function(ts, residual, ImplicitResidual, this));
  PetscCall(TSSetI2Jacobian(ts, jacobian, jacobian, ImplicitJacobian, this));
  PetscCall(TSSetApplicationContext(ts, this));
  PetscCall(TSSetPostStep(ts, ImplicitPostStep));
  PetscCall(TSSetTime(ts, monitor_times_.back()));
  PetscCall(TSSetTimeStep(ts, dt_));
  PetscCall(TSSetMaxTime(ts, end_time));
  PetscCall(TSSetMaxSteps(ts, PETSC_MAX_INT));
  PetscCall(TSSetExactFinalTime(ts, TS_EXACTFINALTIME_MATCHSTEP));
  {
    SNES snes;
    KSP ksp;
    PC pc;
    PetscCall(TSGetSNES(ts, &snes));
    PetscCall(SNESGetKSP(snes, &ksp));
    PetscCall(KSPSetType(ksp, KSPPREONLY));
    PetscCall(KSPGetPC(ksp, &pc));
    PetscCall(PCSetType(pc, PCLU));
  }
  PetscCall(TSSetFromOptions(ts));
  PetscCall(TS2SetSolution(ts, implicit_u_, implicit_v_));
  last_step_dt_ = dt_;
  PetscCall(TSSolve(ts, implicit_u_));
  PetscCall(TSDestroy(&ts));
  PetscCall(MatFDColoringDestroy(&stiffness_coloring_));
  PetscCall(MatDestroy(&jacobian));
  PetscCall(VecDestroy(&residual));
  PetscCall(VecDestroy(&implicit_u_));
  PetscCall(VecDestroy(&implicit_v_));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::SetInitialVelocity(
    const std::function<void(const double*, double*)>& velocity_field) {
  PetscFunctionBeginUser;
  PetscCall(VecZeroEntries(local_force_));
  PetscScalar* local;
  PetscCall(VecGetArray(local_force_, &local));
  for (PetscInt node = 0; node < n_local_nodes_; ++node)
    velocity_field(&reference_[3 * node], &local[6 * node]);
  PetscCall(VecRestoreArray(local_force_, &local));
  Vec velocity;
  PetscCall(VecGetSubVector(state_, momentum_is_, &velocity));
  PetscCall(DMLocalToGlobal(dm_, local_force_, INSERT_VALUES, velocity));
  PetscCall(VecPointwiseMult(velocity, velocity, free_mask_));
  PetscCall(VecAXPY(velocity, 1.0, prescribed_velocity_));
  PetscCall(VecCopy(velocity, velocity_previous_));
  PetscCall(VecRestoreSubVector(state_, momentum_is_, &velocity));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::SetExternalLoad(
    const std::function<void(const double*, double*)>& load) {
  PetscFunctionBeginUser;
  PetscCall(VecZeroEntries(local_force_));
  PetscScalar* local;
  PetscCall(VecGetArray(local_force_, &local));
  for (PetscInt node = 0; node < n_local_nodes_; ++node)
    load(&reference_[3 * node], &local[6 * node]);
  PetscCall(VecRestoreArray(local_force_, &local));
  PetscCall(DMLocalToGlobal(dm_, local_force_, INSERT_VALUES, external_force_));
  PetscFunctionReturn(0);
}

const double* ShellSolver::CornerShares(PetscInt cell) const {
  static const double kQuad[4] = {0.25, 0.25, 0.25, 0.25};
  static const double kTriangle[4] = {1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0};
  return cell_is_triangle_[cell] ? kTriangle : kQuad;
}

void ShellSolver::CellGeometry(PetscInt cell, const double coordinates[4][3], double* area,
                               double* characteristic_length, double normal[3]) const {
  if (cell_is_triangle_[cell])
    ShellTriangleGeometry(coordinates, area, characteristic_length, normal);
  else
    ShellElementGeometry(coordinates, area, characteristic_length, normal);
}

double ShellSolver::NextStep(double time) const {
  // With land_exactly, the steps of the last 20 are made equal so that they end on the end time
  // (TSBASICSYMPLECTIC does not land itself): one step change of at most 5% instead of a short
  // last step, which keeps the leapfrog energy measure accurate. Otherwise the run stops at the
  // first step at or past the end time.
  const double remaining = run_end_time_ - time;
  if (!land_exactly_ || remaining > 20.0 * dt_) return dt_;
  if (remaining <= 0.0) return 0.0;
  return remaining / std::ceil(remaining / dt_ * (1.0 - 1e-12));
}

PetscErrorCode ShellSolver::Run(double end_time, PetscInt max_steps, bool land_exactly) {
  PetscFunctionBeginUser;
  if (monitor_times_.empty()) {
    PetscCall(RecordMonitor(0.0));
    PetscScalar initial;
    PetscCall(VecPointwiseMult(global_work_, mass_, velocity_previous_));
    PetscCall(VecDot(global_work_, velocity_previous_, &initial));
    energies_.initial_kinetic = energies_.kinetic = 0.5 * initial;
  }
  PetscCall(TSSetMaxTime(ts_, end_time));
  run_end_time_ = end_time;
  land_exactly_ = land_exactly;
  const double time = monitor_times_.back();
  PetscCall(TSSetTimeStep(ts_, std::max(NextStep(time), 1e-9 * dt_)));
  PetscInt step_number;
  PetscCall(TSGetStepNumber(ts_, &step_number));
  PetscCall(TSSetMaxSteps(ts_, max_steps >= 0 ? step_number + max_steps : PETSC_MAX_INT));
  PetscCall(TSSolve(ts_, state_));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::Advance(double dt, PetscInt max_substeps) {
  PetscFunctionBeginUser;
  const double start = time(), end = start + dt;
  const PetscInt substeps = static_cast<PetscInt>(std::ceil(dt / dt_ * (1.0 - 1e-12)));
  PetscCheck(substeps <= max_substeps, comm_, PETSC_ERR_USER_INPUT,
             "coupled step dt = %g s needs %d shell steps of the stable %g s, more than "
             "-cpl_subcycle = %d",
             dt, (int)substeps, dt_, (int)max_substeps);
  // (up to max_substeps steps: the stable step may shrink during the step)
  PetscCall(Run(end, max_substeps, true));
  PetscCheck(std::fabs(time() - end) <= 1e-9 * dt, comm_, PETSC_ERR_NOT_CONVERGED,
             "shell solver: the stable step fell to %g s during the coupled step of %g s at t = "
             "%g s, more than -cpl_subcycle = %d steps (raise -cpl_subcycle)",
             dt_, dt, start, (int)max_substeps);
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::Momentum(std::array<double, 3>* momentum) const {
  PetscFunctionBeginUser;
  Vec velocity;
  const PetscScalar *v, *m;
  PetscInt n;
  double local[3] = {0.0, 0.0, 0.0};
  PetscCall(VecGetSubVector(state_, momentum_is_, &velocity));
  PetscCall(VecGetLocalSize(velocity, &n));
  PetscCall(VecGetArrayRead(velocity, &v));
  PetscCall(VecGetArrayRead(mass_, &m));
  for (PetscInt i = 0; i < n; ++i)
    if (i % 6 < 3) local[i % 6] += m[i] * v[i];
  PetscCall(VecRestoreArrayRead(mass_, &m));
  PetscCall(VecRestoreArrayRead(velocity, &v));
  PetscCall(VecRestoreSubVector(state_, momentum_is_, &velocity));
  PetscCall(MPIU_Allreduce(local, momentum->data(), 3, MPI_DOUBLE, MPI_SUM, comm_));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::CellCorners(std::vector<PetscInt>* vertices,
                                        std::vector<double>* reference,
                                        std::vector<double>* thickness) const {
  PetscSection global_section;
  PetscInt cell_start, cell_end;
  PetscFunctionBeginUser;
  PetscCall(DMGetGlobalSection(dm_, &global_section));
  PetscCall(DMPlexGetHeightStratum(dm_, 0, &cell_start, &cell_end));
  vertices->assign(4 * n_cells_, -1);
  reference->assign(12 * n_cells_, 0.0);
  thickness->assign(n_cells_, 0.0);
  for (PetscInt cell = cell_start; cell < cell_end; ++cell) {
    const PetscInt* cone;
    PetscInt cone_size;
    PetscCall(DMPlexGetConeSize(dm_, cell, &cone_size));
    PetscCall(DMPlexGetCone(dm_, cell, &cone));
    const PetscInt c = cell - cell_start;
    for (int i = 0; i < 4; ++i) {
      PetscInt offset;
      PetscCall(PetscSectionGetOffset(global_section, cone[std::min<PetscInt>(i, cone_size - 1)],
                                      &offset));
      (*vertices)[4 * c + i] = (offset >= 0 ? offset : -(offset + 1)) / 6;
      for (int d = 0; d < 3; ++d)
        (*reference)[12 * c + 3 * i + d] = reference_[3 * cell_nodes_[4 * c + i] + d];
    }
    (*thickness)[c] = settings_.parts[cell_part_[c]].thickness;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::OwnedVertexRange(PetscInt* first, PetscInt* count) const {
  PetscInt start, end;
  PetscFunctionBeginUser;
  PetscCall(VecGetOwnershipRange(mass_, &start, &end));
  *first = start / 6;
  *count = (end - start) / 6;
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::OwnedVertexState(std::vector<double>* displacement,
                                             std::vector<double>* velocity) const {
  PetscFunctionBeginUser;
  IS parts[2] = {position_is_, momentum_is_};
  std::vector<double>* copies[2] = {displacement, velocity};
  for (int k = 0; k < 2; ++k) {
    Vec part;
    const PetscScalar* array;
    PetscInt n;
    PetscCall(VecGetSubVector(state_, parts[k], &part));
    PetscCall(VecGetLocalSize(part, &n));
    PetscCall(VecGetArrayRead(part, &array));
    copies[k]->assign(array, array + n);
    PetscCall(VecRestoreArrayRead(part, &array));
    PetscCall(VecRestoreSubVector(state_, parts[k], &part));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::SetOwnedExternalForce(const std::vector<double>& force) {
  PetscInt n;
  PetscScalar* array;
  PetscFunctionBeginUser;
  PetscCall(VecGetLocalSize(external_force_, &n));
  PetscCheck(static_cast<PetscInt>(force.size()) == n, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ,
             "SetOwnedExternalForce: %zu values for %d owned dofs", force.size(), (int)n);
  PetscCall(VecGetArray(external_force_, &array));
  std::copy(force.begin(), force.end(), array);
  PetscCall(VecRestoreArray(external_force_, &array));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::MaxPlasticStrain(double* value) const {
  PetscFunctionBeginUser;
  double local = 0.0;
  for (const materials::SolidPointState& point : points_)
    local = std::max(local, point.plastic_strain);
  PetscCall(MPIU_Allreduce(&local, value, 1, MPI_DOUBLE, MPI_MAX, comm_));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::CellFields(std::vector<double>* corners,
                                       std::vector<double>* velocities,
                                       std::vector<double>* plastic_strain,
                                       std::vector<double>* damage, std::vector<double>* eroded,
                                       std::vector<double>* resultants) const {
  PetscFunctionBeginUser;
  Vec local_u, local_v, part;
  PetscCall(DMGetLocalVector(dm_, &local_u));
  PetscCall(DMGetLocalVector(dm_, &local_v));
  PetscCall(VecGetSubVector(state_, position_is_, &part));
  PetscCall(VecCopy(part, global_work_));
  PetscCall(VecRestoreSubVector(state_, position_is_, &part));
  PetscCall(DMGlobalToLocal(dm_, global_work_, INSERT_VALUES, local_u));
  PetscCall(VecGetSubVector(state_, momentum_is_, &part));
  PetscCall(VecCopy(part, global_work_));
  PetscCall(VecRestoreSubVector(state_, momentum_is_, &part));
  PetscCall(DMGlobalToLocal(dm_, global_work_, INSERT_VALUES, local_v));
  const PetscScalar *u, *v;
  PetscCall(VecGetArrayRead(local_u, &u));
  PetscCall(VecGetArrayRead(local_v, &v));
  corners->resize(12 * n_cells_);
  velocities->resize(12 * n_cells_);
  plastic_strain->assign(n_cells_, 0.0);
  damage->assign(n_cells_, 0.0);
  eroded->assign(n_cells_, 0.0);
  resultants->assign(6 * n_cells_, 0.0);
  for (PetscInt cell = 0; cell < n_cells_; ++cell) (*eroded)[cell] = eroded_[cell] ? 1.0 : 0.0;
  const int n_points = static_cast<int>(settings_.n_thickness_points);
  for (PetscInt cell = 0; cell < n_cells_; ++cell) {
    for (int i = 0; i < 4; ++i) {
      const PetscInt node = cell_nodes_[4 * cell + i];
      for (int d = 0; d < 3; ++d) {
        (*corners)[12 * cell + 3 * i + d] = reference_[3 * node + d] + u[6 * node + d];
        (*velocities)[12 * cell + 3 * i + d] = v[6 * node + d];
      }
    }
    for (int k = 0; k < n_points; ++k) {
      const materials::SolidPointState& point = points_[static_cast<size_t>(cell) * n_points + k];
      (*plastic_strain)[cell] = std::max((*plastic_strain)[cell], point.plastic_strain);
      (*damage)[cell] = std::max((*damage)[cell], point.damage);
      if (eroded_[cell]) continue;
      // Through-thickness Gauss rule: z_k = t/2 xi_k, weight t/2 w_k (as in the element).
      const double thickness = settings_.parts[cell_part_[cell]].thickness;
      const double z = 0.5 * thickness * thickness_abscissae_[k];
      const double weight = 0.5 * thickness * thickness_weights_[k];
      for (int c = 0; c < 3; ++c) {
        (*resultants)[6 * cell + c] += weight * point.stress[c];
        (*resultants)[6 * cell + 3 + c] += weight * z * point.stress[c];
      }
    }
  }
  PetscCall(VecRestoreArrayRead(local_v, &v));
  PetscCall(VecRestoreArrayRead(local_u, &u));
  PetscCall(DMRestoreLocalVector(dm_, &local_v));
  PetscCall(DMRestoreLocalVector(dm_, &local_u));
  PetscFunctionReturn(0);
}

PetscErrorCode ShellSolver::GetDisplacement(Vec* displacement) const {
  PetscFunctionBeginUser;
  PetscCall(DMCreateGlobalVector(dm_, displacement));
  Vec position;
  PetscCall(VecGetSubVector(state_, position_is_, &position));
  PetscCall(VecCopy(position, *displacement));
  PetscCall(VecRestoreSubVector(state_, position_is_, &position));
  PetscFunctionReturn(0);
}

}  // namespace undex::fem
