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
const char* const kProfileNames[] = {"uniform", "gaussian", "charge"};
const char* const kDofNames[] = {"ux", "uy", "uz", "rx", "ry", "rz"};
const char* const kPlateElementNames[] = {"quad", "triangle"};
const char* const kFootprintNames[] = {"cap", "detonation"};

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
  ChargeLoad& charge = settings->charge;
  bool charge_given = false;  // any -shell_charge_* option
  PetscBool centre_given = PETSC_FALSE;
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
                              "Spatial shape of the pressure: uniform, gaussian "
                              "exp(-|x - centre|^2 / radius^2), or charge (the free-field load law "
                              "of a TNT charge, -shell_charge_*)",
                              nullptr, kProfileNames, 3, kProfileNames[profile], &profile,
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
  // The charge of -shell_pressure_profile charge (its default centre needs its radius: below).
  auto note = [&charge_given](PetscBool given) { charge_given = charge_given || given; };
  PetscCall(PetscOptionsReal("-charge_mass", "TNT mass W of -shell_pressure_profile charge [kg]",
                             nullptr, charge.mass, &charge.mass, &found));
  note(found);
  n = 3;
  PetscCall(PetscOptionsRealArray("-charge_centre",
                                  "Charge centre x,y,z [m] (default: r0 below the built-in "
                                  "plate's centre, touching its mid-surface)",
                                  nullptr, charge.centre, &n, &centre_given));
  PetscCall(CheckListLength(comm, "-shell_charge_centre", centre_given, n, 3, "x,y,z"));
  note(centre_given);
  n = 4;
  PetscCall(PetscOptionsRealArray("-charge_law_near",
                                  "Near law K [MPa],alpha,K_theta [ms/kg^(1/3)],beta: P_m = K "
                                  "(W^(1/3)/R)^alpha, theta/W^(1/3) = K_theta (W^(1/3)/R)^beta",
                                  nullptr, charge.law_near, &n, &list_set));
  PetscCall(
      CheckListLength(comm, "-shell_charge_law_near", list_set, n, 4, "K,alpha,K_theta,beta"));
  note(list_set);
  n = 4;
  PetscCall(PetscOptionsRealArray("-charge_law_far",
                                  "Far law K [MPa],alpha,K_theta [ms/kg^(1/3)],beta (beyond "
                                  "-shell_charge_law_switch)",
                                  nullptr, charge.law_far, &n, &list_set));
  PetscCall(CheckListLength(comm, "-shell_charge_law_far", list_set, n, 4, "K,alpha,K_theta,beta"));
  note(list_set);
  PetscCall(PetscOptionsReal("-charge_law_switch",
                             "Distance from the charge centre [charge radii] where the far law "
                             "takes over",
                             nullptr, charge.switch_radius, &charge.switch_radius, &found));
  note(found);
  PetscCall(PetscOptionsReal("-charge_cap",
                             "Distance [charge radii] inside which P_m and theta are held at their "
                             "values there (the footprint)",
                             nullptr, charge.cap_radius, &charge.cap_radius, &found));
  note(found);
  PetscInt footprint = charge.detonation_footprint ? 1 : 0;
  PetscCall(PetscOptionsEList("-charge_footprint",
                              "Inside -shell_charge_cap: the law's value there (cap) or the "
                              "detonation pressure (detonation)",
                              nullptr, kFootprintNames, 2, kFootprintNames[footprint], &footprint,
                              &found));
  charge.detonation_footprint = footprint == 1;
  note(found);
  PetscCall(PetscOptionsReal("-charge_detonation_pressure",
                             "Peak pressure inside the cap with -shell_charge_footprint detonation "
                             "[Pa] (the built-in tnt's p_CJ)",
                             nullptr, charge.detonation_pressure, &charge.detonation_pressure,
                             &found));
  note(found);
  PetscCall(PetscOptionsReal("-charge_reflection",
                             "Factor on the free-field pressure (2: rigid reflection)", nullptr,
                             charge.reflection, &charge.reflection, &found));
  note(found);
  PetscCall(PetscOptionsReal("-charge_arrival_speed",
                             "Arrival t_a = (R - r0)/speed [m/s] (0: the measured arrival table)",
                             nullptr, charge.arrival_speed, &charge.arrival_speed, &found));
  note(found);
  PetscCall(PetscOptionsReal("-pressure_impedance",
                             "Acoustic impedance rho c of the water on the loaded face [Pa s/m]: "
                             "p - Z v_n, not below 0 (0: none; explicit analysis)",
                             nullptr, settings->pressure_impedance, &settings->pressure_impedance,
                             nullptr));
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
      settings->pressure_profile != PressureProfile::kGaussian || settings->pressure_radius > 0.0,
      comm, PETSC_ERR_USER_INPUT,
      "-shell_pressure_radius = %g is not allowed: must be > 0 for -shell_pressure_profile "
      "gaussian",
      settings->pressure_radius);
  PetscCheck(std::isfinite(settings->pressure_impedance) && settings->pressure_impedance >= 0.0,
             comm, PETSC_ERR_USER_INPUT,
             "-shell_pressure_impedance = %g is not allowed: must be >= 0 (Pa s/m)",
             settings->pressure_impedance);
  PetscCheck(!charge_given || settings->pressure_profile == PressureProfile::kCharge, comm,
             PETSC_ERR_USER_INPUT,
             "-shell_charge_* options are only read with -shell_pressure_profile charge (it is "
             "%s)",
             kProfileNames[static_cast<int>(settings->pressure_profile)]);
  if (settings->pressure_profile == PressureProfile::kCharge) {
    PetscCheck(std::isfinite(charge.mass) && charge.mass > 0.0, comm, PETSC_ERR_USER_INPUT,
               "-shell_charge_mass = %g is not allowed: must be > 0 (kg of TNT) for "
               "-shell_pressure_profile charge",
               charge.mass);
    for (const auto& [option, law] :
         {std::pair<const char*, const double*>{"near", charge.law_near},
          {"far", charge.law_far}}) {
      const bool finite = std::isfinite(law[0]) && std::isfinite(law[1]) && std::isfinite(law[2]) &&
                          std::isfinite(law[3]);
      PetscCheck(finite && law[0] > 0.0 && law[2] > 0.0, comm, PETSC_ERR_USER_INPUT,
                 "-shell_charge_law_%s = %g,%g,%g,%g is not allowed: K and K_theta must be > 0, "
                 "all finite",
                 option, law[0], law[1], law[2], law[3]);
    }
    PetscCheck(
        std::isfinite(charge.cap_radius) && charge.cap_radius >= 1.0, comm, PETSC_ERR_USER_INPUT,
        "-shell_charge_cap = %g is not allowed: must be >= 1 (charge radii)", charge.cap_radius);
    PetscCheck(std::isfinite(charge.switch_radius) && charge.switch_radius >= charge.cap_radius,
               comm, PETSC_ERR_USER_INPUT,
               "-shell_charge_law_switch = %g is not allowed: must be >= -shell_charge_cap (%g)",
               charge.switch_radius, charge.cap_radius);
    PetscCheck(std::isfinite(charge.detonation_pressure) && charge.detonation_pressure > 0.0, comm,
               PETSC_ERR_USER_INPUT,
               "-shell_charge_detonation_pressure = %g is not allowed: must be > 0 (Pa)",
               charge.detonation_pressure);
    PetscCheck(std::isfinite(charge.reflection) && charge.reflection > 0.0, comm,
               PETSC_ERR_USER_INPUT, "-shell_charge_reflection = %g is not allowed: must be > 0",
               charge.reflection);
    PetscCheck(std::isfinite(charge.arrival_speed) && charge.arrival_speed >= 0.0, comm,
               PETSC_ERR_USER_INPUT,
               "-shell_charge_arrival_speed = %g is not allowed: must be >= 0 (m/s; 0: the "
               "arrival table)",
               charge.arrival_speed);
    PetscCheck(centre_given || settings->mesh_file.empty(), comm, PETSC_ERR_USER_INPUT,
               "-shell_pressure_profile charge with -shell_mesh needs -shell_charge_centre");
    PetscCheck(
        settings->pressure == 0.0 && settings->pressure_history == PressureHistory::kConstant, comm,
        PETSC_ERR_USER_INPUT,
        "-shell_pressure / -shell_pressure_history are not allowed with "
        "-shell_pressure_profile charge: the charge's law gives the pressure and its history");
  }
  // Unit axes of the built-in plate.
  for (double* axis : {settings->plate.axis_u, settings->plate.axis_v}) {
    const double norm = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
    PetscCheck(norm > 0.0, comm, PETSC_ERR_USER_INPUT,
               "-shell_plate_axis_u/v must be non-zero vectors");
    for (int d = 0; d < 3; ++d) axis[d] /= norm;
  }
  // The charge's default centre: r0 below the built-in plate's centre, along -e3 = -(u x v).
  if (!centre_given) {
    const double* u = settings->plate.axis_u;
    const double* v = settings->plate.axis_v;
    double normal[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                        u[0] * v[1] - u[1] * v[0]};
    const double length =
        std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
    const double radius = charge.mass > 0.0 ? ChargeRadius(charge.mass) : 0.0;
    for (int d = 0; d < 3; ++d)
      charge.centre[d] = settings->plate.origin[d] + 0.5 * settings->plate.size[0] * u[d] +
                         0.5 * settings->plate.size[1] * v[d] -
                         (length > 0.0 ? radius * normal[d] / length : 0.0);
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
  PetscCheck(settings->pressure_impedance == 0.0 || settings->analysis == ShellAnalysis::kExplicit,
             comm, PETSC_ERR_USER_INPUT,
             "-shell_pressure_impedance is not allowed with -fem_analysis %s: the radiation term "
             "needs the explicit analysis's velocities",
             kAnalysisNames[static_cast<int>(settings->analysis)]);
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
  if (settings.pressure_profile != PressureProfile::kGaussian)
    return 1.0;  // (charge: ChargePressure)
  double distance_squared = 0.0;
  for (int d = 0; d < 3; ++d)
    distance_squared += (x[d] - settings.pressure_centre[d]) * (x[d] - settings.pressure_centre[d]);
  return std::exp(-distance_squared / (settings.pressure_radius * settings.pressure_radius));
}

double ChargeRadius(double mass) {
  constexpr double kPi = 3.14159265358979323846;
  constexpr double kTntDensity = 1630.0;  // the built-in tnt's rho0 (materials/material_library)
  return std::cbrt(3.0 * mass / (4.0 * kPi * kTntDensity));
}

void ChargeLawAt(const ChargeLoad& charge, double distance, double* peak, double* theta,
                 double* arrival) {
  const double scale = std::cbrt(charge.mass);  // W^(1/3) [kg^(1/3)]
  const double radius = ChargeRadius(charge.mass);
  const double scaled = distance / radius;  // R/r0
  // P_m and theta from the law at max(R, cap r0): the near law below the switch, the far beyond.
  const double held = std::max(scaled, charge.cap_radius) * radius;
  const double* law =
      std::max(scaled, charge.cap_radius) < charge.switch_radius ? charge.law_near : charge.law_far;
  const bool footprint = charge.detonation_footprint && scaled < charge.cap_radius;
  *peak = footprint ? charge.detonation_pressure : 1e6 * law[0] * std::pow(scale / held, law[1]);
  *theta = 1e-3 * scale * law[2] * std::pow(scale / held, law[3]);
  // Arrival: the peak times of the free-field study (1 kg, r0/24; docs/cases/free_field_load.md,
  // "Pulse shape") at 1.5-12 r0, scaled by W^(1/3), with the detonation front's r0/D (D = 6930
  // m/s, the built-in tnt's) at the charge surface and R/D inside it, the last segment's speed
  // beyond 12 r0; or (R - r0)/arrival_speed.
  if (charge.arrival_speed > 0.0) {
    *arrival = std::max(distance - radius, 0.0) / charge.arrival_speed;
    return;
  }
  constexpr double kDetonationSpeed = 6930.0;
  static const double table[][2] = {{0.0, 0.0},   {1.0, 1e6 * ChargeRadius(1.0) / kDetonationSpeed},
                                    {1.5, 15.7},  {2.0, 24.9},
                                    {3.0, 47.5},  {4.0, 73.5},
                                    {5.0, 101.5}, {6.0, 131.0},
                                    {8.0, 192.6}, {10.0, 256.5},
                                    {12.0, 321.9}};
  constexpr int kRows = sizeof(table) / sizeof(table[0]);
  int row = 1;
  while (row < kRows - 1 && scaled > table[row][0]) ++row;
  const double fraction = (scaled - table[row - 1][0]) / (table[row][0] - table[row - 1][0]);
  const double microseconds = table[row - 1][1] + fraction * (table[row][1] - table[row - 1][1]);
  *arrival = 1e-6 * scale * microseconds;
}

double ChargePressure(const ChargeLoad& charge, double distance, double time) {
  double peak, theta, arrival;
  ChargeLawAt(charge, distance, &peak, &theta, &arrival);
  if (time < arrival) return 0.0;
  const bool footprint =
      charge.detonation_footprint && distance < charge.cap_radius * ChargeRadius(charge.mass);
  return (footprint ? 1.0 : charge.reflection) * peak * std::exp(-(time - arrival) / theta);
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
