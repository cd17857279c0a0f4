// The periodic box scene (-scene periodic_box): a uniform gas on a simple-cubic (square, line)
// lattice, periodic on every side, at rest or with a sinusoidal velocity perturbation
// v_k = A c sin(2 pi x_k / L) along each axis. Used by the conservation test and the benchmark.
#include <cmath>

#include "app/scenes/scene_builders.hpp"
#include "sph/kernels.hpp"

namespace undex::scenes {

PetscErrorCode CreatePeriodicBox(MPI_Comm comm, const materials::MaterialLibrary& materials,
                                 FluidScene* scene) {
  PetscInt dim = 3, n = 16;
  PetscReal length = 1.0, density = 1.0, pressure = 1.0, perturbation = 0.0;
  char material[64] = "air";
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "box_", "Periodic box scene", nullptr);
  PetscCall(PetscOptionsInt("-dim", "Dimension 1, 2 or 3", nullptr, dim, &dim, nullptr));
  PetscCall(PetscOptionsInt("-n", "Particles per side", nullptr, n, &n, nullptr));
  PetscCall(
      PetscOptionsReal("-length", "Side length of the box [m]", nullptr, length, &length, nullptr));
  PetscCall(PetscOptionsString("-material", "Material of the gas", nullptr, material, material,
                               sizeof(material), nullptr));
  PetscCall(PetscOptionsReal("-density", "Density [kg/m^3]", nullptr, density, &density, nullptr));
  PetscCall(PetscOptionsReal("-pressure", "Pressure [Pa]", nullptr, pressure, &pressure, nullptr));
  PetscCall(PetscOptionsReal("-perturbation",
                             "Amplitude A of the velocity perturbation, in units of the sound "
                             "speed (0 = at rest)",
                             nullptr, perturbation, &perturbation, nullptr));
  PetscOptionsEnd();
  PetscCheck(dim >= 1 && dim <= 3, comm, PETSC_ERR_USER_INPUT,
             "-box_dim = %d is not allowed: must be 1, 2 or 3", static_cast<int>(dim));
  PetscCheck(n > 0, comm, PETSC_ERR_USER_INPUT, "-box_n = %d is not allowed: must be > 0",
             static_cast<int>(n));
  PetscCheck(length > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-box_length = %g is not allowed: must be > 0", length);
  PetscCheck(density > 0.0, comm, PETSC_ERR_USER_INPUT,
             "-box_density = %g is not allowed: must be > 0", density);
  PetscCheck(pressure >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "-box_pressure = %g is not allowed: must be >= 0", pressure);
  int material_id = -1;
  PetscCall(materials.Lookup(comm, "-box_material", material, &material_id));

  const double spacing = length / n;
  const double mass = density * std::pow(spacing, dim);
  const double energy = materials[material_id].eos->SpecificEnergy(density, pressure);
  double sound_speed = 0.0, check_pressure = 0.0;
  materials[material_id].eos->Evaluate(density, energy, &check_pressure, &sound_speed);
  const double amplitude = perturbation * sound_speed;
  const std::int64_t n_total = static_cast<std::int64_t>(n) * (dim > 1 ? n : 1) * (dim > 2 ? n : 1);
  RankShare share;
  PetscCall(GetRankShare(comm, &share));
  scene->particles.dim = static_cast<int>(dim);
  for (std::int64_t k = 0; k < n_total; ++k) {
    if (!share.Owns(k)) continue;
    const std::int64_t index[3] = {k % n, (k / n) % n, k / (static_cast<std::int64_t>(n) * n)};
    double x[3] = {0, 0, 0}, v[3] = {0, 0, 0};
    for (int axis = 0; axis < dim; ++axis) {
      x[axis] = (index[axis] + 0.5) * spacing;
      v[axis] = amplitude * std::sin(2.0 * sph::kPi * x[axis] / length);
    }
    ParticleState state;
    state.x = x[0], state.y = x[1], state.z = x[2];
    state.vx = v[0], state.vy = v[1], state.vz = v[2];
    state.mass = mass;
    state.density = density;
    state.energy = energy;
    state.spacing = spacing;
    state.material = material_id;
    state.id = k;
    AppendParticle(state, &scene->particles);
  }
  scene->domain.dim = static_cast<int>(dim);
  scene->domain.box_options = "-box_n, -box_length";
  for (int axis = 0; axis < 3; ++axis) {
    scene->domain.lower[axis] = 0.0;
    scene->domain.upper[axis] = length;
    const sph::BoundaryKind kind =
        axis < dim ? sph::BoundaryKind::kPeriodic : sph::BoundaryKind::kOpen;
    scene->domain.boundary[axis] = {kind, kind};
  }
  scene->end_time = 0.1;
  scene->spacing = spacing;
  PetscFunctionReturn(0);
}

}  // namespace undex::scenes
