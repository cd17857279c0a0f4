// Fluid scenes built from options (-scene shock_tube|blast|periodic_box|...): the initial
// particles, the domain and its boundaries, and the scene's default end time.
#pragma once
#include <petscsys.h>

#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "analytic/exact_riemann.hpp"
#include "fem/shell_mesh.hpp"
#include "materials/material_library.hpp"
#include "sph/domain.hpp"
#include "sph/particles.hpp"

namespace undex {

struct FluidScene {
  std::string name;
  sph::DomainSpec domain;
  sph::Particles particles;  // this rank's share of the initial particles (any split)
  double end_time = 0.0;     // the scene's default end time (-end_time overrides)
  double spacing = 0.0;      // initial particle spacing, for defaults and reports
  // A 1D Riemann problem with an exact solution (shock_tube with ideal or stiffened gases): the
  // driver reports the L1 density error against it.
  struct RiemannReference {
    analytic::RiemannProblem problem;
    double x0 = 0.0;                // initial discontinuity
    double window[2] = {0.0, 0.0};  // the error is measured over window[0] < x < window[1]
  };
  std::optional<RiemannReference> riemann;
  // A spherical JWL charge in water (free_field in 3D, axisymmetric or spherical): the driver
  // sets each probe's peak pressure and decay constant beside Cole's law for a TNT charge of
  // this mass (analytic/cole.hpp).
  struct ColeReference {
    double charge_mass = 0.0;    // [kg], the whole charge (also when a symmetric part is run)
    double charge_radius = 0.0;  // [m]
    double center[3] = {0.0, 0.0, 0.0};
  };
  std::optional<ColeReference> cole;
  // A structure in the fluid (plate_wave, plate_charge; docs/theory/coupling.md): the built-in
  // plate the scene places, with `plate.origin` the corner of its wetted face (the run puts the
  // mid-surface half the thickness behind it; cell counts of 0 leave -shell_plate_cells and
  // -shell_plate_elements to the user), the boundary conditions the scene needs, the sides the
  // fluid wets
  // (+1 along the plate normal u x v, -1 against it) and the fluid that faces it. The other
  // -fem_* options (thickness, material, ...) are the shell's own.
  struct StructureReference {
    fem::PlateSpec plate;
    std::vector<std::pair<std::string, std::array<bool, 6>>> fixed_dofs;
    std::vector<int> wetted_sides;
    // The point on the wetted face whose deflection is the plate's centre deflection (the
    // charge's axis; default: the plate's centre), and the symmetry planes that cut the plate
    // (the whole plate is 2^n times the modelled part).
    std::optional<std::array<double, 3>> monitor_point;
    int symmetry_planes = 0;
    std::array<bool, 2> mirrored_axes{false, false};  // a symmetry plane normal to u / to v
    int material = 0;
    double rest_density = 0.0, rest_energy = 0.0;
    // Whether a Gmsh plate (-shell_mesh) may replace the built-in one: the mesh then lies on the
    // plate's plane (its mid-surface half the thickness behind the wetted face), its boundary
    // sets held by the user's -shell_bc_<set>.
    bool accepts_mesh = false;
  };
  std::optional<StructureReference> structure;
  // Taylor's plate (plate_wave): a plane wave p = P exp(-t / theta) arriving at the plate at
  // `arrival_time`, in water of density rho and sound speed c (analytic/taylor_plate.hpp).
  struct TaylorReference {
    double peak_pressure = 0.0, decay_time = 0.0;
    double density = 0.0, sound_speed = 0.0;
    double arrival_time = 0.0;
    // The impedance behind the plate (a water backing: rho c; void: 0): the plate is then
    // damped by rho c + this (Taylor's v(t) with psi = (rho c + backing) theta / m).
    double backing_impedance = 0.0;
  };
  std::optional<TaylorReference> taylor;
  // A plane shock onto the plate (plate_wave -wave_shape step): the incident shock of
  // overpressure P on ambient water at p0, the exact reflected state at rest against a rigid wall
  // (analytic/reflected_shock.hpp), the shock's arrival at the wall, and the window of the run
  // over which the mean wall pressure is compared with the reflected pressure.
  struct ReflectionReference {
    double ambient_pressure = 0.0, incident_pressure = 0.0;
    double incident_density = 0.0, incident_velocity = 0.0, incident_shock_speed = 0.0;
    double reflected_pressure = 0.0, reflected_density = 0.0, reflected_shock_speed = 0.0;
    double arrival_time = 0.0, plateau_start = 0.0, plateau_end = 0.0;
  };
  std::optional<ReflectionReference> reflection;
};

const std::vector<std::string>& FluidSceneNames();

// Reads the scene's options (-shock_tube_*, -blast_*, -box_*, ...) and builds it. Collective.
PetscErrorCode CreateFluidScene(MPI_Comm comm, const std::string& scene_name,
                                const materials::MaterialLibrary& materials, FluidScene* scene);

}  // namespace undex
