// Verification of the explicit FEM shell solver on square plates: natural frequency, energy
// conservation, static deflection by dynamic relaxation, elastoplastic impulse (Jones).
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fem/shell_solver.hpp"
#include "support/scoped_options.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

using undex::test_support::PushedOptions;

double FlexuralRigidity(const undex::fem::ShellSettings& settings) {
  const double e = settings.material.youngs_modulus, nu = settings.material.poisson_ratio;
  return e * std::pow(settings.thickness, 3) / (12.0 * (1.0 - nu * nu));
}

// First natural frequency of a simply supported square plate: the plate starts in its first
// mode shape (velocity sin(pi x/a) sin(pi y/a)); the period is measured from the zero crossings
// of the centre deflection. Kirchhoff: omega = 2 pi^2 / a^2 sqrt(D / (rho t)).
TEST(FemPlate, SimplySupportedFirstFrequencyWithinTwoPercent) {
  PushedOptions options(
      "-shell_plate_cells 16,16 -shell_part_plate_thickness 0.01 -material_steel_model elastic "
      "-shell_bc_edge_xmin simply_supported -shell_bc_edge_xmax simply_supported "
      "-shell_bc_edge_ymin simply_supported -shell_bc_edge_ymax simply_supported");
  undex::fem::ShellSettings settings;
  ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
  undex::fem::ShellSolver solver;
  ASSERT_EQ(solver.Setup(PETSC_COMM_WORLD, settings), 0);
  const double a = settings.plate.size[0];
  ASSERT_EQ(solver.SetInitialVelocity([&](const double* x, double* v) {
    for (int d = 0; d < 6; ++d) v[d] = 0.0;
    v[2] = 0.01 * std::sin(kPi * x[0] / a) * std::sin(kPi * x[1] / a);
  }),
            0);
  const double rigidity = FlexuralRigidity(settings);
  const double omega_exact = 2.0 * kPi * kPi / (a * a) *
                             std::sqrt(rigidity / (settings.material.density * settings.thickness));
  const double period_exact = 2.0 * kPi / omega_exact;
  ASSERT_EQ(solver.Run(2.2 * period_exact, -1), 0);
  // Downward zero crossings of uz after the start (uz ~ sin(omega t)): t = T/2, 3T/2 (linear
  // interpolation between steps).
  const auto& times = solver.monitor_times();
  const auto& u = solver.monitor_displacements();
  std::vector<double> crossings;
  for (size_t i = 2; i < times.size(); ++i) {
    if (u[i - 1][2] > 0.0 && u[i][2] <= 0.0) {
      const double fraction = u[i - 1][2] / (u[i - 1][2] - u[i][2]);
      crossings.push_back(times[i - 1] + fraction * (times[i] - times[i - 1]));
    }
  }
  ASSERT_GE(crossings.size(), 2u);
  const double period = crossings[1] - crossings[0];
  const double omega = 2.0 * kPi / period;
  PetscPrintf(PETSC_COMM_WORLD, "SS plate 16x16: omega = %.6g rad/s, exact %.6g, error %.3g%%\n",
              omega, omega_exact, 100.0 * (omega / omega_exact - 1.0));
  EXPECT_NEAR(omega / omega_exact, 1.0, 0.02);
}

// Elastic energy conservation of the explicit scheme: a clamped plate given a uniform initial
// velocity (which excites many modes) keeps kinetic + internal + hourglass within 1% of the
// initial kinetic energy over several periods of its first mode, and the hourglass energy stays
// below 5% of the largest internal energy.
TEST(FemPlate, ElasticEnergyConservedAndHourglassSmall) {
  PushedOptions options(
      "-shell_plate_cells 12,12 -shell_part_plate_thickness 0.01 -material_steel_model elastic "
      "-shell_initial_velocity 0,0,0.05 -shell_bc_edge_xmin clamped -shell_bc_edge_xmax clamped "
      "-shell_bc_edge_ymin clamped -shell_bc_edge_ymax clamped");
  undex::fem::ShellSettings settings;
  ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
  undex::fem::ShellSolver solver;
  ASSERT_EQ(solver.Setup(PETSC_COMM_WORLD, settings), 0);
  // First mode of a clamped square plate: omega = 35.99 / a^2 sqrt(D / (rho t)).
  const double a = settings.plate.size[0];
  const double omega =
      35.99 / (a * a) *
      std::sqrt(FlexuralRigidity(settings) / (settings.material.density * settings.thickness));
  const double period = 2.0 * kPi / omega;
  double worst_error = 0.0, max_internal = 0.0;
  for (int chunk = 1; chunk <= 40; ++chunk) {
    ASSERT_EQ(solver.Run(chunk * 0.125 * period, -1), 0);
    const undex::fem::ShellEnergies& e = solver.energies();
    const double total = e.kinetic + e.internal + e.hourglass - e.external_work;
    worst_error = std::max(worst_error, std::fabs(total - e.initial_kinetic) / e.initial_kinetic);
    max_internal = std::max(max_internal, e.internal);
  }
  const undex::fem::ShellEnergies& e = solver.energies();
  PetscPrintf(
      PETSC_COMM_WORLD,
      "clamped plate, 5 periods: worst energy error %.3g%%, hourglass/max internal %.3g%%\n",
      100.0 * worst_error, 100.0 * e.hourglass / max_internal);
  EXPECT_LE(worst_error, 0.01);
  EXPECT_LE(std::fabs(e.hourglass), 0.05 * max_internal);
  EXPECT_GT(max_internal, 0.3 * e.initial_kinetic);  // the energy really went through the plate
}

// Centre deflection of a square plate under uniform pressure q, by dynamic relaxation (explicit
// run with mass-proportional damping near critical for the first mode) on a quarter plate with
// symmetry edges. Timoshenko & Woinowsky-Krieger: w = c q a^4 / D, c = 0.00406 simply supported,
// 0.00126 clamped.
// `extra` appends options (e.g. -shell_plate_elements triangle).
double RelaxedCentreDeflection(const std::string& support, int quarter_cells, double damping,
                               double end_time, const std::string& extra = "") {
  const std::string cells = std::to_string(quarter_cells);
  PushedOptions options(
      "-shell_plate_size 0.5,0.5 -shell_plate_cells " + cells + "," + cells +
      " -shell_part_plate_thickness 0.01 -material_steel_model elastic"
      " -shell_pressure 1000 -shell_pressure_history ramp -shell_pressure_time 0.005"
      " -shell_damping " +
      std::to_string(damping) + " -shell_monitor_point 0.5,0.5,0 -shell_bc_edge_xmin " + support +
      " -shell_bc_edge_ymin " + support +
      " -shell_bc_edge_xmax symmetry -shell_bc_edge_ymax symmetry " + extra);
  undex::fem::ShellSettings settings;
  if (undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings)) return NAN;
  undex::fem::ShellSolver solver;
  if (solver.Setup(PETSC_COMM_WORLD, settings)) return NAN;
  if (solver.Run(end_time, -1)) return NAN;
  return solver.monitor_displacements().back()[2];
}

TEST(FemPlate, SimplySupportedStaticDeflectionWithinTwoPercent) {
  const double rigidity = 210e9 * 1e-6 / (12.0 * (1.0 - 0.09));
  const double exact = 0.00406 * 1000.0 / rigidity;
  const double deflection = RelaxedCentreDeflection("simply_supported", 8, 600.0, 0.04);
  PetscPrintf(PETSC_COMM_WORLD,
              "SS plate static (quarter 8x8): w = %.6g, exact %.6g, error %.3g%%\n", deflection,
              exact, 100.0 * (deflection / exact - 1.0));
  EXPECT_NEAR(deflection / exact, 1.0, 0.02);
}

// Stress resultants: the same simply supported quarter plate relaxed under q = 1 kPa; the
// moments of the cell at the plate centre (centroid a/32 off it in x and y) against the
// Navier series of Kirchhoff theory at that point, M_xx = -D (w_xx + nu w_yy) with
// w = sum_(m,n odd) 16 q / (pi^6 D m n (m^2 + n^2)^2 / a^4) sin(m pi x/a) sin(n pi y/a): within
// 3% (the +0.4% of the deflection plus one-point quadrature at the centroid); M_yy = M_xx by
// symmetry (0.5%); twisting moment below 5% of M_xx; membrane stress below 2% of the bending
// surface stress 6 M/t^2 (w/t = 2%: the stretching of the immovable simply supported edges gives
// about E (w/a)^2, measured 1.0%).
TEST(FemPlate, StressResultantsMatchNavierMomentsAtTheCentre) {
  PushedOptions options(
      "-shell_plate_size 0.5,0.5 -shell_plate_cells 8,8 -shell_part_plate_thickness 0.01 "
      "-material_steel_model elastic -shell_pressure 1000 -shell_pressure_history ramp "
      "-shell_pressure_time 0.005 -shell_damping 600 -shell_monitor_point 0.5,0.5,0 "
      "-shell_bc_edge_xmin simply_supported -shell_bc_edge_ymin simply_supported "
      "-shell_bc_edge_xmax symmetry -shell_bc_edge_ymax symmetry");
  undex::fem::ShellSettings settings;
  ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
  undex::fem::ShellSolver solver;
  ASSERT_EQ(solver.Setup(PETSC_COMM_WORLD, settings), 0);
  ASSERT_EQ(solver.Run(0.04, -1), 0);
  std::vector<double> corners, velocities, plastic_strain, damage, eroded, resultants;
  ASSERT_EQ(
      solver.CellFields(&corners, &velocities, &plastic_strain, &damage, &eroded, &resultants), 0);
  // The cell with the corner (0.5, 0.5): the largest centroid x + y.
  size_t centre = 0;
  double best = -1.0, centroid[2] = {0.0, 0.0};
  for (size_t cell = 0; cell < eroded.size(); ++cell) {
    double x = 0.0, y = 0.0;
    for (int i = 0; i < 4; ++i) {
      x += 0.25 * corners[12 * cell + 3 * i];
      y += 0.25 * corners[12 * cell + 3 * i + 1];
    }
    if (x + y > best) {
      best = x + y;
      centre = cell;
      centroid[0] = x;
      centroid[1] = y;
    }
  }
  const double a = 1.0, q = 1000.0, nu = 0.3;
  const double rigidity = 210e9 * 1e-6 / (12.0 * (1.0 - nu * nu));
  double w_xx = 0.0, w_yy = 0.0;
  for (int m = 1; m < 200; m += 2) {
    for (int n = 1; n < 200; n += 2) {
      const double amplitude =
          16.0 * q / (std::pow(kPi, 6) * rigidity * m * n * std::pow((m * m + n * n) / (a * a), 2));
      const double shape =
          std::sin(m * kPi * centroid[0] / a) * std::sin(n * kPi * centroid[1] / a);
      w_xx -= amplitude * std::pow(m * kPi / a, 2) * shape;
      w_yy -= amplitude * std::pow(n * kPi / a, 2) * shape;
    }
  }
  const double exact = -rigidity * (w_xx + nu * w_yy);
  const double* cell = &resultants[6 * centre];
  PetscPrintf(PETSC_COMM_WORLD,
              "SS plate resultants at (%.4g, %.4g): M_xx %.6g, M_yy %.6g, M_xy %.3g N m/m "
              "(Navier %.6g, error %.3g%%); N_xx %.3g, N_yy %.3g, N_xy %.3g N/m\n",
              centroid[0], centroid[1], cell[3], cell[4], cell[5], exact,
              100.0 * (cell[3] / exact - 1.0), cell[0], cell[1], cell[2]);
  EXPECT_NEAR(cell[3] / exact, 1.0, 0.03);
  EXPECT_NEAR(cell[4] / cell[3], 1.0, 0.005);
  EXPECT_LT(std::fabs(cell[5]), 0.05 * cell[3]);
  const double bending_stress = 6.0 * cell[3] / (0.01 * 0.01);
  for (int c = 0; c < 3; ++c) EXPECT_LT(std::fabs(cell[c]) / 0.01, 0.02 * bending_stress);
}

TEST(FemPlate, ClampedStaticDeflectionWithinTwoPercent) {
  const double rigidity = 210e9 * 1e-6 / (12.0 * (1.0 - 0.09));
  const double exact = 0.00126 * 1000.0 / rigidity;
  const double deflection = RelaxedCentreDeflection("clamped", 8, 1100.0, 0.03);
  PetscPrintf(PETSC_COMM_WORLD,
              "clamped plate static (quarter 8x8): w = %.6g, exact %.6g, error %.3g%%\n",
              deflection, exact, 100.0 * (deflection / exact - 1.0));
  EXPECT_NEAR(deflection / exact, 1.0, 0.02);
}

// The energy budget closes in a large-deflection elastoplastic run: a clamped mild-steel plate
// (J2, Cowper–Symonds) hit by a uniform 50 m/s velocity deflects about 8 thicknesses; the
// internal work (elastic + plastic), hourglass work and kinetic energy add up to the initial
// kinetic energy (the work terms are the ones the central difference scheme exchanges).
TEST(FemPlate, EnergyBudgetClosesInElastoplasticImpulse) {
  PushedOptions options(
      "-shell_plate_size 0.5,0.5 -shell_plate_cells 12,12 -shell_part_plate_thickness 0.005 "
      "-shell_initial_velocity 0,0,50 -shell_bc_edge_xmin clamped -shell_bc_edge_xmax clamped "
      "-shell_bc_edge_ymin clamped -shell_bc_edge_ymax clamped");
  undex::fem::ShellSettings settings;
  ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
  undex::fem::ShellSolver solver;
  ASSERT_EQ(solver.Setup(PETSC_COMM_WORLD, settings), 0);
  ASSERT_EQ(solver.Run(2e-3, -1), 0);
  const undex::fem::ShellEnergies& e = solver.energies();
  double plastic_strain;
  ASSERT_EQ(solver.MaxPlasticStrain(&plastic_strain), 0);
  const double total = e.kinetic + e.internal + e.hourglass - e.external_work;
  PetscPrintf(PETSC_COMM_WORLD,
              "impulse plate: deflection %.4g m, plastic strain %.3g, budget error %.3g%%\n",
              solver.monitor_displacements().back()[2], plastic_strain,
              100.0 * (total / e.initial_kinetic - 1.0));
  EXPECT_GT(plastic_strain, 0.01);
  EXPECT_GT(solver.monitor_displacements().back()[2], 5.0 * settings.thickness);
  EXPECT_NEAR(total / e.initial_kinetic, 1.0, 1e-4);
  EXPECT_LT(e.kinetic, 0.05 * e.initial_kinetic);  // the plate has been stopped by the plastic work
}

// Large rotations: a cantilever strip (L = 1 m, b = 0.1 m, t = 0.05 m, nu = 0) under an end
// moment M bends into a circular arc of radius R = E I / M; with M = 2 pi E I / L (a full
// circle, tip rotated by 2 pi) the tip returns to the root: x = R sin(2 pi) = 0, z = 0. The
// tip must be within 2% of L of the exact position. The moment is applied in
// 20 increments with dynamic relaxation. The moment keeps its global axis (an "axial" moment,
// non-conservative under out-of-plane rotations), so the out-of-plane dofs (uy, rx, rz) of both
// long edges -- all the nodes of the one-element-wide strip -- are fixed: the test is planar.
TEST(FemPlate, CantileverUnderEndMomentRollsIntoFullCircle) {
  PushedOptions options(
      "-shell_plate_size 1,0.1 -shell_plate_cells 40,1 -shell_part_plate_thickness 0.05 "
      "-material_steel_model elastic -material_steel_nu 0 -shell_damping 400 "
      "-shell_monitor_point 1,0,0 -shell_bc_edge_xmin clamped -shell_bc_edge_ymin uy,rx,rz "
      "-shell_bc_edge_ymax uy,rx,rz");
  undex::fem::ShellSettings settings;
  ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
  undex::fem::ShellSolver solver;
  ASSERT_EQ(solver.Setup(PETSC_COMM_WORLD, settings), 0);
  const double length = 1.0, width = 0.1, t = settings.thickness;
  const double bending_stiffness = settings.material.youngs_modulus * width * t * t * t / 12.0;
  const double angle = 2.0 * kPi;
  const double moment = angle * bending_stiffness / length;
  const int increments = 20;
  const double increment_time = 0.02;
  for (int i = 1; i <= increments + 10; ++i) {
    const double fraction = std::min(1.0, static_cast<double>(i) / increments);
    ASSERT_EQ(solver.SetExternalLoad([&](const double* x, double* f) {
      for (int d = 0; d < 6; ++d) f[d] = 0.0;
      if (std::fabs(x[0] - length) < 1e-9) f[4] = -0.5 * fraction * moment;  // two tip nodes
    }),
              0);
    ASSERT_EQ(solver.Run(i * increment_time, -1), 0);
  }
  const auto& tip = solver.monitor_displacements().back();
  const double radius = length / angle;
  const double tip_x = length + tip[0], tip_z = tip[2];
  const double expected_x = radius * std::sin(angle), expected_z = radius * (1.0 - std::cos(angle));
  const double error = std::hypot(tip_x - expected_x, tip_z - expected_z) / length;
  PetscPrintf(PETSC_COMM_WORLD,
              "cantilever end moment (tip rotation 2 pi): tip (%.4f, %.4f), exact (%.4f, %.4f), "
              "error %.3g%% of L\n",
              tip_x, tip_z, expected_x, expected_z, 100.0 * error);
  EXPECT_LT(error, 0.02);
}

// Erosion: a clamped plate hit hard enough to tear along its edges (failure strain lowered to
// 0.1) loses elements near the supports; the run stays finite, the energy budget (with the work
// done on the eroded elements kept in internal + hourglass) still closes; the same run with
// -fem_erosion_fraction 0 erodes nothing.
double RunTearingPlate(const std::string& extra, std::vector<std::array<double, 4>>* eroded,
                       undex::fem::ShellEnergies* energies) {
  PushedOptions options(
      "-shell_plate_size 0.5,0.5 -shell_plate_cells 12,12 -shell_part_plate_thickness 0.005 "
      "-shell_initial_velocity 0,0,150 -material_steel_failure_d1 0.1 -shell_bc_edge_xmin clamped "
      "-shell_bc_edge_xmax clamped -shell_bc_edge_ymin clamped -shell_bc_edge_ymax clamped " +
      extra);
  undex::fem::ShellSettings settings;
  if (undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings)) return NAN;
  undex::fem::ShellSolver solver;
  if (solver.Setup(PETSC_COMM_WORLD, settings)) return NAN;
  if (solver.Run(2e-3, -1)) return NAN;
  if (solver.ErodedElements(eroded)) return NAN;
  *energies = solver.energies();
  return solver.monitor_displacements().back()[2];
}

TEST(FemPlate, ErosionTearsPlateWithClosedBudget) {
  std::vector<std::array<double, 4>> eroded, none;
  undex::fem::ShellEnergies e, e_intact;
  const double deflection = RunTearingPlate("", &eroded, &e);
  const double intact = RunTearingPlate("-fem_erosion_fraction 0", &none, &e_intact);
  const double total = e.kinetic + e.internal + e.hourglass - e.external_work;
  PetscPrintf(PETSC_COMM_WORLD,
              "erosion: %zu elements eroded, centre %.4g m (no erosion %.4g m), budget error "
              "%.3g%%\n",
              eroded.size(), deflection, intact, 100.0 * (total / e.initial_kinetic - 1.0));
  ASSERT_TRUE(std::isfinite(deflection));
  EXPECT_GE(eroded.size(), 12u);
  EXPECT_EQ(none.size(), 0u);
  EXPECT_NEAR(total / e.initial_kinetic, 1.0, 1e-3);
  EXPECT_GT(e.eroded, 0.0);
  // Failure is at the supports: no eroded element in the middle half of the plate.
  for (const auto& record : eroded) {
    const double edge_distance = std::min({record[1], 0.5 - record[1], record[2], 0.5 - record[2]});
    EXPECT_LT(edge_distance, 0.125);
  }
}

// -fem_analysis static: Newton (SNES, LU, colored finite-difference Jacobian) on the same
// quarter plates: within 2% of Timoshenko's coefficients, and within 0.1% of the explicit
// dynamic-relaxation answer of the same mesh.
double StaticCentreDeflection(const std::string& support, int quarter_cells) {
  const std::string cells = std::to_string(quarter_cells);
  PushedOptions options(
      "-fem_analysis static -shell_plate_size 0.5,0.5 -shell_plate_cells " + cells + "," + cells +
      " -shell_part_plate_thickness 0.01 -material_steel_model elastic"
      " -shell_pressure 1000 -shell_monitor_point 0.5,0.5,0 -shell_bc_edge_xmin " +
      support + " -shell_bc_edge_ymin " + support +
      " -shell_bc_edge_xmax symmetry -shell_bc_edge_ymax symmetry");
  undex::fem::ShellSettings settings;
  if (undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings)) return NAN;
  undex::fem::ShellSolver solver;
  if (solver.Setup(PETSC_COMM_WORLD, settings)) return NAN;
  if (solver.SolveStatic(0.0)) return NAN;
  return solver.monitor_displacements().back()[2];
}

TEST(FemPlate, StaticAnalysisMatchesPlateTheoryAndExplicit) {
  const double rigidity = 210e9 * 1e-6 / (12.0 * (1.0 - 0.09));
  const double ss = StaticCentreDeflection("simply_supported", 8);
  const double clamped = StaticCentreDeflection("clamped", 8);
  const double ss_explicit = RelaxedCentreDeflection("simply_supported", 8, 600.0, 0.04);
  const double clamped_explicit = RelaxedCentreDeflection("clamped", 8, 1100.0, 0.03);
  PetscPrintf(PETSC_COMM_WORLD,
              "static (quarter 8x8): SS w = %.6g (explicit %.6g), clamped w = %.6g (explicit "
              "%.6g)\n",
              ss, ss_explicit, clamped, clamped_explicit);
  EXPECT_NEAR(ss / (0.00406 * 1000.0 / rigidity), 1.0, 0.02);
  EXPECT_NEAR(clamped / (0.00126 * 1000.0 / rigidity), 1.0, 0.02);
  EXPECT_NEAR(ss / ss_explicit, 1.0, 1e-3);
  EXPECT_NEAR(clamped / clamped_explicit, 1.0, 1e-3);
}

// Mass scaling: asking for twice the stable step on a uniform mesh multiplies every element's
// mass by 4 (reported as added mass 3 rho t A), doubles the step and halves the frequencies.
TEST(FemPlate, MassScalingReportsAddedMassAndSlowsThePlate) {
  double stable_step = 0.0;
  {
    PushedOptions options("-shell_plate_cells 16,16 -material_steel_model elastic");
    undex::fem::ShellSettings settings;
    ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
    undex::fem::ShellSolver solver;
    ASSERT_EQ(solver.Setup(PETSC_COMM_WORLD, settings), 0);
    stable_step = solver.time_step();
  }
  char target[64];
  std::snprintf(target, sizeof(target), "%.17g", 2.0 * stable_step);
  PushedOptions options(
      "-shell_plate_cells 16,16 -shell_part_plate_thickness 0.01 -material_steel_model elastic "
      "-fem_mass_scaling_dt " +
      std::string(target) +
      " -shell_bc_edge_xmin simply_supported -shell_bc_edge_xmax simply_supported "
      "-shell_bc_edge_ymin simply_supported -shell_bc_edge_ymax simply_supported");
  undex::fem::ShellSettings settings;
  ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
  undex::fem::ShellSolver solver;
  ASSERT_EQ(solver.Setup(PETSC_COMM_WORLD, settings), 0);
  const double plate_mass = settings.material.density * settings.thickness;  // a = b = 1
  EXPECT_NEAR(solver.added_mass(), 3.0 * plate_mass, 1e-6 * plate_mass);
  EXPECT_NEAR(solver.time_step(), 2.0 * stable_step, 1e-6 * stable_step);
  ASSERT_EQ(solver.SetInitialVelocity([&](const double* x, double* v) {
    for (int d = 0; d < 6; ++d) v[d] = 0.0;
    v[2] = 0.01 * std::sin(kPi * x[0]) * std::sin(kPi * x[1]);
  }),
            0);
  const double omega_exact =
      2.0 * kPi * kPi *
      std::sqrt(FlexuralRigidity(settings) / (settings.material.density * settings.thickness));
  const double scaled_period = 2.0 * 2.0 * kPi / omega_exact;
  ASSERT_EQ(solver.Run(1.2 * scaled_period, -1), 0);
  const auto& times = solver.monitor_times();
  const auto& u = solver.monitor_displacements();
  double crossing = NAN;
  for (size_t i = 2; i < times.size() && std::isnan(crossing); ++i)
    if (u[i - 1][2] > 0.0 && u[i][2] <= 0.0)
      crossing = times[i - 1] + u[i - 1][2] / (u[i - 1][2] - u[i][2]) * (times[i] - times[i - 1]);
  // First downward zero crossing at half a (scaled) period.
  EXPECT_NEAR(2.0 * crossing / scaled_period, 1.0, 0.02);
}

// -fem_analysis implicit (TSALPHA2, step 20x the explicit stable step) and the explicit scheme
// agree on a slow load: a clamped quarter plate under a pressure ramped over 2.2 periods of its
// first mode; the centre deflection histories agree within 2% of the static deflection.
std::vector<std::array<double, 3>> RampedPlateHistory(const std::string& analysis,
                                                      std::vector<double>* times) {
  PushedOptions options(
      "-fem_analysis " + analysis +
      " -shell_plate_size 0.5,0.5 -shell_plate_cells 6,6"
      " -shell_part_plate_thickness 0.01 -material_steel_model elastic"
      " -shell_pressure 1000 -shell_pressure_history ramp -shell_pressure_time 0.025"
      " -shell_monitor_point 0.5,0.5,0 -shell_bc_edge_xmin clamped"
      " -shell_bc_edge_ymin clamped -shell_bc_edge_xmax symmetry"
      " -shell_bc_edge_ymax symmetry");
  undex::fem::ShellSettings settings;
  if (undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings)) return {};
  undex::fem::ShellSolver solver;
  if (solver.Setup(PETSC_COMM_WORLD, settings)) return {};
  const PetscErrorCode error =
      analysis == "implicit" ? solver.RunImplicit(0.03) : solver.Run(0.03, -1, true);
  if (error) return {};
  *times = solver.monitor_times();
  return solver.monitor_displacements();
}

TEST(FemPlate, ImplicitAndExplicitAgreeOnSlowLoad) {
  std::vector<double> implicit_times, explicit_times;
  const auto implicit_history = RampedPlateHistory("implicit", &implicit_times);
  const auto explicit_history = RampedPlateHistory("explicit", &explicit_times);
  ASSERT_GT(implicit_history.size(), 50u);
  ASSERT_GT(explicit_history.size(), implicit_history.size());
  const double rigidity = 210e9 * 1e-6 / (12.0 * (1.0 - 0.09));
  const double static_deflection = 0.00126 * 1000.0 / rigidity;
  // Compare at every implicit step, interpolating the explicit history linearly.
  double worst = 0.0;
  size_t j = 1;
  for (size_t i = 0; i < implicit_times.size(); ++i) {
    const double t = implicit_times[i];
    while (j + 1 < explicit_times.size() && explicit_times[j] < t) ++j;
    const double fraction =
        (t - explicit_times[j - 1]) / (explicit_times[j] - explicit_times[j - 1]);
    const double w_explicit = explicit_history[j - 1][2] +
                              fraction * (explicit_history[j][2] - explicit_history[j - 1][2]);
    worst = std::max(worst, std::fabs(implicit_history[i][2] - w_explicit));
  }
  PetscPrintf(PETSC_COMM_WORLD,
              "implicit (%zu steps) vs explicit (%zu steps): largest difference %.3g%% of the "
              "static deflection; final %.6g vs %.6g\n",
              implicit_times.size() - 1, explicit_times.size() - 1,
              100.0 * worst / static_deflection, implicit_history.back()[2],
              explicit_history.back()[2]);
  EXPECT_LT(worst, 0.02 * static_deflection);
}

// Prescribed velocity: the edge_xmax nodes of a strip pulled at 1 m/s (edge_xmin clamped) move
// exactly 1 m/s x t; the middle of the strip follows, between the two ends.
TEST(FemPlate, PrescribedEdgeVelocityMovesTheEdgeExactly) {
  const char* const points[2] = {"1,0.2,0", "0.5,0.2,0"};
  double ux[2] = {NAN, NAN};  // at the pulled edge, at the middle
  for (int p = 0; p < 2; ++p) {
    const char* point = points[p];
    PushedOptions options(
        std::string("-shell_plate_size 1,0.4 -shell_plate_cells 10,4 -material_steel_model elastic "
                    "-shell_bc_edge_xmin clamped -shell_bc_edge_xmax_velocity 1,0,0 "
                    "-shell_monitor_point ") +
        point);
    undex::fem::ShellSettings settings;
    ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
    undex::fem::ShellSolver solver;
    ASSERT_EQ(solver.Setup(PETSC_COMM_WORLD, settings), 0);
    ASSERT_EQ(solver.Run(1e-3, -1, true), 0);
    ux[p] = solver.monitor_displacements().back()[0];
  }
  EXPECT_NEAR(ux[0], 1e-3, 1e-12);
  EXPECT_GT(ux[1], 0.1e-3);
  EXPECT_LT(ux[1], 0.9e-3);
}

// Pressure profiles: a free plate (no supports: the internal forces sum to zero) under a constant
// pressure P0 gains the momentum of the total load, sum_i m_i u_i = F dt^2 n (n + 1) / 2 after n
// symplectic-Euler steps. Gaussian P0 exp(-d^2/r^2), r = 0.1 m on a 1 m plate: F = P0 pi r^2
// (the centroid rule is spectrally accurate for a gaussian, the tails beyond the plate are
// e^-25); uniform: F = P0 a^2. Within 0.1% (measured 1e-6: the normals tilt only by w/a ~ 1e-5).
TEST(FemPlate, PressureProfilesLoadTheTotalForce) {
  for (const bool gaussian : {true, false}) {
    PushedOptions options(std::string("-shell_plate_cells 20,20 -shell_part_plate_thickness 0.01 "
                                      "-material_steel_model elastic -shell_pressure 1e5 ") +
                          (gaussian ? "-shell_pressure_profile gaussian -shell_pressure_radius 0.1 "
                                      "-shell_pressure_centre 0.5,0.5,0"
                                    : "-shell_pressure_profile uniform"));
    undex::fem::ShellSettings settings;
    ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
    undex::fem::ShellSolver solver;
    ASSERT_EQ(solver.Setup(PETSC_COMM_WORLD, settings), 0);
    ASSERT_EQ(solver.Run(2e-4, -1), 0);
    std::vector<double> corners, velocities, plastic_strain, damage, eroded, resultants;
    ASSERT_EQ(
        solver.CellFields(&corners, &velocities, &plastic_strain, &damage, &eroded, &resultants),
        0);
    // Lumped masses are a quarter of each cell's mass per corner: sum m_i u_i over the cells.
    const double cell_mass = settings.material.density * settings.thickness * (1.0 / 400.0);
    double momentum_moment = 0.0, centre_over_edge = 0.0;
    for (size_t cell = 0; cell < eroded.size(); ++cell)
      for (int i = 0; i < 4; ++i)
        momentum_moment += 0.25 * cell_mass * corners[12 * cell + 3 * i + 2];
    const double n = static_cast<double>(solver.steps()), dt = solver.time_step();
    const double force = gaussian ? 1e5 * kPi * 0.01 : 1e5 * 1.0;
    const double expected = force * dt * dt * n * (n + 1.0) / 2.0;
    centre_over_edge = solver.monitor_displacements().back()[2];
    PetscPrintf(PETSC_COMM_WORLD,
                "pressure profile %s: sum m u_z = %.6g, expected %.6g (%+.3f%%), centre w %.4g\n",
                gaussian ? "gaussian" : "uniform", momentum_moment, expected,
                100.0 * (momentum_moment / expected - 1.0), centre_over_edge);
    EXPECT_NEAR(momentum_moment / expected, 1.0, 0.001);
    EXPECT_GT(centre_over_edge, 0.0);
  }
}

}  // namespace

// Triangles (-shell_plate_elements triangle: each quad split in two along its a-c diagonal; DSG
// shear with the stabilisation alpha = 0.1) on the same quarter plates by dynamic relaxation: the
// centre deflection converges on 4x4, 8x8, 16x16 quarter cells (x 2 triangles) and is within 3%
// of Timoshenko's coefficients from 8x8 on (measured -1.40% / -0.69% at 8x8, -0.05% / +0.36% at
// 16x16; the one-point shear without the gaps locked: -30% at 16x16).
TEST(FemPlateTriangle, StaticDeflectionsConvergeToPlateTheory) {
  const double rigidity = 210e9 * 1e-6 / (12.0 * (1.0 - 0.09));
  std::vector<double> ss_errors, clamped_errors;
  for (int cells : {4, 8, 16}) {
    const double ss = RelaxedCentreDeflection("simply_supported", cells, 600.0, 0.04,
                                              "-shell_plate_elements triangle");
    const double clamped =
        RelaxedCentreDeflection("clamped", cells, 1100.0, 0.03, "-shell_plate_elements triangle");
    ss_errors.push_back(ss / (0.00406 * 1000.0 / rigidity) - 1.0);
    clamped_errors.push_back(clamped / (0.00126 * 1000.0 / rigidity) - 1.0);
    PetscPrintf(PETSC_COMM_WORLD,
                "triangles, quarter %dx%d (x2): SS error %+.3f%%, clamped error %+.3f%%\n", cells,
                cells, 100.0 * ss_errors.back(), 100.0 * clamped_errors.back());
  }
  for (int m = 1; m < 3; ++m) {
    EXPECT_NEAR(ss_errors[m], 0.0, 0.03);
    EXPECT_NEAR(clamped_errors[m], 0.0, 0.03);
  }
  EXPECT_LT(std::fabs(ss_errors[1]), std::fabs(ss_errors[0]));
  EXPECT_LT(std::fabs(clamped_errors[1]), std::fabs(clamped_errors[0]));
}

// First natural frequency of the simply supported square plate of 16 x 16 x 2 triangles (as the
// quad test above): within 3% of omega = 2 pi^2 / a^2 sqrt(D / (rho t)).
TEST(FemPlateTriangle, SimplySupportedFirstFrequencyWithinThreePercent) {
  PushedOptions options(
      "-shell_plate_cells 16,16 -shell_plate_elements triangle -shell_part_plate_thickness 0.01 "
      "-material_steel_model elastic "
      "-shell_bc_edge_xmin simply_supported -shell_bc_edge_xmax simply_supported "
      "-shell_bc_edge_ymin simply_supported -shell_bc_edge_ymax simply_supported");
  undex::fem::ShellSettings settings;
  ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
  undex::fem::ShellSolver solver;
  ASSERT_EQ(solver.Setup(PETSC_COMM_WORLD, settings), 0);
  const double a = settings.plate.size[0];
  EXPECT_NEAR(solver.total_mass(), settings.material.density * 0.01 * a * a, 1e-9 * 78.5);
  ASSERT_EQ(solver.SetInitialVelocity([&](const double* x, double* v) {
    for (int d = 0; d < 6; ++d) v[d] = 0.0;
    v[2] = 0.01 * std::sin(kPi * x[0] / a) * std::sin(kPi * x[1] / a);
  }),
            0);
  const double omega_exact =
      2.0 * kPi * kPi / (a * a) *
      std::sqrt(FlexuralRigidity(settings) / (settings.material.density * settings.thickness));
  const double period_exact = 2.0 * kPi / omega_exact;
  ASSERT_EQ(solver.Run(2.2 * period_exact, -1), 0);
  const auto& times = solver.monitor_times();
  const auto& u = solver.monitor_displacements();
  std::vector<double> crossings;
  for (size_t i = 2; i < times.size(); ++i) {
    if (u[i - 1][2] > 0.0 && u[i][2] <= 0.0) {
      const double fraction = u[i - 1][2] / (u[i - 1][2] - u[i][2]);
      crossings.push_back(times[i - 1] + fraction * (times[i] - times[i - 1]));
    }
  }
  ASSERT_GE(crossings.size(), 2u);
  const double omega = 2.0 * kPi / (crossings[1] - crossings[0]);
  PetscPrintf(PETSC_COMM_WORLD,
              "SS plate 16x16x2 triangles: omega = %.6g rad/s, exact %.6g, error %.3g%%\n", omega,
              omega_exact, 100.0 * (omega / omega_exact - 1.0));
  EXPECT_NEAR(omega / omega_exact, 1.0, 0.03);
}

// Energy conservation as for the quads: a clamped plate of 12 x 12 x 2 triangles given a uniform
// velocity keeps kinetic + internal within 1% of the initial kinetic energy over 5 periods; no
// hourglass energy.
TEST(FemPlateTriangle, ElasticEnergyConserved) {
  PushedOptions options(
      "-shell_plate_cells 12,12 -shell_plate_elements triangle -shell_part_plate_thickness 0.01 "
      "-material_steel_model elastic -shell_initial_velocity 0,0,0.05 -shell_bc_edge_xmin clamped "
      "-shell_bc_edge_xmax clamped -shell_bc_edge_ymin clamped -shell_bc_edge_ymax clamped");
  undex::fem::ShellSettings settings;
  ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
  undex::fem::ShellSolver solver;
  ASSERT_EQ(solver.Setup(PETSC_COMM_WORLD, settings), 0);
  const double a = settings.plate.size[0];
  const double omega =
      35.99 / (a * a) *
      std::sqrt(FlexuralRigidity(settings) / (settings.material.density * settings.thickness));
  const double period = 2.0 * kPi / omega;
  double worst_error = 0.0, max_internal = 0.0;
  for (int chunk = 1; chunk <= 40; ++chunk) {
    ASSERT_EQ(solver.Run(chunk * 0.125 * period, -1), 0);
    const undex::fem::ShellEnergies& e = solver.energies();
    const double total = e.kinetic + e.internal + e.hourglass - e.external_work;
    worst_error = std::max(worst_error, std::fabs(total - e.initial_kinetic) / e.initial_kinetic);
    max_internal = std::max(max_internal, e.internal);
  }
  const undex::fem::ShellEnergies& e = solver.energies();
  PetscPrintf(PETSC_COMM_WORLD, "clamped plate, triangles, 5 periods: worst energy error %.3g%%\n",
              100.0 * worst_error);
  EXPECT_LE(worst_error, 0.01);
  EXPECT_EQ(e.hourglass, 0.0);
  EXPECT_GT(max_internal, 0.3 * e.initial_kinetic);
}
