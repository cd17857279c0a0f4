// The SPH shell's particles from the structure's options; see sph_shell_model.hpp.
#include "app/sph_shell_model.hpp"

#include <petscdmplex.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "fem/gmsh_reader.hpp"
#include "fem/shell_mesh.hpp"

namespace undex {

namespace {

// Broadcasts a vector from rank 0 (its size first).
template <class T>
PetscErrorCode BroadcastVector(MPI_Comm comm, MPI_Datatype type, std::vector<T>* values) {
  PetscFunctionBeginUser;
  long size = static_cast<long>(values->size());
  PetscCallMPI(MPI_Bcast(&size, 1, MPI_LONG, 0, comm));
  values->resize(size);
  if (size > 0) PetscCallMPI(MPI_Bcast(values->data(), static_cast<int>(size), type, 0, comm));
  PetscFunctionReturn(0);
}

// The vertices of a serial shell DM as particles: positions, areas, normals, parts (the part of
// the largest adjacent area), and each boundary set's member flags.
PetscErrorCode ParticlesFromMesh(DM dm, const fem::ShellSettings& settings,
                                 sph_shell::ShellModel* model,
                                 std::vector<std::vector<char>>* members, std::string* error) {
  PetscInt cell_start, cell_end, vertex_start, vertex_end;
  PetscFunctionBeginUser;
  PetscCall(DMPlexGetHeightStratum(dm, 0, &cell_start, &cell_end));
  PetscCall(DMPlexGetDepthStratum(dm, 0, &vertex_start, &vertex_end));
  const PetscInt n_vertices = vertex_end - vertex_start;
  Vec coordinates;
  PetscSection coordinate_section;
  const PetscScalar* x;
  PetscCall(DMGetCoordinatesLocal(dm, &coordinates));
  PetscCall(DMGetCoordinateSection(dm, &coordinate_section));
  PetscCall(VecGetArrayRead(coordinates, &x));
  model->position.assign(3 * n_vertices, 0.0);
  model->cells.clear();
  model->cell_part.clear();
  for (PetscInt v = 0; v < n_vertices; ++v) {
    PetscInt offset, dof;
    PetscCall(PetscSectionGetOffset(coordinate_section, vertex_start + v, &offset));
    PetscCall(PetscSectionGetDof(coordinate_section, vertex_start + v, &dof));
    for (PetscInt d = 0; d < std::min<PetscInt>(dof, 3); ++d)
      model->position[3 * v + d] = PetscRealPart(x[offset + d]);
  }
  PetscCall(VecRestoreArrayRead(coordinates, &x));
  DMLabel part_label = nullptr;
  PetscCall(DMGetLabel(dm, "part", &part_label));
  const std::size_t n_parts = settings.parts.size();
  std::vector<double> normal_sum(3 * n_vertices, 0.0), area(n_vertices, 0.0);
  std::vector<double> cell_area_sum(n_vertices, 0.0), cell_count(n_vertices, 0.0);
  std::vector<double> part_area(n_vertices * n_parts, 0.0);
  for (PetscInt cell = cell_start; cell < cell_end; ++cell) {
    const PetscInt* cone;
    PetscInt size;
    PetscCall(DMPlexGetConeSize(dm, cell, &size));
    PetscCall(DMPlexGetCone(dm, cell, &cone));
    if (size != 3 && size != 4) {
      *error = "cell " + std::to_string(cell) + " has " + std::to_string(size) +
               " vertices: the SPH shell takes shell cells (triangles and quadrilaterals)";
      PetscFunctionReturn(0);
    }
    sph_shell::Vector3 corner[4];
    for (PetscInt k = 0; k < size; ++k)
      corner[k] = sph_shell::Vector3(&model->position[3 * (cone[k] - vertex_start)]);
    const sph_shell::Vector3 cross = size == 4
                                         ? (corner[2] - corner[0]).cross(corner[3] - corner[1])
                                         : (corner[1] - corner[0]).cross(corner[2] - corner[0]);
    const double cell_area = 0.5 * cross.norm();
    PetscInt part = 0;
    if (part_label) PetscCall(DMLabelGetValue(part_label, cell, &part));
    if (part < 0 || part >= static_cast<PetscInt>(n_parts)) part = 0;
    for (PetscInt k = 0; k < 4; ++k)
      model->cells.push_back(
          static_cast<long>(cone[std::min<PetscInt>(k, size - 1)] - vertex_start));
    model->cell_part.push_back(static_cast<int>(part));
    for (PetscInt k = 0; k < size; ++k) {
      const PetscInt v = cone[k] - vertex_start;
      area[v] += cell_area / size;
      cell_area_sum[v] += cell_area;
      cell_count[v] += 1.0;
      part_area[v * n_parts + part] += cell_area / size;
      for (int d = 0; d < 3; ++d) normal_sum[3 * v + d] += 0.5 * cross[d] / size;
    }
  }
  model->area = area;
  model->spacing.assign(n_vertices, 0.0);
  for (PetscInt v = 0; v < n_vertices; ++v)
    if (cell_count[v] > 0.0) model->spacing[v] = std::sqrt(cell_area_sum[v] / cell_count[v]);
  model->normal.assign(3 * n_vertices, 0.0);
  model->tangent.assign(3 * n_vertices, 0.0);
  model->part.assign(n_vertices, 0);
  for (PetscInt v = 0; v < n_vertices; ++v) {
    sph_shell::Vector3 normal(&normal_sum[3 * v]);
    if (!(normal.norm() > 0.0)) {
      *error = "vertex " + std::to_string(v) + " belongs to no cell of non-zero area";
      PetscFunctionReturn(0);
    }
    normal.normalize();
    // e1: the built-in plate's first axis, else the global axis least aligned with the normal,
    // projected on the tangent plane.
    sph_shell::Vector3 axis(settings.plate.axis_u);
    if (!settings.mesh_file.empty()) {
      int least = 0;
      for (int d = 1; d < 3; ++d)
        if (std::fabs(normal[d]) < std::fabs(normal[least])) least = d;
      axis = sph_shell::Vector3::Unit(least);
    }
    const sph_shell::Vector3 tangent = (axis - axis.dot(normal) * normal).normalized();
    for (int d = 0; d < 3; ++d) {
      model->normal[3 * v + d] = normal[d];
      model->tangent[3 * v + d] = tangent[d];
    }
    model->part[v] = static_cast<int>(
        std::max_element(&part_area[v * n_parts], &part_area[v * n_parts] + n_parts) -
        &part_area[v * n_parts]);
  }
  members->assign(settings.set_names.size(), std::vector<char>(n_vertices, 0));
  for (std::size_t s = 0; s < settings.set_names.size(); ++s) {
    DMLabel label = nullptr;
    PetscCall(DMGetLabel(dm, settings.set_names[s].c_str(), &label));
    if (!label) continue;
    for (PetscInt v = 0; v < n_vertices; ++v) {
      PetscInt value;
      PetscCall(DMLabelGetValue(label, vertex_start + v, &value));
      (*members)[s][v] = value == 1;
    }
  }
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode BuildSphShellModel(MPI_Comm comm, const fem::ShellSettings& settings,
                                  sph_shell::ShellModel* model) {
  PetscMPIInt rank;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  const bool plate = settings.mesh_file.empty();
  // The built-in plate: at least 3 particles (2 cells) across each side, thinner than it is wide.
  PetscCheck(!plate || (settings.plate.cells[0] >= 2 && settings.plate.cells[1] >= 2), comm,
             PETSC_ERR_USER_INPUT,
             "-shell_plate_cells = %d,%d is not allowed with -cpl_structure sph: at least 2 cells "
             "(3 particles) across each side",
             (int)settings.plate.cells[0], (int)settings.plate.cells[1]);
  model->parts.clear();
  for (const fem::ShellPart& part : settings.parts)
    model->parts.push_back({part.name, part.thickness, part.material});
  std::vector<std::vector<char>> members;
  std::string error;
  if (rank == 0) {
    DM dm = nullptr;
    if (plate) {
      PetscCall(fem::CreatePlateMesh(PETSC_COMM_SELF, settings.plate, &dm));
    } else {
      std::vector<std::string> part_names;
      for (const fem::ShellPart& part : settings.parts) part_names.push_back(part.name);
      PetscCall(fem::CreateGmshMesh(PETSC_COMM_SELF, settings.mesh_file, part_names,
                                    settings.set_names, &dm));
    }
    PetscCall(ParticlesFromMesh(dm, settings, model, &members, &error));
    PetscCall(DMDestroy(&dm));
  }
  {
    long length = static_cast<long>(error.size());
    PetscCallMPI(MPI_Bcast(&length, 1, MPI_LONG, 0, comm));
    error.resize(length);
    if (length > 0)
      PetscCallMPI(MPI_Bcast(error.data(), static_cast<int>(length), MPI_CHAR, 0, comm));
  }
  PetscCheck(error.empty(), comm, PETSC_ERR_FILE_UNEXPECTED, "-shell_mesh %s: %s",
             settings.mesh_file.c_str(), error.c_str());
  PetscCall(BroadcastVector(comm, MPI_DOUBLE, &model->position));
  PetscCall(BroadcastVector(comm, MPI_DOUBLE, &model->normal));
  PetscCall(BroadcastVector(comm, MPI_DOUBLE, &model->tangent));
  PetscCall(BroadcastVector(comm, MPI_DOUBLE, &model->area));
  PetscCall(BroadcastVector(comm, MPI_DOUBLE, &model->spacing));
  PetscCall(BroadcastVector(comm, MPI_INT, &model->part));
  PetscCall(BroadcastVector(comm, MPI_LONG, &model->cells));
  PetscCall(BroadcastVector(comm, MPI_INT, &model->cell_part));
  members.resize(settings.set_names.size());
  for (std::vector<char>& member : members) PetscCall(BroadcastVector(comm, MPI_CHAR, &member));
  const long n = model->n_particles();

  // A part thicker than its smaller in-plane extent (the second largest side of its box).
  for (std::size_t p = 0; p < settings.parts.size(); ++p) {
    double low[3] = {INFINITY, INFINITY, INFINITY}, high[3] = {-INFINITY, -INFINITY, -INFINITY};
    for (long i = 0; i < n; ++i)
      if (model->part[i] == static_cast<int>(p))
        for (int d = 0; d < 3; ++d) {
          low[d] = std::min(low[d], model->position[3 * i + d]);
          high[d] = std::max(high[d], model->position[3 * i + d]);
        }
    double extent[3];
    for (int d = 0; d < 3; ++d) extent[d] = std::max(0.0, high[d] - low[d]);
    std::sort(extent, extent + 3);
    PetscCheck(!(extent[1] > 0.0) || settings.parts[p].thickness <= extent[1], comm,
               PETSC_ERR_USER_INPUT,
               "-shell_part_%s_thickness = %g is not allowed with -cpl_structure sph: thicker than "
               "the part is wide (%g m)",
               settings.parts[p].name.c_str(), settings.parts[p].thickness, extent[1]);
  }

  // Boundary conditions and loads of the sets.
  model->fixed.assign(n, 0);
  model->prescribed.assign(n, 0);
  model->prescribed_velocity.assign(3 * n, 0.0);
  model->point_force.assign(3 * n, 0.0);
  model->velocity.assign(3 * n, 0.0);
  auto set_index = [&](const std::string& name) {
    return static_cast<std::size_t>(
        std::find(settings.set_names.begin(), settings.set_names.end(), name) -
        settings.set_names.begin());
  };
  for (const auto& [name, flags] : settings.fixed_dofs) {
    const std::size_t s = set_index(name);
    if (s >= members.size()) continue;
    for (long i = 0; i < n; ++i)
      if (members[s][i])
        for (int d = 0; d < 6; ++d)
          if (flags[d]) model->fixed[i] |= static_cast<unsigned char>(1u << d);
  }
  for (const auto& [name, velocity] : settings.prescribed_velocities) {
    const std::size_t s = set_index(name);
    if (s >= members.size()) continue;
    for (long i = 0; i < n; ++i)
      if (members[s][i]) {
        model->prescribed[i] = 1;
        for (int d = 0; d < 3; ++d) model->prescribed_velocity[3 * i + d] = velocity[d];
      }
  }
  for (const auto& [name, force] : settings.point_loads) {
    const std::size_t s = set_index(name);
    if (s >= members.size()) continue;
    for (long i = 0; i < n; ++i)
      if (members[s][i])
        for (int d = 0; d < 3; ++d) model->point_force[3 * i + d] += force[d];
  }
  for (long i = 0; i < n; ++i)
    for (int d = 0; d < 3; ++d) model->velocity[3 * i + d] = settings.initial_velocity[d];
  for (int d = 0; d < 3; ++d) {
    model->area_load[d] = settings.area_load[d];
    model->monitor_point[d] = settings.monitor_point[d];
  }
  model->damping = settings.damping;
  PetscCheck(settings.pressure_impedance == 0.0, comm, PETSC_ERR_USER_INPUT,
             "-shell_pressure_impedance = %g is not allowed with -cpl_structure sph: the SPH "
             "shell has no radiation term yet (use the FEM shell or 0)",
             settings.pressure_impedance);
  const fem::ShellSettings copy = settings;
  if (settings.pressure_profile == fem::PressureProfile::kCharge) {
    // The charge's load law at each particle's distance from the charge (its own history).
    model->pressure = [copy](const double* X, double time) {
      double distance_squared = 0.0;
      for (int d = 0; d < 3; ++d)
        distance_squared += (X[d] - copy.charge.centre[d]) * (X[d] - copy.charge.centre[d]);
      return fem::ChargePressure(copy.charge, std::sqrt(distance_squared), time);
    };
  } else if (settings.pressure != 0.0) {
    model->pressure = [copy](const double* X, double time) {
      return fem::PressureAt(copy, time) * fem::PressureProfileFactor(copy, X);
    };
  } else {
    model->pressure = nullptr;
  }
  PetscFunctionReturn(0);
}

PetscErrorCode ReadSphShellNumerics(MPI_Comm comm, const fem::ShellSettings& settings,
                                    sph_shell::ShellNumerics* numerics) {
  PetscFunctionBeginUser;
  numerics->n_thickness_points = static_cast<int>(settings.n_thickness_points);
  numerics->shear_correction = settings.shear_correction;
  PetscOptionsBegin(comm, "sph_shell_", "SPH shell solver", nullptr);
  PetscCall(PetscOptionsReal("-h_factor", "Smoothing length over the particle spacing (support 2h)",
                             nullptr, numerics->smoothing_factor, &numerics->smoothing_factor,
                             nullptr));
  PetscCall(PetscOptionsReal("-mode_control",
                             "In-plane zero-energy-mode control, a fraction of the membrane "
                             "stiffness",
                             nullptr, numerics->mode_control, &numerics->mode_control, nullptr));
  PetscCall(PetscOptionsReal("-bending_mode_control",
                             "Out-of-plane and director zero-energy-mode control, a fraction of "
                             "the bending stiffness",
                             nullptr, numerics->bending_mode_control,
                             &numerics->bending_mode_control, nullptr));
  PetscCall(PetscOptionsReal("-shear_alpha",
                             "Transverse shear stabilisation alpha in t^2 / (t^2 + alpha A)",
                             nullptr, numerics->shear_alpha, &numerics->shear_alpha, nullptr));
  PetscCall(PetscOptionsReal("-dt_safety",
                             "Fraction of the stable step min (nearest-neighbour distance / c)",
                             nullptr, numerics->dt_safety, &numerics->dt_safety, nullptr));
  PetscCall(PetscOptionsReal("-dt", "Fixed time step [s] (0: the stable step)", nullptr,
                             numerics->fixed_dt, &numerics->fixed_dt, nullptr));
  PetscCall(PetscOptionsReal("-failure_fraction",
                             "A particle fails (its bonds break) when the damage is 1 at this "
                             "fraction of its stress points (0: never)",
                             nullptr, numerics->failure_fraction, &numerics->failure_fraction,
                             nullptr));
  static const char* const kGradientNames[] = {"corrected", "quadratic"};
  PetscInt gradient = numerics->quadratic_gradients ? 1 : 0;
  PetscCall(PetscOptionsEList("-gradient",
                              "Gradient vectors: corrected (exact for linear fields) or quadratic "
                              "(the quadratic fit's, exact for quadratic fields at edges too)",
                              nullptr, kGradientNames, 2, kGradientNames[gradient], &gradient,
                              nullptr));
  numerics->quadratic_gradients = gradient == 1;
  PetscOptionsEnd();
  PetscCheck(numerics->failure_fraction >= 0.0 && numerics->failure_fraction <= 1.0, comm,
             PETSC_ERR_USER_INPUT,
             "-sph_shell_failure_fraction = %g is not allowed: must be in [0, 1]",
             numerics->failure_fraction);
  PetscCheck(numerics->smoothing_factor >= 1.0 && numerics->smoothing_factor <= 3.0, comm,
             PETSC_ERR_USER_INPUT, "-sph_shell_h_factor = %g is not allowed: must be in [1, 3]",
             numerics->smoothing_factor);
  PetscCheck(
      numerics->mode_control >= 0.0 && numerics->mode_control <= 10.0, comm, PETSC_ERR_USER_INPUT,
      "-sph_shell_mode_control = %g is not allowed: must be in [0, 10]", numerics->mode_control);
  PetscCheck(numerics->bending_mode_control >= 0.0 && numerics->bending_mode_control <= 10.0, comm,
             PETSC_ERR_USER_INPUT,
             "-sph_shell_bending_mode_control = %g is not allowed: must be in [0, 10]",
             numerics->bending_mode_control);
  PetscCheck(
      numerics->shear_alpha >= 0.0 && numerics->shear_alpha <= 100.0, comm, PETSC_ERR_USER_INPUT,
      "-sph_shell_shear_alpha = %g is not allowed: must be in [0, 100]", numerics->shear_alpha);
  PetscCheck(numerics->dt_safety > 0.0 && numerics->dt_safety <= 1.0, comm, PETSC_ERR_USER_INPUT,
             "-sph_shell_dt_safety = %g is not allowed: must be in (0, 1]", numerics->dt_safety);
  PetscCheck(numerics->fixed_dt >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-sph_shell_dt = %g is not allowed: must be >= 0", numerics->fixed_dt);
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellFailedParticles(const sph_shell::SphShellSolver& solver,
                                       const sph_shell::ShellModel& model, std::vector<int>* failed,
                                       long* count, double* area) {
  PetscFunctionBeginUser;
  const long n = model.n_particles();
  std::vector<int> flags(n, 0);
  const std::vector<char> owned_failed = solver.OwnedFailed();
  for (std::size_t i = 0; i < owned_failed.size(); ++i)
    flags[solver.owned_global()[i]] = owned_failed[i];
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, flags.data(), static_cast<int>(n), MPI_INT, MPI_MAX,
                             solver.comm()));
  *count = 0;
  *area = 0.0;
  for (long i = 0; i < n; ++i)
    if (flags[i]) {
      *area += model.area[i];
      ++*count;
    }
  if (failed) failed->swap(flags);
  PetscFunctionReturn(0);
}

}  // namespace undex
