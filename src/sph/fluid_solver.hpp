// The SPH fluid solver: options (-sph_*), the right-hand side driver (neighbour list, EOS, pair
// loop), the time integrators (kick-drift-kick leapfrog, predictor-corrector), the stable time
// step and the instability checks. Boundaries, ghosts and migration are the Domain's.
#pragma once
#include <petscsys.h>

#include <array>
#include <functional>
#include <vector>

#include "materials/material_library.hpp"
#include "sph/budget.hpp"
#include "sph/domain.hpp"
#include "sph/fluid_pair.hpp"
#include "sph/fluid_rates.hpp"
#include "sph/kernels.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"

namespace undex::sph {

// kNumber: summation of the number density with the volume (multiphase) form of the pair terms,
// Hu & Adams 2006 (fluid_rates.hpp, PairForm::kVolume); planar geometry only.
enum class DensityMode : int { kContinuity = 0, kSummation = 1, kNumber = 2 };
enum class SmoothingLengthMode : int { kFixed = 0, kDensity = 1 };

// The values of -sph_kernel and -sph_density, in the order of KernelType and DensityMode (also
// read by scenes whose lattice masses depend on them).
inline constexpr const char* kKernelOptionNames[] = {"cubic", "wendland"};
inline constexpr const char* kDensityOptionNames[] = {"continuity", "summation", "number"};
// How a pair of two materials is treated (-sph_interface): as any pair, or by the acoustic
// Riemann problem between them with the standard or the volume-weighted pressure term
// (fluid_rates.hpp, PairForm).
enum class InterfaceMode : int { kNone = 0, kRiemann = 1, kVolume = 2 };
inline constexpr const char* kInterfaceOptionNames[] = {"none", "riemann", "volume"};
// The hoop terms next to the axis (centre) of the ring and shell forms (-sph_axis_form;
// fluid_rates.hpp, AxisForm).
inline constexpr const char* kAxisFormOptionNames[] = {"compatible", "conservative"};
enum class Integrator : int { kKickDriftKick = 0, kPredictorCorrector = 1 };

// A wall (interface) particle's density in a pair with fluid particle f (-sph_wall_density;
// docs/theory/coupling.md, "The wall density in a pair"): kAcoustic linearises f's EOS about
// f's state, rho_f + (p_w - p_f) / c_f^2 (no EOS call per pair); kEos solves f's EOS for p_w
// by Newton's method.
enum class WallDensity : int { kAcoustic = 0, kEos = 1 };

struct FluidOptions {
  KernelType kernel = KernelType::kCubicSpline;
  DensityMode density = DensityMode::kSummation;
  // Whether -sph_density was given: a scene with a structure (interface particles) otherwise
  // takes continuity, which the wall condition needs.
  bool density_given = false;
  WallDensity wall_density = WallDensity::kAcoustic;
  // Pairs of two materials: the standard terms, or the acoustic Riemann pressure and contact
  // velocity with the standard or the volume-weighted pressure term (-sph_interface;
  // fluid_rates.hpp, PairForm).
  InterfaceMode interface = InterfaceMode::kNone;
  // The axisymmetric and spherical forms' hoop terms within 2h of the axis (-sph_axis_form).
  AxisForm axis_form = AxisForm::kCompatible;
  // The force loop's arithmetic (-sph_precision; fluid_rates.hpp, FluidPrecision).
  FluidPrecision precision = FluidPrecision::kDouble;
  SmoothingLengthMode h_mode = SmoothingLengthMode::kDensity;
  Integrator integrator = Integrator::kKickDriftKick;
  double h_factor = 1.3;  // eta in h = eta (m / rho)^(1/d)
  ViscosityParameters viscosity;
  std::array<double, 3> gravity{0.0, 0.0, 0.0};
  double cfl = 0.3;
  double dt_max = 1e30;
  double dt_min = 1e-15;
  double fixed_dt = 0.0;        // > 0: fixed time step
  double neighbour_skin = 0.2;  // Verlet skin as a fraction of h
  // Absorbing layer along the open sides (docs/theory/sph.md, "Absorbing layer"): width [m]
  // (0 = none) and strength S, the damping rate S c / width at the side.
  double sponge_width = 0.0;
  double sponge_strength =
      2.0;  // measured best with a 6 r0 layer (docs/verification/free_field.md)
  // The pressure outside the open sides [Pa] (0 = vacuum): the particles near an open side feel
  // it through the gauge form of their pressure terms (fluid_rates.hpp, AddOutsidePressure).
  double open_pressure = 0.0;
  // Programmed burn: the burn fraction ramps over this many smoothing lengths of front travel
  // (-charge_burn_ramp; docs/theory/detonation.md).
  double burn_ramp_lengths = 1.5;
  // F = max(F_burn, compression burn fraction), irreversible (-charge_compression_burn).
  bool compression_burn = true;
};

class FluidSolver {
 public:
  // Reads and checks every -sph_* option. Collective on comm.
  PetscErrorCode SetFromOptions(MPI_Comm comm);
  // Uses `options` instead of the database (tests); comm as in SetFromOptions.
  void SetOptions(MPI_Comm comm, const FluidOptions& options);

  // Takes this rank's share of the scene's particles: redistributes them, sets the smoothing
  // lengths h = eta (m/rho)^(1/d), builds ghosts and the neighbour list, evaluates the EOS and
  // the initial rates. `materials` must outlive the solver. Collective.
  PetscErrorCode Setup(const materials::MaterialLibrary* materials, const DomainSpec& domain,
                       Particles&& particles);

  // One step with dt = min(stable dt, max_dt, -sph_dt_max) (or the fixed -sph_dt); fails with
  // PETSC_ERR_NOT_CONVERGED when the state turns unstable. Collective.
  PetscErrorCode Step(double max_dt);

  double time() const { return time_; }
  long step_count() const { return step_count_; }
  double last_dt() const { return last_dt_; }
  Particles& particles() { return particles_; }
  const Particles& particles() const { return particles_; }
  Domain& domain() { return domain_; }
  const Domain& domain() const { return domain_; }
  // Whether the lists hold a pair with a translated ghost in one row only, the other side's sums
  // going back through the ghosts (ListTranslatedPairsOnce): in the planar geometry without
  // -sph_open_pressure (the ring and shell terms and the outside pressure keep both rows).
  bool TranslatedPairsOnce() const {
    return particles_.geometry == Geometry::kPlanar && options_.open_pressure == 0.0;
  }
  const Kernel& kernel() const { return kernel_; }
  const FluidOptions& options() const { return options_; }
  const NeighbourList& neighbour_list() const { return list_; }
  long n_rebuilds() const { return n_rebuilds_; }
  // Compactions of the list to the pairs within (2 + margin) hbar (see EvaluateRates).
  long n_compactions() const { return n_compactions_; }
  // Bytes of the pair loops' working storage kept between steps on this rank (FluidRates).
  std::size_t rate_storage_bytes() const {
    return sizeof(double) * (scratch_.packed_inputs.capacity() + scratch_.packed_sums.capacity());
  }

  // Mass, momentum and energies of the owned particles, summed over ranks. Collective.
  PetscErrorCode ComputeBudget(Budget* global) const;
  // Global total removed through open boundaries so far.
  const Budget& lost_budget() const { return lost_; }
  // Global particle count at the last redistribution.
  long n_global_particles() const { return n_global_; }

  // The stable time step of the current state (the minimum over ranks). Collective.
  PetscErrorCode StableTimeStep(double* dt) const;

  // Every scalar needed to continue bitwise (time, step, dt, lost budget, domain state).
  std::vector<double> SaveState() const;
  // Continues from a SaveState vector and the owned particles (with their stored rates).
  // Collective.
  PetscErrorCode Restore(const materials::MaterialLibrary* materials, const DomainSpec& domain,
                         const std::vector<double>& state, Particles&& owned_particles);
  // The next Step starts by redistributing, rebuilding ghosts and the neighbour list.
  void ForceRebuild() { force_rebuild_ = true; }

  // Coupled runs (docs/theory/coupling.md). `structure_step(dt)` is called by every Step after
  // the drift, before the end-of-step rates are evaluated: it advances the structure by dt (with
  // the forces of the interface particles at the start of the step) and sets the position,
  // velocity and wall acceleration of the owned interface particles to the end-of-step state.
  // Collective.
  using StructureStep = std::function<PetscErrorCode(double dt)>;
  void SetStructureStep(StructureStep structure_step) {
    structure_step_ = std::move(structure_step);
  }
  // Removes the owned interface particles i with remove(i) (a structure's eroded cells); the
  // next evaluation redistributes and rebuilds the lists. Collective.
  PetscErrorCode RemoveInterfaceParticles(const std::function<bool(std::size_t)>& remove);
  // The owned interface particles' own density and sound speed, those of their material at
  // their wall pressure p_w (output: fields.h5, checkpoints, probes; the pairs do not read
  // them). Call before writing or sampling them. Not collective.
  void UpdateInterfaceOutputFields();
  // Whether any rank holds interface particles (ParticleKind::kInterface; fixed at Setup).
  bool has_interface() const { return has_interface_; }
  // The owned particles are ordered fluid first: [0, n_fluid_owned()) fluid, the rest interface.
  std::size_t n_fluid_owned() const { return n_fluid_; }
  // For an owned interface particle i, particles().ax/ay/az[i] hold the force [N] the fluid
  // exerts on it at the last evaluation (not an acceleration).
  // Work of the fluid on the interface particles' own (fictitious) compression so far, summed
  // over ranks: the part of the fluid's energy exchange with the walls that does not reach the
  // structure (docs/theory/coupling.md, "Energy").
  double interface_compression_work() const { return interface_compression_work_; }
  // Fluid particles within the support of a wall particle but behind the surface that separates
  // the wall's sides, at the last evaluation (global): fluid that has crossed a wall wetted on
  // one side (docs/theory/coupling.md, "Leakage"). With walls wetted on both sides: the fluid
  // particles that have crossed an intact wall since the start (global, cumulative).
  long crossed_wall() const { return crossed_wall_; }
  // The walls have fluid on both sides (a plate backed by air or water): fluid pairs that
  // straddle an intact wall are cut at each list build, the short-range wall spring acts on the
  // fluid on its own side only, and crossings are counted as they happen
  // (docs/theory/coupling.md, "A plate wetted on both sides"). Call before the first step.
  void SetWallsWettedOnBothSides() {
    walls_two_sided_ = true;
    force_rebuild_ = true;
  }
  // The fluid-wall pair terms act along the wall particle's normal (normal flux: the force, the
  // relative velocity in the energy, continuity and viscosity terms projected on n_w) instead of
  // the line of centres (docs/theory/coupling.md, "The SPH shell: normal flux").
  void SetWallPairsAlongNormal(bool along_normal) { wall_pairs_along_normal_ = along_normal; }
  bool wall_pairs_along_normal() const { return wall_pairs_along_normal_; }

 private:
  using Rates = FluidRates;  // one evaluation of the right-hand side

  PetscErrorCode ChooseTimeStep(double max_dt, double* dt);
  // The stable step, with the id and position of the particle that sets it. Collective.
  PetscErrorCode StableTimeStepWithParticle(double* dt, long long* id,
                                            std::array<double, 3>* position) const;
  PetscErrorCode StepKickDriftKick(double dt);
  PetscErrorCode StepPredictorCorrector(double dt);
  // Rebuilds or refreshes ghosts and the list, evaluates the EOS (and summation density), and
  // computes the rates into `rates`. Collective.
  PetscErrorCode EvaluateRates(Rates* rates);
  PetscErrorCode UpdateNeighbours();
  // The compaction margin m (in units of hbar): a fraction of the Verlet skin.
  double CompactionMargin() const { return kCompactionMarginFraction * options_.neighbour_skin; }
  static constexpr double kCompactionMarginFraction = 0.125;
  PetscErrorCode Rebuild();
  double GhostWidthLocalBound(double zone) const;
  double GhostWidth(double radius_factor, double h_max) const;  // collective
  // Per-material data of the EOS step (ideal-gas energy check, detonation speeds); checks that
  // every particle with a lighting time has a JWL material. Collective.
  PetscErrorCode SetupMaterials(const materials::MaterialLibrary* materials);
  // p, c of every owned particle from its EOS; p = F p_JWL for explosive particles.
  void ComputeEquationOfState();
  void UpdateSmoothingLengths();
  PetscErrorCode ComputeSummationDensity();  // collective
  // The number-density form is planar only: an error naming the options otherwise.
  PetscErrorCode CheckFormAndGeometry(Geometry geometry) const;
  PairForm PairFormOf() const {
    if (options_.density == DensityMode::kNumber) return PairForm::kVolume;
    if (options_.interface == InterfaceMode::kRiemann) return PairForm::kInterfaceRiemann;
    if (options_.interface == InterfaceMode::kVolume) return PairForm::kInterfaceVolume;
    return PairForm::kStandard;
  }
  void ComputeForces(Rates* rates) const;
  // Advances each particle's viscosity alpha over dt (-sph_av_switch).
  void UpdateViscositySwitch(double dt);
  // The distance of owned particle i from the nearest open side (negative beyond it; infinite
  // without open sides).
  double DistanceToOpenSide(std::size_t i) const;
  // The absorbing layer's damping rate sigma of each owned particle (0 outside the layer).
  void SpongeRates(std::vector<double>* sigma) const;
  // Adds the layer's damping to the rates: dv/dt -= sigma v, drho/dt -= sigma (rho - rho_rest),
  // de/dt -= sigma (e - e_rest).
  void AddSpongeDamping(Rates* rates) const;
  // Books what the layer took over a step of dt (rates at the end of the step) in lost_.
  PetscErrorCode AccountSponge(double dt);
  // The outside pressure (-sph_open_pressure) on the owned particles near an open side; books
  // its momentum and work over a step of dt (the last evaluation's forces) in lost_.
  void AddOpenPressure(Rates* rates) const;
  PetscErrorCode AccountOpenPressure(double dt);
  void StoreRates(const Rates& rates);
  // Collective: stops with the lowest-id unstable particle, reported at `step`.
  PetscErrorCode CheckStability(long step) const;
  // Orders the owned particles fluid first (stable).
  void SortFluidFirst(std::vector<std::int32_t>* order) const;
  // The fluid particles at the front of the owned ones (after SortFluidFirst).
  std::size_t CountFluidFirst() const;
  // Sets has_interface_ and puts the owned particles fluid first. Collective.
  PetscErrorCode PrepareKinds();
  // Moves the pairs with an interface particle out of list_ into interface_list_ (pairs of two
  // interface particles are dropped); with walls wetted on both sides, also cuts the fluid
  // pairs across an intact wall (CutPairsAcrossWalls).
  void SplitInterfacePairs();
  // Drops from list_ the fluid pairs whose segment crosses an intact wall's mid-surface, and
  // updates each owned fluid particle's wall_side (counting crossings of intact walls).
  void CutPairsAcrossWalls();
  // The ranks meet before a coupling phase (the structure step, the wall condition), the wait
  // timed as halo exchange: the coupling stage then times the coupling's own work and exchanges,
  // not the wait for another rank's fluid work. Collective.
  PetscErrorCode MeetBeforeCoupling() const;
  // The wall condition: pressure, density and sound speed of every owned interface particle
  // from the fluid around it, then its ghosts refreshed. Collective.
  PetscErrorCode ComputeWallState();
  // The fluid-interface pair terms into `rates` (both sides; the interface side as a force).
  void AddInterfaceRates(Rates* rates);

  MPI_Comm comm_ = MPI_COMM_NULL;
  FluidOptions options_;
  const materials::MaterialLibrary* materials_ = nullptr;
  std::vector<bool> energy_must_be_positive_;         // per material
  std::vector<double> detonation_speed_;              // per material: D of a JWL material, else 0
  std::vector<double> charge_density_, cj_pressure_;  // per material: rho0 and P_CJ of a JWL
  Domain domain_;
  Particles particles_;
  Kernel kernel_;
  NeighbourList list_;
  // list_ less its pairs beyond (2 + margin) hbar at the last compaction; recompacted when a
  // particle has moved far enough that a dropped pair could have come inside 2 hbar.
  NeighbourList active_list_;
  // owned state at the last compaction
  std::vector<double> compact_x_, compact_y_, compact_z_, compact_h_;
  bool recompact_ = true;
  Rates scratch_;
  std::vector<double> build_x_, build_y_, build_z_, build_h_;  // owned state at the last build
  double time_ = 0.0;
  long step_count_ = 0;
  double last_dt_ = 0.0;
  double rate_time_ = 0.0;  // the time of the state the rates are evaluated at (the burn's t)
  bool force_rebuild_ = true;
  bool first_build_ = true;
  bool in_step_ = false;  // inside Step (a mid-step check reports step_count_ + 1)
  long n_rebuilds_ = 0;
  long n_compactions_ = 0;
  Budget lost_;
  // The acceleration the outside pressure added to each owned particle at the last evaluation.
  mutable std::array<std::vector<double>, 3> open_pressure_acceleration_;
  long n_global_ = 0;
  StructureStep structure_step_;
  bool has_interface_ = false;
  std::size_t n_fluid_ = 0;
  NeighbourList interface_list_;         // fluid-interface pairs of list_ (SplitInterfacePairs)
  NeighbourList active_interface_list_;  // interface_list_ compacted with active_list_
  std::vector<GhostKind> ghost_kinds_;   // of the last rebuild's ghosts (with interface particles)
  double interface_compression_work_ = 0.0;
  long crossed_wall_ = 0;
  bool walls_two_sided_ = false;
  bool wall_pairs_along_normal_ = false;
  long crossings_ = 0;  // this rank's fluid particles seen crossing an intact wall (two-sided)
  double step_compression_power_ = 0.0;  // this rank's, at the last evaluation
  double last_compression_power_ = 0.0;  // global, at the end of the last step
};

}  // namespace undex::sph
