// The SPH shell gives the same answer on 1 rank and on all ranks of the world communicator: a
// clamped elastoplastic plate given an initial velocity and a decaying pressure, which tears
// (bonds break across the ranks' boundary), compared to
// round-off (every particle's state depends only on its own neighbours, summed in the same order
// on any partition).
#include <gtest/gtest.h>
#include <petscsys.h>

#include <array>
#include <cmath>
#include <string>

#include "app/sph_shell_model.hpp"
#include "fem/shell_solver.hpp"
#include "sph_shell/sph_shell_solver.hpp"
#include "support/scoped_options.hpp"

namespace {

using undex::test_support::PushedOptions;

struct SphRunResult {
  double centre_deflection = NAN, internal = NAN, kinetic = NAN, mode_control = NAN;
  double plastic_strain = NAN, damage = NAN;
  std::array<double, 3> momentum = {NAN, NAN, NAN};
  long owned_min = 0, broken = -1;
};

SphRunResult RunSphPlate(MPI_Comm comm, const std::string& extra) {
  PushedOptions options(
      "-shell_plate_size 0.5,0.5 -shell_plate_cells 12,12 -shell_part_plate_thickness 0.005 "
      "-shell_initial_velocity 0,0,100 -material_steel_failure_d1 0.05 -shell_pressure 1e5 "
      "-shell_pressure_history exponential "
      "-shell_pressure_time 1e-4 -shell_bc_edge_xmin clamped -shell_bc_edge_xmax clamped "
      "-shell_bc_edge_ymin clamped -shell_bc_edge_ymax clamped " +
      extra);
  SphRunResult result;
  undex::fem::ShellSettings settings;
  undex::sph_shell::ShellModel model;
  undex::sph_shell::ShellNumerics numerics;
  if (undex::fem::ReadShellStructure(comm, &settings)) return result;
  if (undex::BuildSphShellModel(comm, settings, &model)) return result;
  if (undex::ReadSphShellNumerics(comm, settings, &numerics)) return result;
  undex::sph_shell::SphShellSolver solver;
  if (solver.Setup(comm, model, numerics)) return result;
  if (solver.Run(1e-3, -1, true)) return result;
  result.centre_deflection = solver.monitor_displacements().back()[2];
  result.internal = solver.energies().internal;
  result.kinetic = solver.energies().kinetic;
  result.mode_control = solver.energies().mode_control;
  if (solver.MaxPlasticStrainAndDamage(&result.plastic_strain, &result.damage)) return result;
  if (solver.Momentum(&result.momentum)) return result;
  double crack_length = 0.0;
  if (solver.BrokenBonds(&result.broken, &crack_length)) return result;
  long owned = solver.owned_particles();
  MPI_Allreduce(&owned, &result.owned_min, 1, MPI_LONG, MPI_MIN, comm);
  return result;
}

void ExpectOneRankAndAllRanksAgree(const std::string& extra) {
  int rank = 0, size = 1;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  MPI_Comm_size(PETSC_COMM_WORLD, &size);
  const SphRunResult all = RunSphPlate(PETSC_COMM_WORLD, extra);
  SphRunResult one;
  if (rank == 0) one = RunSphPlate(PETSC_COMM_SELF, extra);
  MPI_Bcast(&one, sizeof(one), MPI_BYTE, 0, PETSC_COMM_WORLD);
  ASSERT_TRUE(std::isfinite(all.centre_deflection));
  EXPECT_GT(all.owned_min, 0);  // every rank holds part of the plate
  EXPECT_GT(all.plastic_strain, 0.0);
  EXPECT_GT(all.broken, 0);  // the plate tears (bonds break) on the way
  EXPECT_EQ(all.broken, one.broken);
  auto relative = [](double a, double b) {
    return std::fabs(a - b) / std::max(std::fabs(b), 1e-300);
  };
  EXPECT_LT(relative(all.centre_deflection, one.centre_deflection), 1e-12);
  EXPECT_LT(relative(all.internal, one.internal), 1e-12);
  EXPECT_LT(relative(all.kinetic, one.kinetic), 1e-12);
  EXPECT_LT(relative(all.plastic_strain, one.plastic_strain), 1e-12);
  EXPECT_LT(relative(all.momentum[2], one.momentum[2]), 1e-12);
  PetscPrintf(PETSC_COMM_WORLD,
              "SPH shell%s on %d ranks: centre %.12g m (1 rank %.12g), internal %.12g J (%.12g), "
              "%ld bonds broken\n",
              extra.c_str(), size, all.centre_deflection, one.centre_deflection, all.internal,
              one.internal, all.broken);
}

TEST(SphShellRanks, ElastoplasticPlateAgreesOnOneRankAndAllRanks) {
  ExpectOneRankAndAllRanksAgree("");
}

// The quadratic fit's gradients, rebuilt on each side of the cracks as the bonds break.
TEST(SphShellRanks, QuadraticGradientsAgreeOnOneRankAndAllRanks) {
  ExpectOneRankAndAllRanksAgree("-sph_shell_gradient quadratic");
}

}  // namespace
