// The built-in fluid scenes (one file each) and the small pieces they share: lattice particles
// split over ranks by global index, so ids do not depend on the number of ranks.
#pragma once
#include <petscsys.h>

#include <cstdint>
#include <string>

#include "app/scenes/fluid_scene.hpp"

namespace undex::scenes {

PetscErrorCode CreateShockTube(MPI_Comm comm, const materials::MaterialLibrary& materials,
                               FluidScene* scene);
PetscErrorCode CreateBlast(MPI_Comm comm, const materials::MaterialLibrary& materials,
                           FluidScene* scene);
PetscErrorCode CreatePeriodicBox(MPI_Comm comm, const materials::MaterialLibrary& materials,
                                 FluidScene* scene);
// The free_field charge under a plate (plate_charge): its axis on the water box's symmetry walls
// (x and y; the box's centre where a side has none), its top `standoff` below the box's upper z
// face, the plate's wetted face. The builder fills in the water's material and rest state.
struct ChargeUnderPlate {
  double standoff = 0.0;
  int water_material = -1;
  double water_density = 0.0, water_energy = 0.0;
  // The ambient pressure of the water (-water_pressure), and the air free_field would use
  // (-air_material, -air_density): a backing behind the plate starts in that state.
  double ambient_pressure = 0.0, air_density = 0.0;
  std::string air_material;
};
PetscErrorCode CreateFreeField(MPI_Comm comm, const materials::MaterialLibrary& materials,
                               FluidScene* scene, ChargeUnderPlate* under_plate = nullptr);
// -plate_backing: what is behind a scene's plate (plate_charge, plate_wave).
inline const char* const kPlateBackingNames[] = {"void", "air", "water"};
// Reads -plate_backing (index into kPlateBackingNames) and, for a backing fluid, the plate's
// thickness -shell_part_plate_thickness (the shell reads and checks it again; the backing starts
// behind it). Collective.
PetscErrorCode ReadPlateBacking(MPI_Comm comm, PetscInt* backing, double* thickness);
PetscErrorCode CreatePlateCharge(MPI_Comm comm, const materials::MaterialLibrary& materials,
                                 FluidScene* scene);
PetscErrorCode CreatePlateWave(MPI_Comm comm, const materials::MaterialLibrary& materials,
                               FluidScene* scene);

// Particle with global index `global_index` belongs to this rank when index % n_ranks == rank.
struct RankShare {
  int rank = 0, n_ranks = 1;
  bool Owns(std::int64_t global_index) const { return global_index % n_ranks == rank; }
};
PetscErrorCode GetRankShare(MPI_Comm comm, RankShare* share);

// Appends an owned particle at (x, y, z) with the given state; h is set to h_over_dx * spacing
// (the solver resets it from the density at set-up).
struct ParticleState {
  double x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0;
  double mass = 0, density = 0, energy = 0, spacing = 0;
  int material = 0;
  std::int64_t id = 0;
};
void AppendParticle(const ParticleState& state, sph::Particles* particles);

}  // namespace undex::scenes
