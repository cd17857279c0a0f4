// The plate_wave scene (-scene plate_wave): Taylor's problem. A plane exponential wave
// p = P exp(-t / theta) travels up a water column onto a plate backed by nothing (void, the
// "air-backed" plate of the theory). The column is quasi-1D: a few particles across, between
// symmetry planes, so the plate moves as a piston; its wetted face is the plane z = 0, the
// water below it, open at the bottom (the wave's tail leaves there, with its momentum booked). The
// wave starts inside the water with its front -wave_standoff below the plate, each particle in the
// acoustic state of the incident wave (p, u = p / (rho0 c0), rho from the EOS at the rest energy).
// -wave_shape step starts a strong wave instead: a plane shock of overpressure P, the water behind
// it in the Rankine-Hugoniot state of the same EOS (analytic/reflected_shock.hpp), whose
// reflection off a rigid wall is compared with the exact reflected shock.
#include <algorithm>
#include <cmath>
#include <vector>

#include "analytic/reflected_shock.hpp"
#include "app/scenes/scene_builders.hpp"
#include "materials/density_at_pressure.hpp"

namespace undex::scenes {
namespace {

// The smallest particle spacing the scene accepts: below it the placed plate degenerates.
constexpr double kSmallestSpacing = 1e-9;

const char* const kWaveShapeNames[] = {"exponential", "step"};
enum class WaveShape { kExponential, kStep };

// The step wave's reflection is measured from when the reflected shock stands this many particle
// spacings off the wall until it stands this many more: the wall's start-up oscillation (about
// 0.6% of the reflected pressure over the first 50 spacings at 1 GPa) has decayed by then.
constexpr double kPlateauStartSpacings = 50.0;
constexpr double kPlateauSpacings = 50.0;

}  // namespace

PetscErrorCode CreatePlateWave(MPI_Comm comm, const materials::MaterialLibrary& materials,
                               FluidScene* scene) {
  PetscReal peak_pressure = 1e7, decay_time = 1e-4, spacing = 0.0, length = 0.0, standoff = -1.0;
  PetscInt across = 4, shape_index = 0;
  PetscBool standoff_set = PETSC_FALSE;
  char water_material[64] = "water";
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "wave_", "Plane wave onto a plate (plate_wave scene)", nullptr);
  PetscCall(PetscOptionsReal("-peak_pressure", "Peak pressure P of the incident wave [Pa]", nullptr,
                             peak_pressure, &peak_pressure, nullptr));
  PetscCall(PetscOptionsEList(
      "-shape",
      "Incident wave: exponential (P exp(-t / theta), set up acoustically) "
      "or step (a plane shock of overpressure P, the water behind it on the "
      "EOS's Hugoniot, for the exact reflected shock)",
      nullptr, kWaveShapeNames, 2, kWaveShapeNames[shape_index], &shape_index, nullptr));
  PetscCall(PetscOptionsReal("-decay_time",
                             "Decay time theta of the incident wave [s] (step: sets only the "
                             "default -sph_dx)",
                             nullptr, decay_time, &decay_time, nullptr));
  PetscCall(PetscOptionsReal("-standoff",
                             "Distance of the wave front below the plate at t = 0 [m] "
                             "(default: 4 particle spacings)",
                             nullptr, standoff, &standoff, &standoff_set));
  PetscCall(PetscOptionsReal("-column_length",
                             "Length of the water column [m] (default: 5 c theta, which holds the "
                             "wave down to exp(-5) of its peak; step: long enough that the "
                             "rarefaction from the open end reaches the wall after the run)",
                             nullptr, length, &length, nullptr));
  PetscCall(PetscOptionsInt("-column_particles",
                            "Particles across the column (each way, between symmetry planes)",
                            nullptr, across, &across, nullptr));
  PetscCall(PetscOptionsString("-material", "Water material", nullptr, water_material,
                               water_material, sizeof(water_material), nullptr));
  PetscOptionsEnd();
  PetscInt backing = 0;
  double thickness = 0.0;
  PetscCall(ReadPlateBacking(comm, &backing, &thickness));
  PetscCheck(backing != 1, comm, PETSC_ERR_USER_INPUT,
             "-plate_backing air is not allowed in scene plate_wave: void or water");
  PetscOptionsBegin(comm, "sph_", "SPH lattice (plate_wave scene)", nullptr);
  PetscCall(PetscOptionsReal("-dx", "Particle spacing [m] (default: c theta / 20)", nullptr,
                             spacing, &spacing, nullptr));
  PetscOptionsEnd();
  PetscCheck(std::isfinite(peak_pressure) && peak_pressure > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-wave_peak_pressure = %g is not allowed: must be > 0 (Pa)", peak_pressure);
  PetscCheck(std::isfinite(decay_time) && decay_time > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-wave_decay_time = %g is not allowed: must be > 0 (s)", decay_time);
  PetscCheck(across >= 1 && across <= 64, comm, PETSC_ERR_USER_INPUT,
             "-wave_column_particles = %d is not allowed: must be in 1..64", (int)across);
  int water = -1;
  PetscCall(materials.Lookup(comm, "-wave_material", water_material, &water));
  const materials::EquationOfState& eos = *materials[water].eos;
  const double rho0 = 1000.0;
  // The water at rest: rho0 and the energy of p = 0 (its pressure p0 is then that of the EOS at
  // rest, the cavitation pressure where it has one); the wave is an overpressure on it.
  const double rest_energy = eos.SpecificEnergy(rho0, 0.0);
  double p0 = 0.0, c0 = 0.0;
  eos.Evaluate(rho0, rest_energy, &p0, &c0);
  const auto shape = static_cast<WaveShape>(shape_index);
  const double wave_length = c0 * decay_time;
  if (spacing <= 0.0) spacing = wave_length / 20.0;
  if (length <= 0.0 && shape == WaveShape::kExponential) length = 5.0 * wave_length;
  PetscCheck(!standoff_set || (std::isfinite(standoff) && standoff >= 0.0), comm,
             PETSC_ERR_USER_INPUT, "-wave_standoff = %g is not allowed: must be >= 0 (m)",
             standoff);
  if (!standoff_set) standoff = 4.0 * spacing;
  PetscCheck(std::isfinite(spacing) && spacing >= kSmallestSpacing, comm, PETSC_ERR_USER_INPUT,
             "-sph_dx = %g is not allowed: must be finite and >= %g m (by default c theta / 20, "
             "from -wave_decay_time = %g)",
             spacing, kSmallestSpacing, decay_time);
  // The step: rest water from the plate down to the front (whole layers of -sph_dx), the shocked
  // state 1 below it; the shock reaches the plate at n dx / U_s, the exact reflected state 2 is
  // at rest against a rigid wall.
  const std::int64_t rest_layers = static_cast<std::int64_t>(std::lround(standoff / spacing));
  analytic::IncidentShock incident;
  if (shape == WaveShape::kStep) {
    const analytic::FluidState rest{rho0, 0.0, p0, rest_energy};
    analytic::ReflectedShock reflected;
    const bool solved = analytic::SolveShockIntoRest(eos, rest, p0 + peak_pressure, &incident) &&
                        analytic::SolveWallReflection(eos, incident.behind, &reflected);
    PetscCheck(solved, comm, PETSC_ERR_USER_INPUT,
               "-wave_peak_pressure = %g is not allowed with -wave_shape step: the EOS of "
               "-wave_material %s has no shock to it from rest",
               peak_pressure, water_material);
    FluidScene::ReflectionReference reference;
    reference.ambient_pressure = p0;
    reference.incident_pressure = peak_pressure;
    reference.incident_density = incident.behind.density;
    reference.incident_velocity = incident.behind.velocity;
    reference.incident_shock_speed = incident.shock_speed;
    reference.reflected_pressure = reflected.behind.pressure;
    reference.reflected_density = reflected.behind.density;
    reference.reflected_shock_speed = reflected.shock_speed;
    reference.arrival_time = rest_layers * spacing / incident.shock_speed;
    reference.plateau_start =
        reference.arrival_time + kPlateauStartSpacings * spacing / reflected.shock_speed;
    reference.plateau_end =
        reference.plateau_start + kPlateauSpacings * spacing / reflected.shock_speed;
    // The open end below releases the shocked column: a rarefaction runs up at u_1 + c_1, then
    // c_2 behind the reflected shock; the column holds it off the wall until the plateau's end.
    double pressure = 0.0, c1 = 0.0, c2 = 0.0;
    eos.Evaluate(incident.behind.density, incident.behind.specific_energy, &pressure, &c1);
    eos.Evaluate(reflected.behind.density, reflected.behind.specific_energy, &pressure, &c2);
    const double shortest =
        std::max(incident.behind.velocity + c1, c2) * reference.plateau_end + 4.0 * spacing;
    if (length <= 0.0) length = shortest;
    PetscCheck(!(length < shortest), comm, PETSC_ERR_USER_INPUT,
               "-wave_column_length = %g is not allowed with -wave_shape step: must be at least "
               "%g m, so that the rarefaction from the open end reaches the plate after the run",
               length, shortest);
    scene->reflection = reference;
  }
  PetscCheck(
      std::isfinite(length) && length > 0.0 && length / spacing <= 1e6, comm, PETSC_ERR_USER_INPUT,
      "-wave_column_length = %g is not allowed: must be > 0 and at most 1e6 -sph_dx", length);
  PetscCheck(standoff < length, comm, PETSC_ERR_USER_INPUT,
             "-wave_standoff = %g is not allowed: must be below the column length %g "
             "(-wave_column_length)",
             standoff, length);

  const double width = across * spacing;
  const auto n_z = static_cast<std::int64_t>(std::lround(length / spacing));
  const double front = -standoff;
  const double mass = rho0 * spacing * spacing * spacing;
  RankShare share;
  PetscCall(GetRankShare(comm, &share));
  scene->particles.dim = 3;
  std::int64_t id = 0;
  // One layer of across^2 particles at height z.
  auto append_layer = [&](double z, double velocity, double density, double energy,
                          double layer_spacing) {
    for (std::int64_t j = 0; j < across; ++j) {
      for (std::int64_t i = 0; i < across; ++i, ++id) {
        if (!share.Owns(id)) continue;
        ParticleState state;
        state.x = (i + 0.5) * spacing, state.y = (j + 0.5) * spacing, state.z = z;
        state.vz = velocity;
        state.mass = mass;
        state.density = density;
        state.energy = energy;
        state.spacing = layer_spacing;
        state.material = water;
        state.id = id;
        AppendParticle(state, &scene->particles);
      }
    }
  };
  if (shape == WaveShape::kExponential) {
    double compressed_sound_speed = 0.0;  // (not needed: the wave is given by its pressure)
    for (std::int64_t k = 0; k < n_z; ++k) {
      const double z = -(k + 0.5) * spacing;
      // The incident wave at t = 0: p(z) = P exp((z - front) / (c0 theta)) behind its front.
      const double pressure =
          z <= front ? peak_pressure * std::exp((z - front) / wave_length) : 0.0;
      const double density =
          pressure > 0.0 ? materials::DensityAtPressure(eos, p0 + pressure, rho0, rest_energy,
                                                        1e-14, 50, &compressed_sound_speed)
                         : rho0;
      // The lattice volume at rest, compressed with the wave: m = rho0 dx^3 fixed.
      append_layer(z, pressure / (rho0 * c0), density, rest_energy, spacing);
    }
  } else {
    for (std::int64_t k = 0; k < rest_layers; ++k)
      append_layer(-(k + 0.5) * spacing, 0.0, rho0, rest_energy, spacing);
    // Behind the shock each rest layer is compressed along z to dx rho0 / rho1 (m = rho0 dx^3,
    // so the lattice carries the shocked density); its spacing for h is (m / rho1)^(1/3).
    const analytic::FluidState& shocked = incident.behind;
    const double layer_height = spacing * rho0 / shocked.density;
    const double top = -rest_layers * spacing;
    const auto shocked_layers =
        static_cast<std::int64_t>(std::lround((length + top) / layer_height));
    for (std::int64_t k = 0; k < shocked_layers; ++k)
      append_layer(top - (k + 0.5) * layer_height, shocked.velocity, shocked.density,
                   shocked.specific_energy, std::cbrt(mass / shocked.density));
  }
  // The plate's peak comes within theta ln(psi) / (psi - 1) of the arrival: 1.4 theta at psi =
  // 0.5; the run covers the arrival and 3 theta.
  scene->end_time =
      shape == WaveShape::kStep ? scene->reflection->plateau_end : standoff / c0 + 3.0 * decay_time;
  // A water backing: a column at rest behind the plate (from its back face at z = thickness),
  // long enough that the transmitted wave does not reach its open top by the end.
  double top = 12.0 * spacing;
  if (backing == 2) {
    const auto n_back = static_cast<std::int64_t>(std::ceil(c0 * scene->end_time / spacing)) + 4;
    for (std::int64_t k = 0; k < n_back; ++k)
      append_layer(thickness + (k + 0.5) * spacing, 0.0, rho0, rest_energy, spacing);
    top = thickness + n_back * spacing;
  }
  scene->domain.dim = 3;
  scene->domain.box_options = "-wave_column_particles, -sph_dx";
  scene->domain.lower = {0.0, 0.0, -length};
  scene->domain.upper = {width, width, top};
  scene->domain.boundary[0] = {sph::BoundaryKind::kSymmetry, sph::BoundaryKind::kSymmetry};
  scene->domain.boundary[1] = {sph::BoundaryKind::kSymmetry, sph::BoundaryKind::kSymmetry};
  scene->domain.boundary[2] = {sph::BoundaryKind::kOpen, sph::BoundaryKind::kOpen};
  scene->spacing = spacing;

  FluidScene::StructureReference structure;
  structure.plate.size[0] = structure.plate.size[1] = width;
  // One cell: the plate moves as a piston, and its stable step is that of the column's width
  // rather than of one particle spacing (a thick plate on cells of dx, t / dx up to 20 at psi =
  // 0.5, is outside the shell element's range).
  structure.plate.cells[0] = structure.plate.cells[1] = 1;
  structure.plate.origin[0] = structure.plate.origin[1] = structure.plate.origin[2] = 0.0;
  // A piston: every edge keeps its in-plane position and rotations; u_z is free.
  for (const char* edge : {"edge_xmin", "edge_xmax", "edge_ymin", "edge_ymax"})
    structure.fixed_dofs.push_back({edge, {true, true, false, true, true, true}});
  structure.wetted_sides = backing == 0 ? std::vector<int>{-1} : std::vector<int>{-1, 1};
  structure.material = water;
  structure.rest_density = rho0;
  structure.rest_energy = rest_energy;
  scene->structure = structure;
  if (shape == WaveShape::kExponential)
    scene->taylor = FluidScene::TaylorReference{
        peak_pressure, decay_time, rho0, c0, standoff / c0, backing == 2 ? rho0 * c0 : 0.0};
  PetscFunctionReturn(0);
}

}  // namespace undex::scenes
