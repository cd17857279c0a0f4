// The plate_charge scene (-scene plate_charge): a JWL charge under a plate in water, the
// contact explosion (docs/theory/coupling.md). The water box and the charge are free_field's
// (-water_*, -charge_*, -sph_dx); the plate is the built-in FEM plate (-fem_*) covering the box's
// upper z side, which is its wetted face; the charge's top lies -charge_standoff below it (0:
// contact), its axis on the box's symmetry walls. A wall on a lower x or y side of the box is a
// symmetry plane through the charge's axis, cutting fluid and plate alike (the plate's edge there
// gets the symmetry conditions); the plate is clamped on its other edges. Behind the plate:
// nothing (-plate_backing void), the open space the plate bulges into and the products vent
// into once cells erode, or air or water (-plate_backing air|water) at the water's ambient
// pressure, wetting the plate's back face.
#include <algorithm>
#include <cmath>
#include <vector>

#include "app/scenes/scene_builders.hpp"
#include "fem/shell_solver.hpp"

namespace undex::scenes {
namespace {

// Fills the box behind the plate (from its back face, the wetted face at z = `face` plus the
// plate's thickness, to the box's top) with the backing fluid on the water's lattice columns,
// in the ambient state of the water: water at its rest state, or air (-air_material,
// -air_density) at the ambient pressure. Ids follow the scene's. Collective.
PetscErrorCode AddBacking(MPI_Comm comm, const materials::MaterialLibrary& materials, int backing,
                          double thickness, const ChargeUnderPlate& under_plate, double face,
                          FluidScene* scene) {
  PetscFunctionBeginUser;
  const double spacing = scene->spacing;
  const sph::DomainSpec& domain = scene->domain;
  PetscCheck(face + thickness + 4.0 * spacing < domain.upper[2], comm, PETSC_ERR_USER_INPUT,
             "-shell_part_plate_thickness = %g is not allowed with -plate_backing %s: the backing "
             "needs a plate thinner than the %g m above it",
             thickness, kPlateBackingNames[backing], domain.upper[2] - face - 4.0 * spacing);
  PetscReal open_pressure = 0.0;
  PetscCall(PetscOptionsGetReal(nullptr, "sph_", "-open_pressure", &open_pressure, nullptr));
  PetscCheck(under_plate.ambient_pressure <= 0.0 || open_pressure > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-plate_backing %s with -water_pressure %g needs -sph_open_pressure (e.g. %g): the "
             "backing would expand into vacuum at the box's open top",
             kPlateBackingNames[backing], under_plate.ambient_pressure,
             under_plate.ambient_pressure);
  int material = under_plate.water_material;
  double density = under_plate.water_density, energy = under_plate.water_energy;
  if (backing == 1) {
    PetscCall(materials.Lookup(comm, "-air_material", under_plate.air_material, &material));
    density = under_plate.air_density;
    energy = materials[material].eos->SpecificEnergy(density, under_plate.ambient_pressure);
  }
  long long n_axis[3];
  double cell[3];
  for (int axis = 0; axis < 2; ++axis) {
    n_axis[axis] = std::max(1LL, std::llround((domain.upper[axis] - domain.lower[axis]) / spacing));
    cell[axis] = (domain.upper[axis] - domain.lower[axis]) / n_axis[axis];
  }
  const double bottom = face + thickness;
  n_axis[2] = static_cast<long long>(std::floor((domain.upper[2] - bottom) / spacing));
  cell[2] = spacing;
  long long largest = -1;
  for (std::int64_t id : scene->particles.id) largest = std::max<long long>(largest, id);
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &largest, 1, MPI_LONG_LONG, MPI_MAX, comm));
  RankShare share;
  PetscCall(GetRankShare(comm, &share));
  const long long n_total = n_axis[0] * n_axis[1] * n_axis[2];
  for (long long k = 0; k < n_total; ++k) {
    if (!share.Owns(k)) continue;
    const long long index[3] = {k % n_axis[0], (k / n_axis[0]) % n_axis[1],
                                k / (n_axis[0] * n_axis[1])};
    ParticleState state;
    state.x = domain.lower[0] + (index[0] + 0.5) * cell[0];
    state.y = domain.lower[1] + (index[1] + 0.5) * cell[1];
    state.z = bottom + (index[2] + 0.5) * cell[2];
    state.density = density;
    state.mass = density * cell[0] * cell[1] * cell[2];
    state.energy = energy;
    state.spacing = spacing;
    state.material = material;
    state.id = largest + 1 + k;
    AppendParticle(state, &scene->particles);
  }
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode ReadPlateBacking(MPI_Comm comm, PetscInt* backing, double* thickness) {
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "plate_", "Plate (plate_charge, plate_wave scenes)", nullptr);
  PetscCall(PetscOptionsEList("-backing", "What is behind the plate: void, air or water", nullptr,
                              kPlateBackingNames, 3, kPlateBackingNames[*backing], backing,
                              nullptr));
  PetscOptionsEnd();
  PetscReal value = fem::ShellPart{}.thickness;
  if (*backing != 0)
    PetscCall(
        PetscOptionsGetReal(nullptr, nullptr, "-shell_part_plate_thickness", &value, nullptr));
  PetscCheck(std::isfinite(value) && value > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-shell_part_plate_thickness = %g is not allowed: must be > 0", value);
  *thickness = value;
  PetscFunctionReturn(0);
}

PetscErrorCode CreatePlateCharge(MPI_Comm comm, const materials::MaterialLibrary& materials,
                                 FluidScene* scene) {
  PetscReal standoff = 0.0;
  PetscInt backing = 0;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "charge_", "Charge under the plate (plate_charge scene)", nullptr);
  PetscCall(PetscOptionsReal("-standoff",
                             "Distance from the charge's top to the plate's wetted face [m] (0: "
                             "contact)",
                             nullptr, standoff, &standoff, nullptr));
  PetscOptionsEnd();
  double thickness = 0.0;
  PetscCall(ReadPlateBacking(comm, &backing, &thickness));
  PetscBool help = PETSC_FALSE;
  PetscCall(PetscOptionsHasHelp(nullptr, &help));
  if (help) {
    PetscCall(CreateFreeField(comm, materials, scene));
    PetscFunctionReturn(0);
  }
  PetscCheck(std::isfinite(standoff) && standoff >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-charge_standoff = %g is not allowed: must be >= 0 (m; 0 is contact)", standoff);
  ChargeUnderPlate under_plate;
  under_plate.standoff = standoff;
  PetscCall(CreateFreeField(comm, materials, scene, &under_plate));

  sph::DomainSpec& domain = scene->domain;
  FluidScene::StructureReference structure;
  structure.plate.size[0] = domain.upper[0] - domain.lower[0];
  structure.plate.size[1] = domain.upper[1] - domain.lower[1];
  structure.plate.cells[0] = structure.plate.cells[1] = 0;  // -shell_plate_cells
  structure.plate.origin[0] = domain.lower[0];
  structure.plate.origin[1] = domain.lower[1];
  structure.plate.origin[2] = domain.upper[2];
  const char* const edges[2][2] = {{"edge_xmin", "edge_xmax"}, {"edge_ymin", "edge_ymax"}};
  std::array<double, 3> axis_point = {0.5 * (domain.lower[0] + domain.upper[0]),
                                      0.5 * (domain.lower[1] + domain.upper[1]), domain.upper[2]};
  for (int axis = 0; axis < 2; ++axis) {
    for (int side = 0; side < 2; ++side) {
      const bool symmetry = domain.boundary[axis][side] == sph::BoundaryKind::kWall;
      // symmetry: the mirror plane's normal displacement and the rotations that would tilt the
      // plate across it (as -shell_bc_<edge> symmetry); otherwise clamped.
      std::array<bool, 6> fixed = {true, true, true, true, true, true};
      if (symmetry) {
        fixed = {axis == 0, axis == 1, false, axis == 1, axis == 0, true};
        axis_point[axis] = side == 0 ? domain.lower[axis] : domain.upper[axis];
        ++structure.symmetry_planes;
        structure.mirrored_axes[axis] = true;
      }
      structure.fixed_dofs.push_back({edges[axis][side], fixed});
    }
  }
  // (a backing fluid wets the back face too)
  structure.wetted_sides = backing == 0 ? std::vector<int>{-1} : std::vector<int>{-1, 1};
  structure.monitor_point = axis_point;
  structure.accepts_mesh = true;
  structure.material = under_plate.water_material;
  structure.rest_density = under_plate.water_density;
  structure.rest_energy = under_plate.water_energy;
  scene->structure = structure;
  // Above the wetted face: the plate, its interface layers and the space it bulges into (half
  // the plate's larger side, at least 20 particle spacings), empty or filled with the backing.
  const double room = std::max(0.5 * std::max(structure.plate.size[0], structure.plate.size[1]),
                               20.0 * scene->spacing);
  const double face = domain.upper[2];
  domain.upper[2] += room;
  domain.boundary[2][1] = sph::BoundaryKind::kOpen;
  // (the bisection cuts across the plate, so that every rank holds a part of its interface)
  domain.cut_axes = {true, true, false};
  if (backing != 0)
    PetscCall(AddBacking(comm, materials, backing, thickness, under_plate, face, scene));
  PetscFunctionReturn(0);
}

}  // namespace undex::scenes
