// The blast-wave scene (-scene blast): a uniform gas on a square/cubic lattice with energy
// deposited in the particles within -blast_radius (in units of the spacing dx) of the centre,
// in 1, 2 or 3 D. The default (a small 3D point blast, Sedov-Taylor like) is undex's default
// scene.
#include <cmath>

#include "app/scenes/scene_builders.hpp"

namespace undex::scenes {

PetscErrorCode CreateBlast(MPI_Comm comm, const materials::MaterialLibrary& materials,
                           FluidScene* scene) {
  PetscInt dim = 3, n = 24, boundary = 0;
  PetscReal box = 1.0, density = 1.0, pressure = 1e-5, energy = 1.0, radius = 2.0;
  char material[64] = "air";
  const char* const boundary_names[] = {"wall", "open"};
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "blast_", "Blast-wave scene", nullptr);
  PetscCall(PetscOptionsInt("-dim", "Dimension 1, 2 or 3", nullptr, dim, &dim, nullptr));
  PetscCall(PetscOptionsInt("-n", "Particles per side of the lattice", nullptr, n, &n, nullptr));
  PetscCall(PetscOptionsReal("-box", "Side length of the box, centred on the origin [m]", nullptr,
                             box, &box, nullptr));
  PetscCall(PetscOptionsString("-material", "Material of the gas", nullptr, material, material,
                               sizeof(material), nullptr));
  PetscCall(PetscOptionsReal("-density", "Ambient density [kg/m^3]", nullptr, density, &density,
                             nullptr));
  PetscCall(PetscOptionsReal("-pressure", "Ambient pressure [Pa]", nullptr, pressure, &pressure,
                             nullptr));
  PetscCall(PetscOptionsReal("-energy",
                             "Deposited energy [J; J/m in 2D, J/m^2 in 1D], shared by mass among "
                             "the particles within -blast_radius",
                             nullptr, energy, &energy, nullptr));
  PetscCall(PetscOptionsReal("-radius", "Radius of the deposit, in units of the spacing dx",
                             nullptr, radius, &radius, nullptr));
  PetscCall(PetscOptionsEList("-boundary", "Boundary on every side", nullptr, boundary_names, 2,
                              boundary_names[boundary], &boundary, nullptr));
  PetscOptionsEnd();
  PetscCheck(dim >= 1 && dim <= 3, comm, PETSC_ERR_USER_INPUT,
             "-blast_dim = %d is not allowed: must be 1, 2 or 3", static_cast<int>(dim));
  PetscCheck(n > 0, comm, PETSC_ERR_USER_INPUT, "-blast_n = %d is not allowed: must be > 0",
             static_cast<int>(n));
  PetscCheck(box > 0.0, comm, PETSC_ERR_USER_INPUT, "-blast_box = %g is not allowed: must be > 0",
             box);
  PetscCheck(density > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-blast_density = %g is not allowed: must be > 0", density);
  PetscCheck(pressure >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-blast_pressure = %g is not allowed: must be >= 0", pressure);
  PetscCheck(energy >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-blast_energy = %g is not allowed: must be >= 0", energy);
  PetscCheck(radius > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-blast_radius = %g is not allowed: must be > 0 (in units of the spacing)", radius);
  int material_id = -1;
  PetscCall(materials.Lookup(comm, "-blast_material", material, &material_id));

  const double spacing = box / n, lower = -0.5 * box;
  const double mass = density * std::pow(spacing, dim);
  const double ambient_energy = materials[material_id].eos->SpecificEnergy(density, pressure);
  const double deposit_radius = radius * spacing;
  const std::int64_t n_total = static_cast<std::int64_t>(n) * (dim > 1 ? n : 1) * (dim > 2 ? n : 1);
  auto position = [&](std::int64_t k, double* x) {
    const std::int64_t index[3] = {k % n, (k / n) % n, k / (static_cast<std::int64_t>(n) * n)};
    for (int axis = 0; axis < 3; ++axis) {
      x[axis] = axis < dim ? lower + (index[axis] + 0.5) * spacing : 0.0;
    }
  };
  // Every rank counts the deposit particles of the whole lattice (a cheap closed-form test), so
  // the energy share does not depend on the number of ranks.
  std::int64_t n_deposit = 0;
  for (std::int64_t k = 0; k < n_total; ++k) {
    double x[3];
    position(k, x);
    if (x[0] * x[0] + x[1] * x[1] + x[2] * x[2] < deposit_radius * deposit_radius) ++n_deposit;
  }
  PetscCheck(
      n_deposit > 0, comm, PETSC_ERR_USER_INPUT,
      "-blast_radius = %g is not allowed with -blast_box = %g and -blast_n = %d: no particle "
      "lies within %g dx of the centre",
      radius, box, (int)n, radius);
  const double deposit_energy = energy / (n_deposit * mass);
  RankShare share;
  PetscCall(GetRankShare(comm, &share));
  scene->particles.dim = static_cast<int>(dim);
  for (std::int64_t k = 0; k < n_total; ++k) {
    if (!share.Owns(k)) continue;
    ParticleState state;
    double x[3];
    position(k, x);
    state.x = x[0], state.y = x[1], state.z = x[2];
    state.mass = mass;
    state.density = density;
    state.energy = ambient_energy;
    if (x[0] * x[0] + x[1] * x[1] + x[2] * x[2] < deposit_radius * deposit_radius) {
      state.energy += deposit_energy;
    }
    state.spacing = spacing;
    state.material = material_id;
    state.id = k;
    AppendParticle(state, &scene->particles);
  }
  scene->domain.dim = static_cast<int>(dim);
  scene->domain.box_options = "-blast_n, -blast_box";
  const sph::BoundaryKind side =
      boundary == 0 ? sph::BoundaryKind::kWall : sph::BoundaryKind::kOpen;
  for (int axis = 0; axis < 3; ++axis) {
    scene->domain.lower[axis] = lower;
    scene->domain.upper[axis] = -lower;
    scene->domain.boundary[axis] = {axis < dim ? side : sph::BoundaryKind::kOpen,
                                    axis < dim ? side : sph::BoundaryKind::kOpen};
  }
  scene->end_time = 0.05;
  scene->spacing = spacing;
  PetscFunctionReturn(0);
}

}  // namespace undex::scenes
