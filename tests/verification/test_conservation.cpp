// Conservation on a periodic box (no boundaries, no losses): a 10^3-particle 3D gas with a
// sinusoidal velocity perturbation of amplitude 0.1 c, run with the kick-drift-kick leapfrog for
// t = 2 (about 145 steps, 1.7 sound-crossing times). Mass must be exact, linear momentum conserved
// to round-off and the total energy drift at most 0.1%, while the viscosity turns a sizeable share
// of the kinetic energy into heat.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>

#include "app/scenes/fluid_scene.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/run_to_time.hpp"

namespace undex::sph {
namespace {

struct ConservationRun {
  Budget initial, final;
  long steps = 0;
};

PetscErrorCode RunPeriodicBox(const char* integrator, const char* density, ConservationRun* run,
                              const char* precision = "double") {
  PetscFunctionBeginUser;
  PetscCall(PetscOptionsSetValue(nullptr, "-sph_precision", precision));
  PetscCall(PetscOptionsSetValue(nullptr, "-box_n", "10"));
  PetscCall(PetscOptionsSetValue(nullptr, "-box_perturbation", "0.1"));
  PetscCall(PetscOptionsSetValue(nullptr, "-sph_integrator", integrator));
  PetscCall(PetscOptionsSetValue(nullptr, "-sph_density", density));
  materials::MaterialLibrary materials;
  PetscCall(materials.SetFromOptions(PETSC_COMM_WORLD));
  FluidScene scene;
  PetscCall(CreateFluidScene(PETSC_COMM_WORLD, "periodic_box", materials, &scene));
  FluidSolver solver;
  PetscCall(solver.SetFromOptions(PETSC_COMM_WORLD));
  PetscCall(solver.Setup(&materials, scene.domain, std::move(scene.particles)));
  PetscCall(solver.ComputeBudget(&run->initial));
  PetscCall(RunToTime(&solver, 2.0));
  PetscCall(solver.ComputeBudget(&run->final));
  run->steps = solver.step_count();
  for (const char* name :
       {"-box_n", "-box_perturbation", "-sph_integrator", "-sph_density", "-sph_precision"}) {
    PetscCall(PetscOptionsClearValue(nullptr, name));
  }
  PetscFunctionReturn(0);
}

// momentum_tolerance: of the momentum scale (round-off of the force sums: double, or float with
// -sph_precision mixed).
void ExpectConserved(const ConservationRun& run, double momentum_tolerance = 1e-12) {
  EXPECT_EQ(run.final.mass, run.initial.mass);
  // Momentum scale: total mass times the perturbation speed (0.1 c, c = sqrt(1.4) for p = rho = 1).
  const double momentum_scale = run.initial.mass * 0.1 * std::sqrt(1.4);
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(std::abs(run.final.momentum[k] - run.initial.momentum[k]),
              momentum_tolerance * momentum_scale)
        << "momentum component " << k;
  }
  const double drift =
      std::abs(run.final.total_energy() - run.initial.total_energy()) / run.initial.total_energy();
  EXPECT_LE(drift, 1e-3);
  // The run is not trivial: at least 5% of the kinetic energy changes form.
  EXPECT_GT(std::abs(run.final.kinetic_energy - run.initial.kinetic_energy),
            0.05 * run.initial.kinetic_energy);
  EXPECT_GT(run.steps, 100);
  PetscPrintf(PETSC_COMM_WORLD,
              "periodic box 10^3, t = 2: %ld steps, energy drift %.2e, kinetic energy %.4g -> "
              "%.4g\n",
              run.steps, drift, run.initial.kinetic_energy, run.final.kinetic_energy);
}

TEST(Conservation, PeriodicBoxKickDriftKickSummationDensity) {
  ConservationRun run;
  ASSERT_EQ(RunPeriodicBox("kdk", "summation", &run), 0);
  ExpectConserved(run);
}

TEST(Conservation, PeriodicBoxKickDriftKickContinuityDensity) {
  ConservationRun run;
  ASSERT_EQ(RunPeriodicBox("kdk", "continuity", &run), 0);
  ExpectConserved(run);
}

// The mixed-precision force loop: each side of a pair rounds its float sum on its own, so the
// momentum is conserved to float round-off (measured 3.4e-8 of the scale over the 145 steps,
// against 1e-13 in double); the energy drift is that of the double loop (7.1e-6).
TEST(Conservation, PeriodicBoxMixedPrecision) {
  ConservationRun run;
  ASSERT_EQ(RunPeriodicBox("kdk", "continuity", &run, "mixed"), 0);
  ExpectConserved(run, 2e-7);
}

}  // namespace
}  // namespace undex::sph
