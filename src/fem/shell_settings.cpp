// The shell options: the structure (-shell_*, read by either shell solver) and the FEM solver's
// own numerics (-fem_*) (its parts' materials come from the material library,
// materials/material_library.hpp).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <sstream>

#include "fem/gmsh_reader.hpp"
#include "fem/shell_solver.hpp"
#include "materials/material_library.hpp"
#include "materials/solid_material.hpp"

namespace undex::fem {

namespace {

const char* const kHourglassNames[] = {"viscous", "stiffness"};
const char* const kPressureNames[] = {"constant", "ramp", "exponential"};
const char* const kAnalysisNames[] = {"explicit", "implicit", "static"};
const char* const kProfileNames[] = {"uniform", "gaussian"};
const char* const kDofNames[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
const char* const kPlateElementNames[] = {"quad", "triangle"};

// Parses "clamped", "simply_supported", "symmetry" (built-in edges only) or a dof list.
PetscErrorCode ParseBoundaryCondition(MPI_Comm comm, const std::string& set_name,
                                      const std::string& text, std::array<bool, 6>* fixed) {
  PetscFunctionBeginUser;
  fixed->fill(false);
  if (text == "clamped") {
    fixed->fill(true);
  } else if (text == "simply_supported") {
    (*fixed)[0] = (*fixed)[1] = (*fixed)[2] = true;
  } else if (text == "symmetry") {
    const bool x_edge = set_name == "edge_xmin" || set_name == "edge_xmax";
    const bool y_edge = set_name == "edge_ymin" || set_name == "edge_ymax";
    PetscCheck(x_edge || y_edge, comm, PETSC_ERR_USER_INPUT,
               "-shell_bc_%s symmetry: the plane is only known for the built-in plate's edges; "
               "give the dofs instead (e.g. ux,ry,rz)",
               set_name.c_str());
    // Mirror plane normal to the plate's local x (or y): no normal displacement, no rotation
    // about the in-plane tangent of the edge... i.e. ux, ry, rz (or uy, rx, rz) fixed.
    (*fixed)[x_edge ? 0 : 1] = true;
    (*fixed)[x_edge ? 4 : 3] = true;
    (*fixed)[5] = true;
  } else {
    std::stringstream stream(text);
    std::string item;
    while (std::getline(stream, item, ',')) {
      bool known = false;
      for (int d = 0; d < 6; ++d) {
        if (item == kDofNames[d]) {
          (*fixed)[d] = true;
          known = true;
        }
      }
      PetscCheck(known, comm, PETSC_ERR_USER_INPUT,
                 "-shell_bc_%s = %s is not allowed: must be clamped, simply_supported, symmetry or "
                 "a list of ux,uy,uz,rx,ry,rz",
                 set_name.c_str(), text.c_str());
    }
  }
  PetscFunctionReturn(0);
}

// "a, b, c" of a list of names.
std::string JoinNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? std::string("none") : text;
}

// An option -shell_bc_<set>[_velocity] or -shell_part_<part>_thickness|_material whose name is not
// a boundary set or part of the mesh gets a line naming it and the known ones (instead of the
// generic unused-option error). Collective (every rank sees the same options).
PetscErrorCode CheckSetAndPartNames(MPI_Comm comm, const ShellSettings& settings) {
  char* all_options = nullptr;
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsGetAll(nullptr, &all_options));
  std::stringstream stream(all_options ? all_options : "");
  PetscCall(PetscFree(all_options));
  std::vector<std::string> part_names;
  for (const ShellPart& part : settings.parts) part_names.push_back(part.name);
  auto ends_with = [](const std::string& text, const std::string& suffix) {
    return text.size() > suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  auto known = [](const std::vector<std::string>& names, const std::string& name) {
    return std::find(names.begin(), names.end(), name) != names.end();
  };
  std::string token;
  while (stream >> token) {
    if (token.rfind("-shell_point_load_", 0) == 0) {
      const std::string set_name = token.substr(18);
      PetscCheck(known(settings.set_names, set_name), comm, PETSC_ERR_USER_INPUT,
                 "%s: no boundary set named %s (the mesh has %s)", token.c_str(), set_name.c_str(),
                 JoinNames(settings.set_names).c_str());
    } else if (token.rfind("-shell_bc_", 0) == 0) {
      std::string set_name = token.substr(10);
      // -shell_bc_<set>_velocity, unless <set>_velocity is itself a set.
      if (ends_with(set_name, "_velocity") && !known(settings.set_names, set_name))
        set_name.resize(set_name.size() - 9);
      PetscCheck(known(settings.set_names, set_name), comm, PETSC_ERR_USER_INPUT,
                 "%s: no boundary set named %s (the mesh has %s)", token.c_str(), set_name.c_str(),
                 JoinNames(settings.set_names).c_str());
    } else if (token.rfind("-shell_part_", 0) == 0) {
      std::string part_name = token.substr(12);
      for (const char* suffix : {"_thickness", "_material"})
        if (ends_with(part_name, suffix)) part_name.resize(part_name.size() - std::strlen(suffix));
      PetscCheck(known(part_names, part_name), comm, PETSC_ERR_USER_INPUT,
                 "%s: no part named %s (the mesh has %s)", token.c_str(), part_name.c_str(),
                 JoinNames(part_names).c_str());
    }
  }
  PetscFunctionReturn(0);
}

ShellPart MakePart(const std::string& name) {
  ShellPart part;
  part.name = name;
  return part;
}

}  // namespace

// A list option given with another number of values than it takes (PETSc reads what is there).
static PetscErrorCode CheckListLength(MPI_Comm comm, const char* option, PetscBool set,
                                      PetscInt given, PetscInt expected, const char* form) {
  PetscFunctionBeginUser;
  PetscCheck(!set || given == expected, comm, PETSC_ERR_USER_INPUT,
             "%s: give %d values (%s), not %d", option, (int)expected, form, (int)given);
  PetscFunctionReturn(0);
}

PetscErrorCode ReadShellStructure(MPI_Comm comm, ShellSettings* settings,
                                  materials::MaterialLibrary* library) {
  char buffer[PETSC_MAX_PATH_LEN];
  PetscBool found;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "shell_", "Shell structure (either shell solver)", nullptr);
  PetscCall(PetscOptionsString("-mesh", "Gmsh .msh file of the shell (default: built-in plate)",
                               nullptr, "", buffer, sizeof(buffer), &found));
  if (found) settings->mesh_file = buffer;
  if (!settings->mesh_file.empty()) {
    FILE* mesh = std::fopen(settings->mesh_file.c_str(), "r");
    PetscCheck(mesh, comm, PETSC_ERR_FILE_OPEN, "-shell_mesh %s: cannot open the file",
               settings->mesh_file.c_str());
    std::fclose(mesh);
  }
  settings->parts.clear();
  if (settings->mesh_file.empty()) {
    settings->parts.push_back(MakePart("plate"));
    settings->set_names = PlateEdgeSetNames();
  } else {
    std::vector<std::string> part_names;
    PetscCall(ScanGmshGroups(comm, settings->mesh_file, &part_names, &settings->set_names));
    for (const std::string& name : part_names) settings->parts.push_back(MakePart(name));
  }
  PetscInt n = 2;
  PetscBool list_set = PETSC_FALSE;
  PetscCall(PetscOptionsRealArray("-plate_size", "Built-in plate side lengths a,b [m]", nullptr,
                                  settings->plate.size, &n, &list_set));
  PetscCall(CheckListLength(comm, "-shell_plate_size", list_set, n, 2, "a,b"));
  n = 2;
  PetscCall(PetscOptionsIntArray("-plate_cells", "Built-in plate cells nx,ny", nullptr,
                                 settings->plate.cells, &n, &list_set));
  PetscCall(CheckListLength(comm, "-shell_plate_cells", list_set, n, 2, "nx,ny"));
  PetscInt plate_elements = settings->plate.triangles ? 1 : 0;
  PetscCall(PetscOptionsEList(
      "-plate_elements", "Built-in plate elements (triangle: each quad split in two)", nullptr,
      kPlateElementNames, 2, kPlateElementNames[plate_elements], &plate_elements, nullptr));
  settings->plate.triangles = plate_elements == 1;
  n = 3;
  PetscCall(PetscOptionsRealArray("-plate_origin", "Built-in plate corner x,y,z [m]", nullptr,
                                  settings->plate.origin, &n, &list_set));
  PetscCall(CheckListLength(comm, "-shell_plate_origin", list_set, n, 3, "x,y,z"));
  n = 3;
  PetscCall(PetscOptionsRealArray("-plate_axis_u", "Built-in plate first side direction", nullptr,
                                  settings->plate.axis_u, &n, &list_set));
  PetscCall(CheckListLength(comm, "-shell_plate_axis_u", list_set, n, 3, "x,y,z"));
  n = 3;
  PetscCall(PetscOptionsRealArray("-plate_axis_v", "Built-in plate second side direction", nullptr,
                                  settings->plate.axis_v, &n, &list_set));
  PetscCall(CheckListLength(comm, "-shell_plate_axis_v", list_set, n, 3, "x,y,z"));
  for (ShellPart& part : settings->parts) {
    const std::string thickness_option = "-part_" + part.name + "_thickness";
    const std::string material_option = "-part_" + part.name + "_material";
    PetscCall(PetscOptionsReal(thickness_option.c_str(), "Thickness of the part [m]", nullptr,
                               part.thickness, &part.thickness, nullptr));
    PetscCall(PetscOptionsString(material_option.c_str(), "Material of the part", nullptr,
                                 part.material_name.c_str(), buffer, sizeof(buffer), &found));
    if (found) part.material_name = buffer;
  }
  PetscCall(PetscOptionsInt("-nip", "Stress points through the thickness", nullptr,
                            settings->n_thickness_points, &settings->n_thickness_points, nullptr));
  PetscCall(PetscOptionsReal("-shear_correction", "Transverse shear correction factor", nullptr,
                             settings->shear_correction, &settings->shear_correction, nullptr));
  PetscCall(PetscOptionsReal("-pressure", "Pressure along the element normal [Pa]", nullptr,
                             settings->pressure, &settings->pressure, nullptr));
  PetscInt history = static_cast<PetscInt>(settings->pressure_history);
  PetscCall(PetscOptionsEList("-pressure_history", "Time function of the pressure", nullptr,
                              kPressureNames, 3, kPressureNames[history], &history, nullptr));
  settings->pressure_history = static_cast<PressureHistory>(history);
  PetscCall(PetscOptionsReal("-pressure_time", "Ramp time, or decay time theta [s]", nullptr,
                             settings->pressure_time, &settings->pressure_time, nullptr));
  PetscInt profile = static_cast<PetscInt>(settings->pressure_profile);
  PetscCall(PetscOptionsEList("-pressure_profile",
                              "Spatial shape of the pressure: uniform, or gaussian "
                              "exp(-|x - centre|^2 / radius^2)",
                              nullptr, kProfileNames, 2, kProfileNames[profile], &profile,
                              nullptr));
  settings->pressure_profile = static_cast<PressureProfile>(profile);
  for (int d = 0; d < 3; ++d)
    settings->pressure_centre[d] = settings->plate.origin[d] +
                                   0.5 * settings->plate.size[0] * settings->plate.axis_u[d] +
                                   0.5 * settings->plate.size[1] * settings->plate.axis_v[d];
  n = 3;
  PetscCall(PetscOptionsRealArray("-pressure_centre",
                                  "Centre x,y,z of the gaussian pressure [m] (default: plate "
                                  "centre)",
                                  nullptr, settings->pressure_centre, &n, nullptr));
  PetscCall(PetscOptionsReal("-pressure_radius", "Radius r of the gaussian pressure [m]", nullptr,
                             settings->pressure_radius, &settings->pressure_radius, nullptr));
  n = 3;
  PetscCall(PetscOptionsRealArray("-area_load", "Load per unit area fx,fy,fz [Pa]", nullptr,
                                  settings->area_load, &n, nullptr));
  n = 3;
  PetscCall(PetscOptionsRealArray("-initial_velocity", "Initial velocity vx,vy,vz [m/s]", nullptr,
                                  settings->initial_velocity, &n, nullptr));
  PetscCall(PetscOptionsReal("-damping", "Mass-proportional damping [1/s]", nullptr,
                             settings->damping, &settings->damping, nullptr));
  // Default monitor point: the plate centre.
  for (int d = 0; d < 3; ++d)
    settings->monitor_point[d] = settings->plate.origin[d] +
                                 0.5 * settings->plate.size[0] * settings->plate.axis_u[d] +
                                 0.5 * settings->plate.size[1] * settings->plate.axis_v[d];
  n = 3;
  PetscCall(PetscOptionsRealArray("-monitor_point", "Point whose displacement is recorded", nullptr,
                                  settings->monitor_point, &n, nullptr));
  settings->fixed_dofs.clear();
  settings->prescribed_velocities.clear();
  settings->point_loads.clear();
  for (const std::string& set_name : settings->set_names) {
    const std::string option = "-bc_" + set_name;
    PetscCall(PetscOptionsString(option.c_str(),
                                 "Fixed dofs: clamped|simply_supported|symmetry|ux,uy,uz,rx,ry,rz",
                                 nullptr, "", buffer, sizeof(buffer), &found));
    if (found && buffer[0]) {
      std::array<bool, 6> fixed;
      PetscCall(ParseBoundaryCondition(comm, set_name, buffer, &fixed));
      settings->fixed_dofs.emplace_back(set_name, fixed);
    }
    const std::string velocity_option = "-bc_" + set_name + "_velocity";
    std::array<double, 3> velocity = {0.0, 0.0, 0.0};
    PetscInt n_components = 3;
    PetscCall(PetscOptionsRealArray(
        velocity_option.c_str(), "Prescribed velocity vx,vy,vz of the set [m/s] (fixes ux,uy,uz)",
        nullptr, velocity.data(), &n_components, &found));
    if (found) {
      PetscCheck(n_components == 3, comm, PETSC_ERR_USER_INPUT,
                 "-shell_bc_%s_velocity needs three components vx,vy,vz", set_name.c_str());
      settings->prescribed_velocities.emplace_back(set_name, velocity);
    }
    const std::string load_option = "-point_load_" + set_name;
    std::array<double, 3> force = {0.0, 0.0, 0.0};
    n_components = 3;
    PetscCall(PetscOptionsRealArray(load_option.c_str(),
                                    "Force fx,fy,fz [N] on every node of the set (a point load on "
                                    "a one-node set)",
                                    nullptr, force.data(), &n_components, &found));
    if (found) {
      PetscCheck(n_components == 3, comm, PETSC_ERR_USER_INPUT,
                 "-shell_point_load_%s needs three components fx,fy,fz", set_name.c_str());
      settings->point_loads.emplace_back(set_name, force);
    }
  }
  PetscOptionsEnd();
  PetscCall(CheckSetAndPartNames(comm, *settings));

  PetscCheck(settings->plate.size[0] > 0.0 && settings->plate.size[1] > 0.0, comm,
             PETSC_ERR_USER_INPUT, "-shell_plate_size = %g,%g is not allowed: must be > 0",
             settings->plate.size[0], settings->plate.size[1]);
  PetscCheck(settings->plate.cells[0] > 0 && settings->plate.cells[1] > 0, comm,
             PETSC_ERR_USER_INPUT, "-shell_plate_cells = %d,%d is not allowed: must be >= 1",
             (int)settings->plate.cells[0], (int)settings->plate.cells[1]);
  // (about 2.5 kB a cell with 5 points through the thickness: the limit is some 25 GB)
  constexpr double kMaxPlateCells = 1e7;
  PetscCheck(
      static_cast<double>(settings->plate.cells[0]) * settings->plate.cells[1] <= kMaxPlateCells,
      comm, PETSC_ERR_USER_INPUT,
      "-shell_plate_cells = %d,%d is not allowed: %g cells, more than the %g a run may hold",
      (int)settings->plate.cells[0], (int)settings->plate.cells[1],
      static_cast<double>(settings->plate.cells[0]) * settings->plate.cells[1], kMaxPlateCells);
  for (const ShellPart& part : settings->parts)
    PetscCheck(part.thickness > 0.0, comm, PETSC_ERR_USER_INPUT,
               "-shell_part_%s_thickness = %g is not allowed: must be > 0", part.name.c_str(),
               part.thickness);
  PetscCheck(settings->n_thickness_points >= 1 && settings->n_thickness_points <= 20, comm,
             PETSC_ERR_USER_INPUT, "-shell_nip = %d is not allowed: must be in 1..20",
             (int)settings->n_thickness_points);
  PetscCheck(
      settings->pressure_history == PressureHistory::kConstant || settings->pressure_time > 0.0,
      comm, PETSC_ERR_USER_INPUT,
      "-shell_pressure_time = %g is not allowed: must be > 0 for -shell_pressure_history %s",
      settings->pressure_time, kPressureNames[static_cast<int>(settings->pressure_history)]);
  PetscCheck(
      settings->pressure_profile == PressureProfile::kUniform || settings->pressure_radius > 0.0,
      comm, PETSC_ERR_USER_INPUT,
      "-shell_pressure_radius = %g is not allowed: must be > 0 for -shell_pressure_profile "
      "gaussian",
      settings->pressure_radius);
  // Unit axes of the built-in plate.
  for (double* axis : {settings->plate.axis_u, settings->plate.axis_v}) {
    const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    PetscCheck(norm > 0.0, comm, PETSC_ERR_USER_INPUT,
               "-shell_plate_axis_u/v must be non-zero vectors");
    for (int d = 0; d < 3; ++d) axis[d] /= norm;
  }
  // The parts' solids, read once by the material library (the run's, else one read here).
  materials::MaterialLibrary own_library;
  if (!library) {
    PetscCall(own_library.SetFromOptions(comm));
    library = &own_library;
  }
  for (ShellPart& part : settings->parts) {
    const std::string option = "-shell_part_" + part.name + "_material";
    PetscCall(library->SolidFor(comm, option.c_str(), part.material_name, &part.material));
  }
  settings->thickness = settings->parts[0].thickness;
  settings->material = settings->parts[0].material;
  PetscFunctionReturn(0);
}

PetscErrorCode ReadFemSettings(MPI_Comm comm, ShellSettings* settings) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "fem_", "FEM shell solver", nullptr);
  PetscInt analysis = 0;
  PetscCall(PetscOptionsEList("-analysis", "Analysis type", nullptr, kAnalysisNames, 3,
                              kAnalysisNames[0], &analysis, nullptr));
  settings->analysis = analysis == 2   ? ShellAnalysis::kStatic
                       : analysis == 1 ? ShellAnalysis::kImplicit
                                       : ShellAnalysis::kExplicit;
  PetscInt hourglass = settings->hourglass_form == HourglassForm::kViscous ? 0 : 1;
  PetscCall(PetscOptionsEList("-hourglass", "Hourglass control form", nullptr, kHourglassNames, 2,
                              kHourglassNames[hourglass], &hourglass, nullptr));
  settings->hourglass_form = hourglass == 0 ? HourglassForm::kViscous : HourglassForm::kStiffness;
  PetscCall(PetscOptionsReal("-hourglass_coefficient", "Hourglass coefficient epsilon_hg", nullptr,
                             settings->hourglass_coefficient, &settings->hourglass_coefficient,
                             nullptr));
  PetscCall(PetscOptionsReal(
      "-triangle_shear_alpha", "Triangle shear stabilisation alpha in t^2/(t^2 + alpha h^2)",
      nullptr, settings->triangle_shear_alpha, &settings->triangle_shear_alpha, nullptr));
  PetscCheck(settings->triangle_shear_alpha >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-fem_triangle_shear_alpha = %g is not allowed: must be >= 0",
             settings->triangle_shear_alpha);
  PetscCall(PetscOptionsReal("-drilling_stiffness",
                             "Drilling spring alpha_d: the rotation about the normal tied to the "
                             "element's in-plane rotation with stiffness alpha_d G t A",
                             nullptr, settings->drilling_stiffness, &settings->drilling_stiffness,
                             nullptr));
  PetscCheck(settings->drilling_stiffness >= 0.0 && settings->drilling_stiffness <= 1.0, comm,
             PETSC_ERR_USER_INPUT, "-fem_drilling_stiffness = %g is not allowed: must be in [0, 1]",
             settings->drilling_stiffness);
  PetscCall(PetscOptionsReal("-warpage_limit",
                             "Largest quad warpage h/sqrt(A) accepted (h: corner distance from the "
                             "mean plane); above 0.01 a warning",
                             nullptr, settings->warpage_limit, &settings->warpage_limit, nullptr));
  PetscCheck(settings->warpage_limit > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-fem_warpage_limit = %g is not allowed: must be > 0", settings->warpage_limit);
  PetscCall(PetscOptionsReal("-dt_safety", "Fraction of the stable time step", nullptr,
                             settings->dt_safety, &settings->dt_safety, nullptr));
  PetscCall(PetscOptionsReal("-dt", "Fixed time step [s] (0: the stable step)", nullptr,
                             settings->fixed_dt, &settings->fixed_dt, nullptr));
  PetscCall(PetscOptionsReal(
      "-mass_scaling_dt", "Add mass to elements whose stable step is below this [s] (0: off)",
      nullptr, settings->mass_scaling_dt, &settings->mass_scaling_dt, nullptr));
  PetscCall(PetscOptionsReal("-erosion_fraction",
                             "Erode an element when damage >= 1 at this fraction of its points "
                             "(0: never)",
                             nullptr, settings->erosion_fraction, &settings->erosion_fraction,
                             nullptr));
  PetscCall(PetscOptionsInt("-static_steps",
                            "Load increments of -fem_analysis static (each converged by Newton "
                            "and committed)",
                            nullptr, settings->static_steps, &settings->static_steps, nullptr));
  PetscCheck(settings->static_steps >= 1, comm, PETSC_ERR_USER_INPUT,
             "-fem_static_steps = %d is not allowed: must be >= 1", (int)settings->static_steps);
  PetscOptionsEnd();
  PetscCheck(settings->dt_safety > 0.0 && settings->dt_safety <= 1.0, comm, PETSC_ERR_USER_INPUT,
             "-fem_dt_safety = %g is not allowed: must be in (0, 1]", settings->dt_safety);
  PetscCheck(settings->hourglass_coefficient >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-fem_hourglass_coefficient = %g is not allowed: must be >= 0",
             settings->hourglass_coefficient);
  PetscCheck(settings->erosion_fraction >= 0.0 && settings->erosion_fraction <= 1.0, comm,
             PETSC_ERR_USER_INPUT, "-fem_erosion_fraction = %g is not allowed: must be in [0, 1]",
             settings->erosion_fraction);
  PetscCheck(settings->mass_scaling_dt >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-fem_mass_scaling_dt = %g is not allowed: must be >= 0", settings->mass_scaling_dt);
  PetscCheck(settings->fixed_dt >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-fem_dt = %g is not allowed: must be >= 0", settings->fixed_dt);
  PetscFunctionReturn(0);
}

PetscErrorCode ReadShellSettings(MPI_Comm comm, ShellSettings* settings,
                                 materials::MaterialLibrary* library) {
  PetscFunctionBeginUser;
  PetscCall(ReadShellStructure(comm, settings, library));
  PetscCall(ReadFemSettings(comm, settings));
  PetscFunctionReturn(0);
}

double PressureProfileFactor(const ShellSettings& settings, const double x[3]) {
  if (settings.pressure_profile == PressureProfile::kUniform) return 1.0;
  double distance_squared = 0.0;
  for (int d = 0; d < 3; ++d)
    distance_squared += (x[d] - settings.pressure_centre[d]) * (x[d] - settings.pressure_centre[d]);
  return std::exp(-distance_squared / (settings.pressure_radius * settings.pressure_radius));
}

double PressureAt(const ShellSettings& settings, double time) {
  switch (settings.pressure_history) {
    case PressureHistory::kConstant:
      return settings.pressure;
    case PressureHistory::kRamp:
      return settings.pressure * std::min(1.0, time / settings.pressure_time);
    case PressureHistory::kExponential:
      return settings.pressure * std::exp(-time / settings.pressure_time);
  }
  return settings.pressure;
}

}  // namespace undex::fem
