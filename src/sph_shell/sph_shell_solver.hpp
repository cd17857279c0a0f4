// The SPH shell solver (docs/theory/sph_shell.md): mid-surface particles with thickness, a
// director and stress points through the thickness; Reissner–Mindlin kinematics on total
// Lagrangian corrected kernel gradients, control of the zero-energy modes, the shell materials of
// src/materials, explicit leapfrog, MPI by a fixed partition of the reference configuration with
// a ghost exchange on a PetscSF.
#pragma once
#include <hdf5.h>
#include <petscsf.h>

#include <array>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "materials/solid_model.hpp"
#include "sph_shell/shell_kernels.hpp"

namespace undex::sph_shell {

// A part of the shell: its thickness and material.
struct ShellPart {
  std::string name;
  double thickness = 0.01;
  materials::SolidMaterialParameters material;
};

// What the shell is: every particle of the whole shell (each rank passes the same model), in the
// reference configuration, with its boundary conditions and loads. Built by the application from
// the structure's options (the built-in plate or a Gmsh mesh, its parts and sets).
struct ShellModel {
  std::vector<ShellPart> parts;
  std::vector<double> position;  // X, 3 per particle [m]
  std::vector<double> normal;    // n0, unit, 3 per particle
  std::vector<double> tangent;   // e1, unit, normal to n0, 3 per particle
  std::vector<double> area;      // A, the particle's share of the mid-surface [m^2]
  // The particle spacing [m] (the square root of the mean area of the cells around a vertex;
  // empty: sqrt(A)), which sets the smoothing length.
  std::vector<double> spacing;
  std::vector<int> part;  // part index per particle
  // The mesh's cells the particles are the vertices of (the fluid coupling's wall): 4 particle
  // indices each (a triangle's third twice) and each cell's part.
  std::vector<long> cells;
  std::vector<int> cell_part;
  std::vector<unsigned char> fixed;         // bit d (0..5: ux, uy, uz, rx, ry, rz) fixed
  std::vector<double> velocity;             // initial velocity, 3 per particle [m/s]
  std::vector<char> prescribed;             // 1: ux, uy, uz driven at prescribed_velocity
  std::vector<double> prescribed_velocity;  // 3 per particle [m/s]
  std::vector<double> point_force;          // 3 per particle [N]
  std::vector<double> point_moment;         // 3 per particle [N m], a global-axis moment
  double area_load[3] = {0.0, 0.0, 0.0};    // [Pa] on every particle's area
  // Pressure [Pa] along the director at a particle of reference position X at time t (null:
  // none).
  std::function<double(const double* X, double t)> pressure;
  double damping = 0.0;                       // mass-proportional [1/s]
  double monitor_point[3] = {0.0, 0.0, 0.0};  // the nearest particle's displacement is recorded
  long n_particles() const { return static_cast<long>(area.size()); }
};

// The solver's own numerics (-sph_shell_*).
struct ShellNumerics {
  int n_thickness_points = 5;  // Gauss points through the thickness (-shell_nip)
  double shear_correction = 5.0 / 6.0;
  double smoothing_factor = 1.3;  // h = factor * sqrt(A) (-sph_shell_h_factor)
  double mode_control = 0.1;      // in-plane zero-energy-mode stiffness (-sph_shell_mode_control)
  // out-of-plane and director zero-energy-mode stiffness (-sph_shell_bending_mode_control)
  double bending_mode_control = 1.0;
  double shear_alpha = 0.1;  // shear stabilisation t^2/(t^2 + alpha A) (-sph_shell_shear_alpha)
  double dt_safety = 0.7;    // fraction of min nearest-neighbour distance / c
  double fixed_dt = 0.0;     // -sph_shell_dt (0: the stable step)
  // A particle fails when the damage is 1 at this fraction of its points (0: never); its bonds
  // break (-sph_shell_failure_fraction).
  double failure_fraction = 1.0;
  // The gradient vectors (-sph_shell_gradient): the corrected gradient (false), or the quadratic
  // fit's where the neighbours determine it (true: exact for quadratic fields at edges too), with
  // the stable step bounded by the membrane operator's largest frequency and the mode control's
  // out-of-plane part along each pair's mean director.
  bool quadratic_gradients = false;
};

// The energy budget [J] (global sums): kinetic + internal + mode_control - external_work
// + damped = initial_kinetic.
struct ShellEnergies {
  double kinetic = 0.0;
  double internal = 0.0;
  double mode_control = 0.0;
  double external_work = 0.0;
  double damped = 0.0;
  double initial_kinetic = 0.0;
};

class SphShellSolver {
 public:
  SphShellSolver() = default;
  ~SphShellSolver();
  SphShellSolver(const SphShellSolver&) = delete;
  SphShellSolver& operator=(const SphShellSolver&) = delete;

  // Partitions the particles (recursive bisection of the reference positions), builds the
  // reference neighbour lists, the corrected gradients, the ghost exchange, the masses and the
  // stable step. Collective; errors name the cause (too few neighbours for a gradient, ...).
  PetscErrorCode Setup(MPI_Comm comm, const ShellModel& model, const ShellNumerics& numerics);
  // Steps to `target` (at most max_steps steps if >= 0); with land_exactly the last step is
  // shortened to end on target. Collective.
  PetscErrorCode Run(double target, long max_steps, bool land_exactly);
  // One step of length dt (kick, drift, stresses, forces). Collective.
  PetscErrorCode Step(double dt);

  MPI_Comm comm() const { return comm_; }
  double time() const { return time_; }
  long steps() const { return steps_; }
  double time_step() const { return dt_; }
  double stable_dt() const { return stable_dt_; }
  long global_particles() const { return global_particles_; }
  long owned_particles() const { return static_cast<long>(n_owned_); }
  double total_mass() const { return total_mass_; }
  const ShellEnergies& energies() const { return energies_; }
  const std::vector<double>& monitor_times() const { return monitor_times_; }
  const std::vector<std::array<double, 3>>& monitor_displacements() const {
    return monitor_displacements_;
  }
  // Broken bonds, and the crack length: the broken bonds between nearest neighbours (within 1.2
  // times the particle's nearest distance), each its length (on a lattice, the crack face it
  // cuts). Global; collective.
  PetscErrorCode BrokenBonds(long* count, double* crack_length) const;
  // The failed flag of each owned particle (damage 1 at the failure fraction of its points).
  std::vector<char> OwnedFailed() const {
    std::vector<char> failed(n_owned_);
    for (std::size_t i = 0; i < n_owned_; ++i) failed[i] = Failed(i) ? 1 : 0;
    return failed;
  }
  // The time and reference position of the first bonds' break (time < 0: none yet).
  double first_break_time() const { return first_break_time_; }
  const double* first_break_position() const { return first_break_position_; }
  // Largest equivalent plastic strain and damage over every stress point (global). Collective.
  PetscErrorCode MaxPlasticStrainAndDamage(double* plastic_strain, double* damage) const;
  // The translational momentum sum m v (v^(n+1/2) after a step), global. Collective.
  PetscErrorCode Momentum(std::array<double, 3>* momentum) const;
  // Replaces the moments [N m] on the owned particles (3 each, global axes; work counted in the
  // external work). Not collective.
  void SetOwnedPointMoments(const std::vector<double>& moments) { point_moment_ = moments; }
  // Global index of each owned particle (the model's order).
  const std::vector<long>& owned_global() const { return global_index_; }
  // The rank that owns each particle (the model's order; the same on every rank, fixed at
  // set-up). Owned particles are in the model's order on each rank.
  const std::vector<int>& owners() const { return owner_; }
  // The length of the last step (0 before the first: its kick is a half kick).
  double last_step_dt() const { return last_dt_; }
  // Owned particle i's director, reference normal, velocity v^(n+1/2) and angular velocity.
  Vector3 director(long i) const { return Eigen::Map<const Vector3>(&director_[3 * i]); }
  Vector3 reference_normal(long i) const { return Eigen::Map<const Vector3>(&normal0_[3 * i]); }
  Vector3 velocity(long i) const { return Eigen::Map<const Vector3>(&velocity_[3 * i]); }
  Vector3 spin(long i) const { return Eigen::Map<const Vector3>(&spin_[3 * i]); }
  // Replaces the fluid's loads on the owned particles (the coupling): a force and a moment
  // (global axes) each, 6 per particle, held until replaced; their work counts in the external
  // work, the moment's part along the director is dropped (no drilling rotation). Not
  // collective.
  void SetOwnedCouplingLoads(const std::vector<double>& loads) { coupling_load_ = loads; }
  // After SetOwnedCouplingLoads, before the next step: the velocity at the end of the last step
  // (v^(n-1/2) plus half a kick at the loads) moves with the new loads; the change of the
  // kinetic energy is the loads' work at that instant (external work). Collective.
  PetscErrorCode BookCouplingLoadChange();
  // Current position of owned particle i.
  Vector3 position(long i) const { return Eigen::Map<const Vector3>(&position_[3 * i]); }
  Vector3 reference_position(long i) const { return Eigen::Map<const Vector3>(&reference_[3 * i]); }

  // Fields of the owned particles for output: position, displacement, velocity, director (3
  // each), plastic strain and damage (largest over the particle's points), the membrane and
  // bending resultants in the co-rotational frame (N_xx, N_yy, N_xy, M_xx, M_yy, M_xy), and the
  // number of each particle's broken bonds. Not collective.
  void OutputFields(std::vector<double>* position, std::vector<double>* displacement,
                    std::vector<double>* velocity, std::vector<double>* director,
                    std::vector<double>* plastic_strain, std::vector<double>* damage,
                    std::vector<double>* resultants,
                    std::vector<double>* broken_bonds = nullptr) const;

  // Checkpoint: every piece of state the next step reads as group /sph_shell of the open
  // parallel HDF5 file; *ok false where an HDF5 call failed on this rank. Collective.
  PetscErrorCode WriteCheckpoint(hid_t file, bool* ok) const;
  // Restores it after Setup with the same model and rank count, bit for bit. Errors name `path`.
  // Collective.
  PetscErrorCode ReadCheckpoint(hid_t file, const std::string& path);

 private:
  PetscErrorCode Partition(const ShellModel& model);
  PetscErrorCode BuildNeighbours(const ShellModel& model);
  PetscErrorCode BuildGhostExchange();
  PetscErrorCode ExchangeGhosts(std::vector<double>* data, int block) const;
  // The ghosts' positions, directors and their last increments from their owners.
  PetscErrorCode ExchangeKinematics();
  PetscErrorCode UpdateStresses(double dt);
  // The corrected gradients of the owned particles over their intact bonds, their rows of the
  // bond table exchanged to the ghosts, and every pair's g_IJ, g_JI (at set-up: also each pair's
  // place in the neighbour's row). Collective.
  PetscErrorCode UpdateBondGradients(bool setup);
  // Breaks the bonds of failed particles (then updates the gradients). Collective.
  PetscErrorCode BreakBonds();
  // |sum_J g_J| + sum_J (A / A_J)^1/2 |g_J|: a particle's row of the area-scaled membrane
  // operator (MembraneFrequencyBound), from its gradient vectors g and neighbours' areas.
  static double GradientRowBound(const std::vector<Vector3>& g, const std::vector<double>& areas,
                                 double area);
  // A bound on the membrane operator's largest frequency near particle i, over the wave speed
  // (the local Gershgorin estimate sqrt(row x column)).
  double MembraneFrequencyBound(std::size_t i) const;
  double* BondRow(std::size_t particle) {
    return &bond_table_[static_cast<std::size_t>(5) * max_bonds_ * particle];
  }
  bool Failed(std::size_t particle) const { return resultants_[37 * particle + 36] > 0.5; }
  PetscErrorCode ComputeForces(double time);
  // The accelerations of owned particle i at the current forces (damping on the lagged
  // velocity), and the velocity conditions (fixed, prescribed dofs; no drilling spin).
  void Acceleration(std::size_t i, Vector3* acceleration, Vector3* angular_acceleration) const;
  void ApplyVelocityConditions(std::size_t i, Eigen::Ref<Vector3> velocity,
                               Eigen::Ref<Vector3> spin) const;
  // Local kinetic energy (translation and rotation) at the end of a step of length dt.
  double KineticEnergyAtStepEnd(double dt) const;
  void RecordMonitor();

  MPI_Comm comm_ = MPI_COMM_NULL;
  ShellNumerics numerics_;
  std::vector<ShellPart> parts_;
  std::vector<double> part_membrane_, part_bending_;  // E' t and E' t^3 of each part
  std::function<double(const double*, double)> pressure_;
  double area_load_[3] = {0.0, 0.0, 0.0};
  double damping_ = 0.0;
  PetscSF ghost_sf_ = nullptr;
  // Contiguous MPI types of the exchanges, by block size (doubles per particle).
  mutable std::map<int, MPI_Datatype> block_types_;

  // Local particles: owned [0, n_owned), then ghosts [n_owned, n_local), each in global order.
  std::size_t n_owned_ = 0, n_local_ = 0;
  long global_particles_ = 0;
  std::vector<int> owner_;          // per global particle: its rank
  std::vector<long> global_index_;  // per local particle
  std::vector<int> part_;           // per local particle
  std::vector<double> reference_, normal0_, tangent1_, tangent2_, area_, thickness_;  // local
  // Owned particles' constants.
  std::vector<double> mass_, inertia_;
  std::vector<unsigned char> fixed_;
  std::vector<char> prescribed_;
  std::vector<double> prescribed_velocity_, point_force_, point_moment_;
  std::vector<double> coupling_load_;  // force, moment per owned particle (empty: none)
  // Neighbour lists of the owned particles (CSR): local index, g_IJ, g_JI, X_IJ, mode weights.
  std::vector<std::size_t> neighbour_offsets_;
  std::vector<std::size_t> neighbours_;
  std::vector<Vector3> g_ij_, g_ji_, offsets_;
  std::vector<double> mode_weight_;    // c_IJ without the material stiffness: A_I A_J W / |X|^2
  std::vector<double> kernel_factor_;  // the kernel gradient factor F_IJ of each pair
  // The quadratic fit's weight of each pair, A_J W_IJ. (The corrected gradient's A_J |F_IJ|,
  // which would leave a symmetric support's gradient as it is, weighs the farther neighbours
  // more: a 40 x 8 strip rolled up by an end moment grew a zigzag along its edges.)
  std::vector<double> fit_weight_;
  std::vector<char> pair_intact_;  // 0 once the bond has broken
  // The mode-control defects of the reference configuration, per pair (the control acts on
  // their change: a curved shell at rest is force free).
  std::vector<Vector3> reference_defect_, reference_director_defect_;
  std::vector<int> pair_reverse_;  // the pair's slot in the neighbour's bond row
  int max_bonds_ = 0;              // the longest neighbour list
  // Per local particle, max_bonds_ slots of (neighbour's global index or -1, g (3), intact).
  std::vector<double> bond_table_;
  std::vector<char> detached_;  // owned particles without a spanning set of intact bonds
  long broken_bonds_ = 0;       // bonds broken on this rank's side (counted once, lower index)
  double first_break_time_ = -1.0, first_break_position_[3] = {0.0, 0.0, 0.0};
  // State: position, velocity (v^(n+1/2)), director, angular velocity (local: ghosts updated by
  // the exchange), position and director increments of the last step.
  std::vector<double> position_, velocity_, director_, spin_;
  std::vector<double> position_increment_, director_increment_;
  // Stress points of the owned particles, and the resultants N, M and gradients Fx, Fn of every
  // local particle (9 each, column-major), exchanged to the ghosts.
  std::vector<materials::SolidPointState> points_;
  std::vector<double> resultants_;  // per local particle: N (9), M (9), F (9), G (9)
  std::vector<double> abscissae_, weights_;
  // Forces of the owned particles at the current configuration (internal, mode control,
  // external; 6 each: force, director force), and the previous step's for the energy.
  std::vector<double> internal_force_, mode_force_, external_force_;
  // The largest gradient row bound of the set-up (GradientRowBound): the fit's limit after it.
  double fit_row_limit_ = 0.0;
  double time_ = 0.0, dt_ = 0.0, stable_dt_ = 0.0, last_dt_ = 0.0, total_mass_ = 0.0;
  long steps_ = 0;
  ShellEnergies energies_;
  int monitor_rank_ = -1;
  long monitor_local_ = -1;
  std::vector<double> monitor_times_;
  std::vector<std::array<double, 3>> monitor_displacements_;
};

}  // namespace undex::sph_shell
