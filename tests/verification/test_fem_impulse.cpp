// Verification of the elastoplastic impulse plate: the permanent mid-point deflection of a clamped
// square mild-steel plate given a uniform initial velocity, against a rigid-plastic estimate.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "fem/shell_solver.hpp"
#include "support/scoped_options.hpp"

namespace {

using undex::test_support::PushedOptions;

// Rigid-perfectly-plastic permanent mid-point deflection W_f/H of a fully clamped square plate
// (side 2L, thickness H) given a uniform velocity V0, as a function of the dimensionless impulse
// lambda = rho V0^2 L^2 / (sigma0 H^2). Derived with the approximate finite-deflection method of
// Jones (Structural Impact, 1989, ch. 7): the plate moves in its static collapse mechanism (a
// pyramid, w = W (1 - |x|/L) in the triangles next to x = +-L, likewise in y), whose initial mode
// velocity 2 V0 conserves the momentum of the mode (minimum Delta_0 projection); the kinetic energy
// (1/2) rho H (2 L^2/3) (2 V0)^2 is dissipated on the hinge lines (4 at the clamped edges, 4
// diagonals) with the exact rectangular-section interaction M/M0 + (N/N0)^2 = 1 and the mid-surface
// stretch of each strip shared by its two hinges: per unit length M0 (1 + w^2/H^2) dtheta for w <=
// H, N0 w/2 dtheta beyond. Integrating over the strips gives G(W_f/H) = lambda / 3 with
//   G(w) = w + w^3/9                                  (w <= 1),
//   G(w) = 10/9 + (w^2 - 1)/2 + ln(w)/3               (w >= 1);
// the large-impulse limit W_f/H = sqrt(2 lambda/3) is Jones' membrane asymptote. Docs:
// docs/verification/fem.md.
double RigidPlasticDeflection(double lambda) {
  auto dissipation = [](double w) {
    return w <= 1.0 ? w + w * w * w / 9.0 : 10.0 / 9.0 + 0.5 * (w * w - 1.0) + std::log(w) / 3.0;
  };
  double low = 0.0, high = 1.0;
  while (dissipation(high) < lambda / 3.0) high *= 2.0;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const double middle = 0.5 * (low + high);
    (dissipation(middle) < lambda / 3.0 ? low : high) = middle;
  }
  return 0.5 * (low + high);
}

// Nurick & Martin (1989, IJIE 8(2), part II) empirical fit for clamped quadrangular mild-steel
// plates: W/H = 0.480 phi_q + 0.277, phi_q = I / (2 H^2 (B L rho sigma0)^(1/2)) with I the total
// impulse and B, L the full sides; for a square of side 2L, phi_q = sqrt(lambda).
double NurickMartinDeflection(double lambda) {
  return 0.480 * std::sqrt(lambda) + 0.277;
}

struct ImpulseResult {
  double lambda = 0.0;
  double peak = 0.0;       // largest mid-point deflection / H
  double permanent = 0.0;  // mean of the elastic oscillation after the peak / H
};

// A quarter of the clamped square plate (side 0.2 m, 2 mm, 12 x 12 cells on the quarter), steel
// with the static yield stress, run for 4 ms (the peak is reached by about 1 ms; the elastic
// vibration that follows oscillates about the permanent shape).
ImpulseResult RunImpulse(double velocity, const std::string& material_options) {
  PushedOptions options(
      "-shell_plate_size 0.1,0.1 -shell_plate_cells 12,12 -shell_part_plate_thickness 0.002 "
      "-shell_bc_edge_xmin clamped -shell_bc_edge_ymin clamped -shell_bc_edge_xmax symmetry "
      "-shell_bc_edge_ymax symmetry -shell_monitor_point 0.1,0.1,0 -fem_erosion_fraction 0 "
      "-material_steel_damage_plastic false -shell_initial_velocity 0,0," +
      std::to_string(velocity) + " " + material_options);
  undex::fem::ShellSettings settings;
  ImpulseResult result;
  if (undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings) != 0) return result;
  undex::fem::ShellSolver solver;
  if (solver.Setup(PETSC_COMM_WORLD, settings) != 0) return result;
  if (solver.Run(4e-3, -1) != 0) return result;
  const double half_side = settings.plate.size[0], thickness = settings.thickness;
  result.lambda = settings.material.density * velocity * velocity * half_side * half_side /
                  (settings.material.yield_stress * thickness * thickness);
  const auto& history = solver.monitor_displacements();
  size_t peak_index = 0;
  for (size_t i = 0; i < history.size(); ++i)
    if (history[i][2] > history[peak_index][2]) peak_index = i;
  double lowest = history[peak_index][2];
  for (size_t i = peak_index; i < history.size(); ++i) lowest = std::min(lowest, history[i][2]);
  result.peak = history[peak_index][2] / thickness;
  result.permanent = 0.5 * (history[peak_index][2] + lowest) / thickness;
  return result;
}

// Perfectly plastic steel (sigma0 = 235 MPa, no hardening, rate law off) at four impulses
// (lambda = 52 .. 835, W/H = 6 .. 24: membrane dominated): the FEM permanent deflection is
// within 8% of the rigid-plastic estimate (measured 2-4%: the elastic energy the rigid-plastic
// theory ignores and the mesh, 12 x 12 on the quarter giving about 4% less than 24 x 24, account
// for the rest).
TEST(FemImpulse, PermanentDeflectionMatchesRigidPlasticEstimate) {
  for (const double velocity : {25.0, 50.0, 75.0, 100.0}) {
    const ImpulseResult fem =
        RunImpulse(velocity, "-material_steel_hardening_modulus 0 -material_steel_rate_law none");
    ASSERT_GT(fem.lambda, 0.0);
    const double theory = RigidPlasticDeflection(fem.lambda);
    PetscPrintf(PETSC_COMM_WORLD,
                "impulse V0 = %g m/s: lambda = %.4g, FEM peak W/H = %.4g, permanent %.4g; "
                "rigid-plastic %.4g (%+.2f%%); Nurick-Martin %.4g\n",
                velocity, fem.lambda, fem.peak, fem.permanent, theory,
                100.0 * (fem.permanent / theory - 1.0), NurickMartinDeflection(fem.lambda));
    EXPECT_NEAR(fem.permanent / theory, 1.0, 0.08);
  }
}

// With Cowper-Symonds (D = 40.4 1/s, q = 5) and linear hardening (the default steel), the
// permanent deflection drops well below the static rigid-plastic one and lands near the
// Nurick-Martin fit of mild-steel experiments (asserted 20%, the scatter of that fit's data).
TEST(FemImpulse, RateSensitiveSteelApproachesNurickMartinData) {
  for (const double velocity : {25.0, 50.0, 75.0, 100.0}) {
    const ImpulseResult fem = RunImpulse(velocity, "");
    ASSERT_GT(fem.lambda, 0.0);
    const double empirical = NurickMartinDeflection(fem.lambda);
    PetscPrintf(PETSC_COMM_WORLD,
                "impulse V0 = %g m/s, Cowper-Symonds: lambda = %.4g, FEM peak W/H = %.4g, "
                "permanent %.4g; Nurick-Martin %.4g (%+.2f%%); rigid-plastic (static) %.4g\n",
                velocity, fem.lambda, fem.peak, fem.permanent, empirical,
                100.0 * (fem.permanent / empirical - 1.0), RigidPlasticDeflection(fem.lambda));
    EXPECT_NEAR(fem.permanent / empirical, 1.0, 0.2);
    EXPECT_LT(fem.permanent, 0.8 * RigidPlasticDeflection(fem.lambda));
  }
}

}  // namespace
