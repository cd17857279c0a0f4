// Verification of the pressure-load surrogate (-shell_pressure_profile charge,
// -shell_pressure_impedance): the momentum a free plate takes from the charge's law against an
// independent integral of the law over the plate, and Taylor's plate (a free plate under a plane
// exponential wave with the water's radiation term and cavitation) against its closed form. Docs:
// docs/theory/shell.md, "Charge load".
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "fem/shell_solver.hpp"
#include "support/scoped_options.hpp"

namespace {

using undex::test_support::PushedOptions;

constexpr double kPi = 3.14159265358979323846;

// The documented law (docs/cases/free_field_load.md, "Fitted constants"), written out here
// independently of the solver's: the impulse per unit area f P_m theta of the whole exponential at
// distance R [m] from W kg, P_m and theta held at 1.5 r0 inside it, the near law below 6 r0.
double LawImpulse(double mass, double distance, double reflection) {
  const double r0 = std::cbrt(3.0 * mass / (4.0 * kPi * 1630.0));
  const double held = std::max(distance, 1.5 * r0);
  const double s = std::cbrt(mass) / held;
  const bool near = held < 6.0 * r0;
  const double peak = 1e6 * (near ? 22.6 * std::pow(s, 1.928) : 45.9 * std::pow(s, 1.381));
  const double theta =
      1e-3 * std::cbrt(mass) * (near ? 0.424 * std::pow(s, -1.57) : 0.0966 * std::pow(s, -0.479));
  return reflection * peak * theta;
}

// The impulse [N s] on the flat rectangle [x0, x1] x [y0, y1] at z = 0 of a charge at `centre`,
// by the midpoint rule on n x n points (the law's own discontinuities at 1.5 and 6 r0 limit it to
// first order in 1/n there).
double PlateImpulse(double mass, const std::array<double, 3>& centre, double x0, double x1,
                    double y0, double y1, int n) {
  double sum = 0.0;
  const double hx = (x1 - x0) / n, hy = (y1 - y0) / n;
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      const double x = x0 + (i + 0.5) * hx - centre[0], y = y0 + (j + 0.5) * hy - centre[1];
      sum += LawImpulse(mass, std::sqrt(x * x + y * y + centre[2] * centre[2]), 2.0);
    }
  }
  return sum * hx * hy;
}

struct MomentumRun {
  bool ok = false;
  double momentum_z = 0.0;
  double end_time = 0.0;
};

MomentumRun RunFreePlate(const std::string& options, double end_time) {
  PushedOptions pushed(options);
  MomentumRun run;
  undex::fem::ShellSettings settings;
  if (undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings) != 0) return run;
  undex::fem::ShellSolver solver;
  if (solver.Setup(PETSC_COMM_WORLD, settings) != 0) return run;
  if (solver.Run(end_time, -1, true) != 0) return run;
  std::array<double, 3> momentum{};
  if (solver.Momentum(&momentum) != 0) return run;
  run.ok = true;
  run.momentum_z = momentum[2];
  run.end_time = solver.time();
  return run;
}

// A free 0.2 m x 0.2 m plate, 4 cm thick (stiff: it flies off nearly flat), 0.15 m from 50 g of
// TNT (R from 7.7 to 10.9 r0, the far law), run until every element's exponential has decayed
// (about 30 decay times after the last arrival): the plate's momentum is the law's impulse over it.
TEST(FemCharge, FreePlateMomentumEqualsTheLawsImpulseFarLaw) {
  const std::array<double, 3> centre = {0.1, 0.1, -0.15};
  const MomentumRun run = RunFreePlate(
      "-shell_plate_size 0.2,0.2 -shell_plate_cells 20,20 -shell_part_plate_thickness 0.04 "
      "-fem_erosion_fraction 0 -fem_dt 1e-7 -shell_pressure_profile charge -shell_charge_mass 0.05 "
      "-shell_charge_centre 0.1,0.1,-0.15",
      9e-4);
  ASSERT_TRUE(run.ok);
  const double expected = PlateImpulse(0.05, centre, 0.0, 0.2, 0.0, 0.2, 1000);
  const double error = run.momentum_z / expected - 1.0;
  std::printf("[ charge ] far law: plate momentum %.6e N s, law impulse %.6e N s, error %+.2e\n",
              run.momentum_z, expected, error);
  EXPECT_LT(std::fabs(error), 1e-3);
}

// The quarter of the contact case (50 g touching a 0.4 m plate, cases/plate_contact): the
// footprint's cap, the near law, the switch at 6 r0 and the far law all load it; symmetry edges
// at x = 0 and y = 0 (they leave uz free), the other edges free, 2 cm thick, erosion off.
TEST(FemCharge, FreePlateMomentumEqualsTheLawsImpulseContactCharge) {
  const double r0 = std::cbrt(3.0 * 0.05 / (4.0 * kPi * 1630.0));
  const std::array<double, 3> centre = {0.0, 0.0, -(r0 + 0.01)};
  char centre_option[96];
  std::snprintf(centre_option, sizeof(centre_option), " -shell_charge_centre 0,0,%.17g", centre[2]);
  const MomentumRun run = RunFreePlate(
      "-shell_plate_size 0.2,0.2 -shell_plate_cells 20,20 -shell_part_plate_thickness 0.02 "
      "-shell_bc_edge_xmin symmetry -shell_bc_edge_ymin symmetry -fem_erosion_fraction 0 "
      "-fem_dt 1e-7 -shell_pressure_profile charge -shell_charge_mass 0.05" +
          std::string(centre_option),
      6e-4);
  ASSERT_TRUE(run.ok);
  const double expected = PlateImpulse(0.05, centre, 0.0, 0.2, 0.0, 0.2, 2000);
  const double error = run.momentum_z / expected - 1.0;
  std::printf("[ charge ] contact: plate momentum %.6e N s, law impulse %.6e N s, error %+.2e\n",
              run.momentum_z, expected, error);
  EXPECT_LT(std::fabs(error), 5e-3);
}

// Taylor's plate: a free plate of mass m per area under p = P exp(-t/theta) with the water's
// radiation term -Z v and cavitation (p >= 0) reaches m v = P theta psi^(psi/(1 - psi)), psi =
// Z theta/m (Taylor 1941, "The pressure and impulse of submarine explosion waves on plates"),
// at t_c = theta ln(psi)/(psi - 1), and then keeps it.
TEST(FemCharge, TaylorPlateWithRadiationAndCavitation) {
  const double pressure = 1e6, theta = 1e-4, impedance = 1.48e6, thickness = 0.003;
  const std::string options =
      "-shell_plate_size 0.1,0.1 -shell_plate_cells 4,4 -shell_part_plate_thickness 0.003 "
      "-fem_erosion_fraction 0 -fem_dt 2e-8 -shell_pressure 1e6 -shell_pressure_history "
      "exponential -shell_pressure_time 1e-4 -shell_pressure_impedance 1.48e6";
  const MomentumRun early = RunFreePlate(options, 3.0 * theta);
  const MomentumRun late = RunFreePlate(options, 5.0 * theta);
  ASSERT_TRUE(early.ok && late.ok);
  const double mass = 7850.0 * thickness;  // the built-in steel's density
  const double psi = impedance * theta / mass;
  const double expected = 0.01 * pressure * theta * std::pow(psi, psi / (1.0 - psi));
  const double error = late.momentum_z / expected - 1.0;
  std::printf(
      "[ charge ] Taylor plate psi = %.3f: momentum %.6e N s, closed form %.6e N s, error "
      "%+.2e (t_c = %.3g s)\n",
      psi, late.momentum_z, expected, error, theta * std::log(psi) / (psi - 1.0));
  EXPECT_LT(std::fabs(error), 2e-3);
  // Cavitated from t_c on: no more load, the momentum stays.
  EXPECT_NEAR(late.momentum_z, early.momentum_z, 1e-12 * expected);
}

}  // namespace
