// The 1D shock tube scene (-scene shock_tube): two uniform states (rho, u, p) meeting at x0,
// equal-mass particles (the right spacing follows from the density ratio), walls or open ends.
// Defaults are Sod's problem (Sod 1978, J. Comput. Phys. 27).
#include <cmath>

#include "app/scenes/scene_builders.hpp"
#include "materials/ideal_gas.hpp"
#include "materials/stiffened_gas.hpp"

namespace undex::scenes {
namespace {

// The exact Riemann solver's gas law of an ideal or stiffened gas; false for other EOS types.
bool GasLawOf(const materials::EquationOfState& eos, analytic::GasLaw* gas) {
  if (const auto* ideal = dynamic_cast<const materials::IdealGas*>(&eos)) {
    *gas = {ideal->gamma(), 0.0};
    return true;
  }
  if (const auto* stiffened = dynamic_cast<const materials::StiffenedGas*>(&eos)) {
    *gas = {stiffened->gamma(), stiffened->p_inf()};
    return true;
  }
  return false;
}

}  // namespace
namespace {

PetscErrorCode CheckState(MPI_Comm comm, const char* option, const PetscReal state[3],
                          PetscInt n_values, PetscBool set) {
  PetscFunctionBeginUser;
  PetscCheck(!set || n_values == 3, comm, PETSC_ERR_USER_INPUT,
             "%s needs three values rho,u,p, got %d", option, static_cast<int>(n_values));
  PetscCheck(state[0] > 0.0, comm, PETSC_ERR_USER_INPUT,
             "%s: density %g is not allowed: must be > 0", option, state[0]);
  PetscCheck(state[2] >= 0.0, comm, PETSC_ERR_USER_INPUT,
             "%s: pressure %g is not allowed: must be >= 0", option, state[2]);
  PetscFunctionReturn(0);
}

}  // namespace

PetscErrorCode CreateShockTube(MPI_Comm comm, const materials::MaterialLibrary& materials,
                               FluidScene* scene) {
  PetscReal left[3] = {1.0, 0.0, 1.0}, right[3] = {0.125, 0.0, 0.1}, range[2] = {-0.5, 0.5};
  PetscInt n_left_values = 3, n_right_values = 3, n_range = 2;
  PetscBool left_set = PETSC_FALSE, right_set = PETSC_FALSE, range_set = PETSC_FALSE;
  PetscReal x0 = 0.0;
  PetscInt n_left = 640, boundary = 0;
  char left_material[64] = "air", right_material[64] = "air";
  const char* const boundary_names[] = {"wall", "open"};
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "shock_tube_", "Shock tube scene (1D)", nullptr);
  PetscCall(PetscOptionsRealArray("-left", "Left state rho,u,p", nullptr, left, &n_left_values,
                                  &left_set));
  PetscCall(PetscOptionsRealArray("-right", "Right state rho,u,p", nullptr, right, &n_right_values,
                                  &right_set));
  PetscCall(PetscOptionsString("-left_material", "Material of the left state", nullptr,
                               left_material, left_material, sizeof(left_material), nullptr));
  PetscCall(PetscOptionsString("-right_material", "Material of the right state", nullptr,
                               right_material, right_material, sizeof(right_material), nullptr));
  PetscCall(
      PetscOptionsReal("-x0", "Position of the initial discontinuity", nullptr, x0, &x0, nullptr));
  PetscCall(
      PetscOptionsRealArray("-range", "Tube ends xmin,xmax", nullptr, range, &n_range, &range_set));
  PetscCall(PetscOptionsInt("-n_left", "Number of particles left of x0", nullptr, n_left, &n_left,
                            nullptr));
  PetscCall(PetscOptionsEList("-boundary", "Boundary at both ends", nullptr, boundary_names, 2,
                              boundary_names[boundary], &boundary, nullptr));
  PetscOptionsEnd();
  PetscCall(CheckState(comm, "-shock_tube_left", left, n_left_values, left_set));
  PetscCall(CheckState(comm, "-shock_tube_right", right, n_right_values, right_set));
  PetscCheck((!range_set || n_range == 2) && range[0] < range[1], comm, PETSC_ERR_USER_INPUT,
             "-shock_tube_range needs xmin,xmax with xmin < xmax");
  PetscCheck(x0 > range[0] && x0 < range[1], comm, PETSC_ERR_USER_INPUT,
             "-shock_tube_x0 = %g is not allowed: must lie inside -shock_tube_range (%g, %g)", x0,
             range[0], range[1]);
  PetscCheck(n_left > 0, comm, PETSC_ERR_USER_INPUT,
             "-shock_tube_n_left = %d is not allowed: must be > 0", static_cast<int>(n_left));
  int left_id = -1, right_id = -1;
  PetscCall(materials.Lookup(comm, "-shock_tube_left_material", left_material, &left_id));
  PetscCall(materials.Lookup(comm, "-shock_tube_right_material", right_material, &right_id));

  const double spacing_left = (x0 - range[0]) / n_left;
  const double mass = left[0] * spacing_left;  // per unit area
  const double spacing_right = mass / right[0];
  const auto n_right = static_cast<PetscInt>(std::floor((range[1] - x0) / spacing_right + 0.5));
  PetscCheck(n_right > 0, comm, PETSC_ERR_USER_INPUT,
             "-shock_tube_right: the density ratio leaves no equal-mass particle right of x0 "
             "(spacing %g > length %g); raise -shock_tube_n_left",
             spacing_right, range[1] - x0);
  RankShare share;
  PetscCall(GetRankShare(comm, &share));
  const double e_left = materials[left_id].eos->SpecificEnergy(left[0], left[2]);
  const double e_right = materials[right_id].eos->SpecificEnergy(right[0], right[2]);
  scene->particles.dim = 1;
  for (PetscInt k = 0; k < n_left + n_right; ++k) {
    if (!share.Owns(k)) continue;
    const bool is_left = k < n_left;
    ParticleState state;
    state.x =
        is_left ? range[0] + (k + 0.5) * spacing_left : x0 + (k - n_left + 0.5) * spacing_right;
    state.vx = is_left ? left[1] : right[1];
    state.mass = mass;
    state.density = is_left ? left[0] : right[0];
    state.energy = is_left ? e_left : e_right;
    state.spacing = is_left ? spacing_left : spacing_right;
    state.material = is_left ? left_id : right_id;
    state.id = k;
    AppendParticle(state, &scene->particles);
  }
  const double length = range[1] - range[0];
  scene->domain.dim = 1;
  scene->domain.box_options = "-shock_tube_range, -shock_tube_n_left";
  scene->domain.lower = {range[0], -0.5 * length, -0.5 * length};
  scene->domain.upper = {range[1], 0.5 * length, 0.5 * length};
  const sph::BoundaryKind end = boundary == 0 ? sph::BoundaryKind::kWall : sph::BoundaryKind::kOpen;
  scene->domain.boundary[0] = {end, end};
  scene->end_time = 0.15;
  scene->spacing = spacing_left;
  analytic::GasLaw left_gas, right_gas;
  if (GasLawOf(*materials[left_id].eos, &left_gas) &&
      GasLawOf(*materials[right_id].eos, &right_gas)) {
    FluidScene::RiemannReference reference;
    reference.problem = {
        {left[0], left[1], left[2]}, {right[0], right[1], right[2]}, left_gas, right_gas};
    reference.x0 = x0;
    // The central 80% of the tube (Sod: -0.4 < x < 0.4), away from the end walls.
    reference.window[0] = range[0] + 0.1 * length;
    reference.window[1] = range[1] - 0.1 * length;
    scene->riemann = reference;
  }
  PetscFunctionReturn(0);
}

}  // namespace undex::scenes
