// The explicit FEM shell solver: DMPlex mesh, Belytschko–Tsay elements, lumped mass, central
// difference on PETSc TS (TSBASICSYMPLECTIC, position/momentum splits), boundary sets and loads.
#pragma once
#include <hdf5.h>
#include <petscdmplex.h>
#include <petscsnes.h>
#include <petscts.h>

#include <array>
#include <functional>
#include <string>
#include <vector>

#include "fem/belytschko_tsay.hpp"
#include "fem/shell_mesh.hpp"
#include "materials/material_library.hpp"
#include "materials/solid_model.hpp"

namespace undex::fem {

enum class ShellAnalysis { kExplicit, kImplicit, kStatic };

enum class PressureHistory { kConstant, kRamp, kExponential };

// Spatial shape of the pressure: uniform, or p(x) = P(t) exp(-|x - c|^2 / r^2) about a centre c
// (the footprint of a contact charge), evaluated at each element's reference centroid; or the
// free-field load law of a TNT charge (ChargeLoad), whose history differs from element to element.
enum class PressureProfile { kUniform, kGaussian, kCharge };

// -shell_pressure_profile charge: the near-field load law of a spherical TNT charge in water
// (cases/free_field_load, docs/cases/free_field_load.md), applied without fluid. At distance R from
// the charge centre: p(t) = reflection P_m(R) exp(-(t - t_a(R))/theta(R)) for t >= t_a(R), else 0,
// with P_m = K (W^(1/3)/R)^alpha [MPa] and theta/W^(1/3) = K_theta (W^(1/3)/R)^beta
// [ms/kg^(1/3)] (W in kg, R in m) from the near law below switch_radius r0 and the far law beyond;
// inside cap_radius r0 (the footprint, where the law was not fitted) P_m and theta are held at
// their values there, or the peak is the detonation pressure. Docs: docs/theory/shell.md, "Charge
// load".
struct ChargeLoad {
  double mass = 0.0;  // -shell_charge_mass W [kg] of TNT
  // -shell_charge_centre [m] (default: r0 below the built-in plate's centre)
  double centre[3] = {0.0, 0.0, 0.0};
  // {K [MPa], alpha, K_theta [ms/kg^(1/3)], beta}: the 1D spherical r0/160 fits of 1.5-6 r0 and
  // of 6-12 r0 (docs/cases/free_field_load.md, "Fitted constants").
  double law_near[4] = {22.6, 1.928, 0.424, -1.57};   // -shell_charge_law_near
  double law_far[4] = {45.9, 1.381, 0.0966, -0.479};  // -shell_charge_law_far
  double switch_radius = 6.0;  // -shell_charge_law_switch [r0]: near law below, far law beyond
  double cap_radius = 1.5;     // -shell_charge_cap [r0]: P_m, theta held below it (the footprint)
  double reflection = 2.0;     // -shell_charge_reflection: factor on the free-field pressure
  double arrival_speed = 0.0;  // -shell_charge_arrival_speed [m/s]; 0: the measured arrival table
  // -shell_charge_footprint detonation: inside cap_radius the peak is the detonation pressure
  // (applied as it is, without the reflection factor) instead of the law's value at the cap.
  bool detonation_footprint = false;
  double detonation_pressure = 21.0e9;  // -shell_charge_detonation_pressure [Pa] (tnt's p_CJ)
};

// The charge radius r0 [m] of W kg of TNT (a sphere of the built-in tnt's 1630 kg/m^3).
double ChargeRadius(double mass);
// The law at distance R [m]: peak overpressure [Pa] (without the reflection factor; inside the cap
// with the detonation footprint, the detonation pressure), decay time theta [s] and arrival time
// [s] (the law's own figures, the cap applied).
void ChargeLawAt(const ChargeLoad& charge, double distance, double* peak, double* theta,
                 double* arrival);
// The pressure the law applies at distance R [m] at time t [s] (reflection included).
double ChargePressure(const ChargeLoad& charge, double distance, double time);

// The run's energy budget [J] (global sums). Balance: kinetic + internal + hourglass + damped
// - external_work = initial kinetic.
struct ShellEnergies {
  double kinetic = 0.0;
  double internal = 0.0;
  double hourglass = 0.0;
  double external_work = 0.0;
  double damped = 0.0;  // work of the mass-proportional damping (dynamic relaxation)
  double eroded = 0.0;  // work done on elements before their erosion (part of internal+hourglass)
  double initial_kinetic = 0.0;
};

// A shell part: a surface Physical group of a Gmsh mesh, or "plate" for the built-in plate.
struct ShellPart {
  std::string name;
  double thickness = 0.01;              // -shell_part_<name>_thickness
  std::string material_name = "steel";  // -shell_part_<name>_material
  materials::SolidMaterialParameters material;
};

// Everything the options choose: the structure (-shell_*) and the FEM numerics (-fem_*).
struct ShellSettings {
  ShellAnalysis analysis = ShellAnalysis::kExplicit;  // -fem_analysis
  std::string mesh_file;                              // -shell_mesh; empty: the built-in plate
  PlateSpec plate;
  std::vector<ShellPart> parts;        // one ("plate") for the built-in plate
  std::vector<std::string> set_names;  // boundary sets (built-in edges or Gmsh groups)
  // The first part's thickness and material (the built-in plate's), for convenience.
  double thickness = 0.01;
  materials::SolidMaterialParameters material;
  PetscInt n_thickness_points = 5;  // -shell_nip
  double shear_correction = 5.0 / 6.0;
  HourglassForm hourglass_form = HourglassForm::kStiffness;
  double hourglass_coefficient = 0.1;
  double triangle_shear_alpha = 0.1;  // triangle shear stabilisation t^2/(t^2 + alpha h^2)
  double drilling_stiffness = 1e-2;   // alpha_d of the drilling spring alpha_d G t A
  double dt_safety = 0.9;
  double fixed_dt = 0.0;         // -fem_dt; 0: the stable step
  double mass_scaling_dt = 0.0;  // -fem_mass_scaling_dt; 0: no mass scaling
  double pressure = 0.0;         // along the element normal e3 [Pa]
  PressureHistory pressure_history = PressureHistory::kConstant;
  double pressure_time = 0.0;  // ramp time or decay time theta [s]
  PressureProfile pressure_profile = PressureProfile::kUniform;  // -shell_pressure_profile
  double pressure_centre[3] = {0.0, 0.0, 0.0};  // -shell_pressure_centre (default: plate centre)
  double pressure_radius = 0.0;                 // -shell_pressure_radius r [m] (gaussian)
  ChargeLoad charge;                            // -shell_charge_* (profile charge)
  // -shell_pressure_impedance Z [Pa s/m]: the water's rho c on the loaded face, p - Z v_n (v_n the
  // element's normal velocity), not below 0 (the water cavitates); 0: none. Explicit only.
  double pressure_impedance = 0.0;
  double area_load[3] = {0.0, 0.0, 0.0};
  double initial_velocity[3] = {0.0, 0.0, 0.0};
  double damping = 0.0;  // mass-proportional damping [1/s]
  // An element is eroded when damage >= 1 at this fraction of its points (0: no erosion).
  double erosion_fraction = 1.0;
  double monitor_point[3] = {0.0, 0.0, 0.0};
  // Fixed dofs per boundary set name (6 flags ux, uy, uz, rx, ry, rz).
  std::vector<std::pair<std::string, std::array<bool, 6>>> fixed_dofs;
  // Prescribed translational velocities per boundary set (their ux, uy, uz are fixed to them).
  std::vector<std::pair<std::string, std::array<double, 3>>> prescribed_velocities;
  // Forces fx, fy, fz [N] on every node of a boundary set (-shell_point_load_<set>).
  std::vector<std::pair<std::string, std::array<double, 3>>> point_loads;
  // -fem_static_steps: equal load increments of the static analysis, each converged and
  // committed before the next (load stepping for nonlinear responses).
  PetscInt static_steps = 1;
  // -fem_warpage_limit: largest quad warpage (ShellElementWarpage) accepted at set-up.
  double warpage_limit = 0.1;
};

// Reads the structure's options, -shell_* (mesh or built-in plate, parts and their materials,
// boundary sets, loads, initial velocity, monitor point: what either shell solver models), then
// the FEM solver's own, -fem_* (analysis, element numerics, time step, erosion). Collective;
// errors name the option and the limit. The parts' materials are the library's solids
// (MaterialLibrary::SolidFor: read once there); without a library one is read from the options.
PetscErrorCode ReadShellSettings(MPI_Comm comm, ShellSettings* settings,
                                 materials::MaterialLibrary* library = nullptr);
// The two halves of ReadShellSettings: -shell_* only, and -fem_* only. Collective.
PetscErrorCode ReadShellStructure(MPI_Comm comm, ShellSettings* settings,
                                  materials::MaterialLibrary* library = nullptr);
PetscErrorCode ReadFemSettings(MPI_Comm comm, ShellSettings* settings);

// The pressure at time t of the chosen history.
double PressureAt(const ShellSettings& settings, double time);
// The spatial factor of the pressure profile at point x (1 for uniform).
double PressureProfileFactor(const ShellSettings& settings, const double x[3]);

class ShellSolver {
 public:
  ShellSolver() = default;
  ~ShellSolver();
  ShellSolver(const ShellSolver&) = delete;
  ShellSolver& operator=(const ShellSolver&) = delete;

  // Builds the mesh, mass, boundary conditions and TS from the settings. Collective.
  PetscErrorCode Setup(MPI_Comm comm, const ShellSettings& settings);
  // Overrides the initial velocity: velocity(x, v) fills v[6] for a node at reference x.
  // Collective; call after Setup, before Run.
  PetscErrorCode SetInitialVelocity(const std::function<void(const double*, double*)>& velocity);
  // Sets the external nodal-force Vec from a field: load(x, f) fills f[6] (force, moment) for a
  // node at reference x (zero it for nodes without load). Collective.
  PetscErrorCode SetExternalLoad(const std::function<void(const double*, double*)>& load);
  // Runs to end_time (or max_steps >= 0 steps). Collective. With land_exactly the last step is
  // shortened to end on end_time; otherwise the run stops at the first step at or past it (a
  // changed step perturbs the leapfrog energy measure slightly, so land only at the very end).
  PetscErrorCode Run(double end_time, PetscInt max_steps, bool land_exactly = false);

  // Static equilibrium F_int(u) = F_ext(time) by Newton (PETSc SNES, prefix fem_, default LU)
  // with a finite-difference Jacobian colored on the mesh graph (steps 1.5e-8 max(|u|, 1), in m and
  // rad), in -fem_static_steps equal load increments, each converged and committed (stresses,
  // element histories, energies, monitor) before the next. The solution becomes the current
  // state. Collective.
  PetscErrorCode SolveStatic(double time);
  // Newton iterations of each load increment of the last SolveStatic.
  const std::vector<PetscInt>& static_newton_iterations() const {
    return static_newton_iterations_;
  }
  // Implicit dynamics (TSALPHA2, prefix fem_, generalized-alpha; step -fem_dt, default 20 explicit
  // stable steps) to end_time: M a + F_int(u) = F_ext(t), Newton with the colored FD stiffness
  // plus shiftA M. Collective.
  PetscErrorCode RunImplicit(double end_time);
  const ShellEnergies& energies() const { return energies_; }
  // Monitor point displacement history: times and the 3 displacement components.
  const std::vector<double>& monitor_times() const { return monitor_times_; }
  const std::vector<std::array<double, 3>>& monitor_displacements() const {
    return monitor_displacements_;
  }
  double stable_dt() const { return stable_dt_; }
  double time_step() const { return dt_; }
  PetscInt steps() const { return steps_; }
  PetscInt global_cells() const { return global_cells_; }
  PetscInt local_cells() const { return n_cells_; }
  double total_mass() const { return total_mass_; }  // including any added (scaling) mass
  double added_mass() const { return added_mass_; }  // added by -fem_mass_scaling_dt
  // Largest equivalent plastic strain over all points (global).
  PetscErrorCode MaxPlasticStrain(double* value) const;
  // The external nodal-force Vec (global layout of the DM, 6 per vertex) that the coupling fills;
  // added to the loads every step. Owned by the solver.
  Vec external_force() const { return external_force_; }
  DM dm() const { return dm_; }
  // Per local cell: the 4 deformed corners (12 values; a triangle's third corner twice), corner
  // velocities (12), the largest plastic strain and damage over its points, 1 for an eroded cell
  // (else 0), and the stress resultants in the element's co-rotational frame, integrated through
  // the thickness (6 values: N_xx, N_yy, N_xy [N/m] = sum w_k sigma_k, M_xx, M_yy, M_xy [N m/m] =
  // sum w_k z_k sigma_k; zero for an eroded cell). Collective (ghost exchange).
  PetscErrorCode CellFields(std::vector<double>* corners, std::vector<double>* velocities,
                            std::vector<double>* plastic_strain, std::vector<double>* damage,
                            std::vector<double>* eroded, std::vector<double>* resultants) const;
  // Current displacement of every boundary set that is a single node (e.g. a Gmsh Physical
  // Point), by set name. Collective.
  PetscErrorCode PointDisplacements(
      std::vector<std::pair<std::string, std::array<double, 3>>>* displacements) const;
  // Eroded elements on every rank: (time, centroid x, y, z) each. Collective.
  PetscErrorCode ErodedElements(std::vector<std::array<double, 4>>* eroded) const;
  // The coupling's view of the mesh (coupling/glue_interface.hpp). For every local cell: the
  // global numbers of its 4 corner vertices (global dof / 6; a triangle's third vertex twice),
  // their reference coordinates (12 values) and its part's thickness. Not collective.
  PetscErrorCode CellCorners(std::vector<PetscInt>* vertices, std::vector<double>* reference,
                             std::vector<double>* thickness) const;
  // The owned vertices: the first one's global number and their count (global vertex order).
  PetscErrorCode OwnedVertexRange(PetscInt* first, PetscInt* count) const;
  // Copies of the owned vertices' displacement and velocity (6 per vertex: translations,
  // rotations; the velocity is v^(n+1/2) after a step). Not collective.
  PetscErrorCode OwnedVertexState(std::vector<double>* displacement,
                                  std::vector<double>* velocity) const;
  // Replaces the external nodal forces and moments of the owned vertices (6 per vertex), which
  // the next steps add to the loads (and to the external work). Not collective.
  PetscErrorCode SetOwnedExternalForce(const std::vector<double>& force);
  // Advances the explicit analysis by exactly dt: one step, or equal substeps within the stable
  // step (their number may grow when the stable step shrinks during dt); needing more than
  // max_substeps is an error naming -cpl_subcycle. Collective.
  PetscErrorCode Advance(double dt, PetscInt max_substeps);
  // The translational momentum sum_a m_a v_a of the vertices (v^(n+1/2) after a step), global.
  // Collective.
  PetscErrorCode Momentum(std::array<double, 3>* momentum) const;
  // Starts the run with a half kick, v^(1/2) = v^0 + (dt/2) a^0, the start of the kick-drift-kick
  // leapfrog the coupled step shares (docs/theory/coupling.md); by default the first step is a
  // whole one, v^(1/2) = v^0 + dt a^0 (exact where a^0 = 0). Call after Setup, before Run.
  void StartWithHalfKick() { half_first_kick_ = true; }
  // Per local cell: 1 once it has eroded (CellCorners' order).
  const std::vector<char>& eroded_cells() const { return eroded_; }
  // Per local cell: its part's index in the settings' parts (CellCorners' order).
  const std::vector<PetscInt>& cell_parts() const { return cell_part_; }
  // The length of the last step as the velocity update sees it: before the first step the
  // stable step, or 0 with StartWithHalfKick.
  double last_step_dt() const { return half_first_kick_ && steps_ == 0 ? 0.0 : last_step_dt_; }
  // The current time of the analysis.
  double time() const { return monitor_times_.empty() ? 0.0 : monitor_times_.back(); }
  // Current displacements (global Vec of the DM); the caller destroys it.
  PetscErrorCode GetDisplacement(Vec* displacement) const;
  // Checkpoint (explicit analysis): writes every piece of state the next step reads (state
  // vectors, integration-point and element histories, energies, monitor history, eroded records,
  // step and time) as group /shell of the open parallel HDF5 file; *ok is false where an HDF5
  // call failed on this rank (the caller reports it). Collective.
  PetscErrorCode WriteCheckpoint(hid_t file, bool* ok) const;
  // Restores that state after Setup with the same options on the same number of ranks (the same
  // partition), bit for bit: the run then continues exactly as the one that wrote it. Errors
  // name `path` (wrong rank count, another mesh, missing datasets). Collective.
  PetscErrorCode ReadCheckpoint(hid_t file, const std::string& path);

 private:
  static PetscErrorCode PositionRHS(TS ts, PetscReal time, Vec velocity, Vec rate, void* context);
  static PetscErrorCode MomentumRHS(TS ts, PetscReal time, Vec position, Vec rate, void* context);
  static PetscErrorCode PostStep(TS ts);
  PetscErrorCode ComputeForces(PetscReal time, Vec position, Vec acceleration);
  PetscErrorCode CommitStep(PetscReal time);
  PetscErrorCode ComputeMass();
  double NextStep(double time) const;
  // Share of each of a cell's 4 corners in its lumped mass and loads: 1/4 for a quad, 1/3 per
  // node for a triangle (corners 3 and 4 are its third node, 1/6 each).
  const double* CornerShares(PetscInt cell) const;
  // Area, characteristic length and normal of a cell (quad or triangle a, b, c, c).
  void CellGeometry(PetscInt cell, const double coordinates[4][3], double* area,
                    double* characteristic_length, double normal[3]) const;
  static PetscErrorCode StaticResidual(SNES snes, Vec displacement, Vec residual, void* context);
  static PetscErrorCode ImplicitResidual(TS ts, PetscReal time, Vec u, Vec v, Vec a, Vec residual,
                                         void* context);
  static PetscErrorCode ImplicitJacobian(TS ts, PetscReal time, Vec u, Vec v, Vec a,
                                         PetscReal shift_v, PetscReal shift_a, Mat jacobian,
                                         Mat preconditioner, void* context);
  static PetscErrorCode ImplicitPostStep(TS ts);
  PetscErrorCode PrepareStaticOperators();
  PetscErrorCode ErodeFailedElements(double time);
  // Calls visit(i) for every vertex of boundary set `set_name` owned here, i the index of its
  // first dof in the owned block of a global Vec of the DM (whose first global index is
  // owned_start); a set that is not in the mesh visits none. Not collective.
  PetscErrorCode ForEachOwnedSetVertex(const std::string& set_name, PetscInt owned_start,
                                       const std::function<void(PetscInt)>& visit) const;
  PetscErrorCode ApplyBoundarySets();
  PetscErrorCode AssemblePointLoads();
  PetscErrorCode CreateStiffnessColoring(Mat jacobian);
  PetscErrorCode FindMonitorNode();
  PetscErrorCode RecordMonitor(double time);

  MPI_Comm comm_ = MPI_COMM_NULL;
  ShellSettings settings_;
  DM dm_ = nullptr;
  TS ts_ = nullptr;
  Vec state_ = nullptr;  // [positions (6 per owned vertex); velocities (6 per owned vertex)]
  IS position_is_ = nullptr, momentum_is_ = nullptr;
  Vec mass_ = nullptr, free_mask_ = nullptr;  // global, 6 per vertex
  Vec prescribed_velocity_ = nullptr;         // global: the prescribed dofs' velocities, else 0
  Vec external_force_ = nullptr, load_ = nullptr;      // global
  Vec load_previous_ = nullptr, increment_ = nullptr;  // global
  Vec committed_position_ = nullptr;                   // global
  Vec velocity_previous_ = nullptr;                    // global, v^(n-1/2)
  Vec local_position_ = nullptr, local_committed_ = nullptr, local_force_ = nullptr;
  Vec local_load_ = nullptr, global_work_ = nullptr;
  std::vector<PetscInt> cell_part_;     // part index per cell
  std::vector<char> cell_is_triangle_;  // 1: a triangle (3-vertex cell), corners a, b, c, c
  std::vector<double> part_wave_speed_;
  std::vector<PetscInt> cell_nodes_;  // 4 local node indices (section offset / 6) per cell
  std::vector<double> reference_;     // 3 per local node
  std::vector<double> thickness_abscissae_, thickness_weights_;
  std::vector<materials::SolidPointState> points_, points_trial_;
  std::vector<ShellElementState> elements_, elements_trial_;
  std::vector<double> element_mass_;
  std::vector<char> eroded_;                         // per cell
  std::vector<double> cell_work_, cell_work_trial_;  // work done on each cell [J]
  std::vector<double> cell_pressure_factor_;         // profile factor at each reference centroid
  std::vector<double> cell_charge_distance_;  // profile charge: R from each reference centroid [m]
  std::vector<int> cell_failed_points_;  // points with damage >= 1 at the last force evaluation
  std::vector<std::array<double, 4>>
      local_eroded_;  // (time, centroid) of cells eroded here  // nodal mass and rotational inertia
                      // per cell (2 each)
  PetscInt n_cells_ = 0, n_local_nodes_ = 0, global_cells_ = 0;
  double dt_ = 0.0, last_step_dt_ = 0.0, stable_dt_ = 0.0, trial_stable_dt_ = 0.0;
  double trial_internal_ = 0.0, trial_hourglass_ = 0.0, trial_external_ = 0.0, trial_damped_ = 0.0;
  double total_mass_ = 0.0, added_mass_ = 0.0, run_end_time_ = 0.0;
  std::vector<double> cell_time_scale_;  // sqrt of each cell's mass-scaling factor
  bool land_exactly_ = false;
  bool half_first_kick_ = false;
  double static_time_ = 0.0;
  double load_factor_ = 1.0;  // scales every load (static load increments)
  std::vector<PetscInt> static_newton_iterations_;
  Vec ones_ = nullptr, point_load_ = nullptr;
  bool scale_rate_ = true;  // variable-step rate scaling (explicit TS only)
  // Strain increments measured at the midpoint configuration (static and implicit analyses).
  bool midpoint_strains_ = false;
  MatFDColoring stiffness_coloring_ = nullptr;
  Vec implicit_u_ = nullptr, implicit_v_ = nullptr;
  ShellEnergies energies_;
  PetscInt steps_ = 0;
  PetscInt monitor_owner_offset_ = -1;  // local global-vec index of the monitor node's ux, or -1
  std::vector<double> monitor_times_;
  std::vector<std::array<double, 3>> monitor_displacements_;
};

}  // namespace undex::fem
