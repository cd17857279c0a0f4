// Verification of the SPH shell against the same answers as the FEM shell: static deflections of
// clamped and simply supported plates under uniform pressure (by dynamic relaxation), the simply
// supported plate's first frequency, the energy balance, and their convergence in the spacing.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/sph_shell_model.hpp"
#include "fem/shell_solver.hpp"
#include "sph_shell/sph_shell_solver.hpp"
#include "support/scoped_options.hpp"
#include "support/shell_meshes.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

using undex::test_support::PushedOptions;

// The plate's shell settings and SPH model from the options (the application's path).
struct SphPlate {
  undex::fem::ShellSettings settings;
  undex::sph_shell::ShellModel model;
  undex::sph_shell::ShellNumerics numerics;
  double rigidity = 0.0;  // D = E t^3 / (12 (1 - nu^2))
};

// (UNDEX_SPH_SHELL_OPTIONS, if set, is appended: other numerics for the docs' figures.)
void MakePlate(const std::string& options, SphPlate* plate) {
  const char* extra = std::getenv("UNDEX_SPH_SHELL_OPTIONS");
  PushedOptions pushed(options + " " + (extra ? extra : ""));
  ASSERT_EQ(undex::fem::ReadShellStructure(PETSC_COMM_WORLD, &plate->settings), 0);
  ASSERT_EQ(undex::BuildSphShellModel(PETSC_COMM_WORLD, plate->settings, &plate->model), 0);
  ASSERT_EQ(undex::ReadSphShellNumerics(PETSC_COMM_WORLD, plate->settings, &plate->numerics), 0);
  const auto& material = plate->settings.material;
  plate->rigidity = material.youngs_modulus * std::pow(plate->settings.thickness, 3) /
                    (12.0 * (1.0 - material.poisson_ratio * material.poisson_ratio));
}

std::string EdgeConditions(const std::string& condition) {
  std::string text;
  for (const char* edge : {"xmin", "xmax", "ymin", "ymax"})
    text += std::string(" -shell_bc_edge_") + edge + " " + condition;
  return text;
}

// Static centre deflection under uniform pressure q by dynamic relaxation: the pressure ramps
// over two first-mode periods, the mass-proportional damping is near critical for the first mode,
// and the run ends after 12 periods.
double StaticDeflection(const std::string& condition, int cells, double q, double* reference) {
  SphPlate plate;
  const double omega_guess = 100.0;  // replaced below
  (void)omega_guess;
  MakePlate("-shell_plate_cells " + std::to_string(cells) + "," + std::to_string(cells) +
                " -shell_part_plate_thickness 0.01 -material_steel_model elastic " +
                EdgeConditions(condition),
            &plate);
  const double a = plate.settings.plate.size[0];
  const double areal_mass = plate.settings.material.density * plate.settings.thickness;
  const double lambda = condition == "clamped" ? 35.99 : 2.0 * kPi * kPi;
  const double omega = lambda / (a * a) * std::sqrt(plate.rigidity / areal_mass);
  const double period = 2.0 * kPi / omega;
  plate.model.damping = omega;
  const double ramp = 2.0 * period;
  plate.model.pressure = [q, ramp](const double*, double t) { return q * std::min(1.0, t / ramp); };
  undex::sph_shell::SphShellSolver solver;
  EXPECT_EQ(solver.Setup(PETSC_COMM_WORLD, plate.model, plate.numerics), 0);
  EXPECT_EQ(solver.Run(6.0 * period, -1, false), 0);
  *reference = (condition == "clamped" ? 0.00126 : 0.00406) * q * std::pow(a, 4) / plate.rigidity;
  return solver.monitor_displacements().back()[2];
}

// Clamped: 0.00126 q a^4 / D; simply supported (ux, uy, uz held): 0.00406 q a^4 / D
// (Timoshenko & Woinowsky-Krieger), a/t = 100. Both within 3% at 24 x 24 cells (25 x 25
// particles); the simply supported error falls with the spacing.
TEST(SphShell, ClampedPlateUnderPressureWithinThreePercent) {
  std::vector<double> errors;
  for (int cells : {12, 24}) {
    double reference;
    const double w = StaticDeflection("clamped", cells, 1e3, &reference);
    errors.push_back(w / reference - 1.0);
    PetscPrintf(PETSC_COMM_WORLD, "clamped %dx%d: w = %.6g m, reference %.6g, error %+.3g%%\n",
                cells, cells, w, reference, 100.0 * errors.back());
  }
  EXPECT_LT(std::fabs(errors.back()), 0.03);
}

TEST(SphShell, SimplySupportedPlateUnderPressureConverges) {
  std::vector<double> errors;
  for (int cells : {12, 24}) {
    double reference;
    const double w = StaticDeflection("simply_supported", cells, 1e3, &reference);
    errors.push_back(w / reference - 1.0);
    PetscPrintf(PETSC_COMM_WORLD,
                "simply supported %dx%d: w = %.6g m, reference %.6g, error %+.3g%%\n", cells, cells,
                w, reference, 100.0 * errors.back());
  }
  EXPECT_LT(std::fabs(errors.back()), 0.03);
  EXPECT_LT(std::fabs(errors.back()), 0.5 * std::fabs(errors.front()));
}

// First natural frequency of a simply supported square plate started in its first mode shape
// (Kirchhoff: omega = 2 pi^2 / a^2 sqrt(D / (rho t))), from the zero crossings of the centre
// deflection; the elastic energy balance closes over the run.
double FirstFrequencyError(int cells, double* energy_error) {
  SphPlate plate;
  MakePlate("-shell_plate_cells " + std::to_string(cells) + "," + std::to_string(cells) +
                " -shell_part_plate_thickness 0.01 -material_steel_model elastic" +
                EdgeConditions("simply_supported"),
            &plate);
  const double a = plate.settings.plate.size[0];
  for (long i = 0; i < plate.model.n_particles(); ++i) {
    const double* x = &plate.model.position[3 * i];
    plate.model.velocity[3 * i + 2] = 0.01 * std::sin(kPi * x[0] / a) * std::sin(kPi * x[1] / a);
  }
  const double omega_exact =
      2.0 * kPi * kPi / (a * a) *
      std::sqrt(plate.rigidity / (plate.settings.material.density * plate.settings.thickness));
  undex::sph_shell::SphShellSolver solver;
  EXPECT_EQ(solver.Setup(PETSC_COMM_WORLD, plate.model, plate.numerics), 0);
  EXPECT_EQ(solver.Run(2.2 * 2.0 * kPi / omega_exact, -1, false), 0);
  const auto& times = solver.monitor_times();
  const auto& u = solver.monitor_displacements();
  std::vector<double> crossings;
  for (std::size_t i = 2; i < times.size(); ++i)
    if (u[i - 1][2] > 0.0 && u[i][2] <= 0.0) {
      const double fraction = u[i - 1][2] / (u[i - 1][2] - u[i][2]);
      crossings.push_back(times[i - 1] + fraction * (times[i] - times[i - 1]));
    }
  EXPECT_GE(crossings.size(), 2u);
  if (crossings.size() < 2) return NAN;
  const auto& e = solver.energies();
  *energy_error =
      (e.kinetic + e.internal + e.mode_control - e.external_work) / e.initial_kinetic - 1.0;
  const double omega = 2.0 * kPi / (crossings[1] - crossings[0]);
  return omega / omega_exact - 1.0;
}

TEST(SphShell, SimplySupportedFirstFrequencyConverges) {
  std::vector<double> errors;
  for (int cells : {12, 24}) {
    double energy_error = 0.0;
    errors.push_back(FirstFrequencyError(cells, &energy_error));
    PetscPrintf(PETSC_COMM_WORLD,
                "SS plate %dx%d: first frequency error %+.3g%%, energy balance %+.2e\n", cells,
                cells, 100.0 * errors.back(), energy_error);
    EXPECT_LT(std::fabs(energy_error), 1e-3);
  }
  EXPECT_LT(std::fabs(errors.back()), 0.03);
  EXPECT_LT(std::fabs(errors.back()), 0.5 * std::fabs(errors.front()));
}

// cases/plate_impulse (a clamped 0.5 m, 5 mm mild-steel plate given 50 m/s) on the same 24 x 24
// cells: the SPH shell's peak and final centre deflections within 5% of the FEM shell's.
// Peak and final centre deflections of the SPH shell and of the FEM shell under the same options.
void CompareWithTheFemShell(const std::string& options, double end_time, const char* name) {
  auto peak_and_final = [](const std::vector<std::array<double, 3>>& history) {
    double peak = 0.0;
    for (const auto& u : history) peak = std::max(peak, u[2]);
    return std::array<double, 2>{peak, history.back()[2]};
  };
  SphPlate plate;
  MakePlate(options, &plate);
  undex::sph_shell::SphShellSolver sph;
  ASSERT_EQ(sph.Setup(PETSC_COMM_WORLD, plate.model, plate.numerics), 0);
  ASSERT_EQ(sph.Run(end_time, -1, true), 0);
  std::array<double, 2> fem_figures;
  {
    PushedOptions pushed(options);
    undex::fem::ShellSettings settings;
    ASSERT_EQ(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings), 0);
    undex::fem::ShellSolver fem;
    ASSERT_EQ(fem.Setup(PETSC_COMM_WORLD, settings), 0);
    ASSERT_EQ(fem.Run(end_time, -1, true), 0);
    fem_figures = peak_and_final(fem.monitor_displacements());
  }
  const std::array<double, 2> sph_figures = peak_and_final(sph.monitor_displacements());
  PetscPrintf(PETSC_COMM_WORLD,
              "%s: peak %.4g mm (FEM %.4g, %+.2f%%), final %.4g mm (FEM %.4g, %+.2f%%)\n", name,
              1e3 * sph_figures[0], 1e3 * fem_figures[0],
              100.0 * (sph_figures[0] / fem_figures[0] - 1.0), 1e3 * sph_figures[1],
              1e3 * fem_figures[1], 100.0 * (sph_figures[1] / fem_figures[1] - 1.0));
  EXPECT_NEAR(sph_figures[0] / fem_figures[0], 1.0, 0.05);
  EXPECT_NEAR(sph_figures[1] / fem_figures[1], 1.0, 0.05);
}

TEST(SphShell, PlateImpulseAgreesWithTheFemShell) {
  CompareWithTheFemShell(
      "-shell_plate_size 0.5,0.5 -shell_plate_cells 24,24 -shell_part_plate_thickness 0.005 "
      "-shell_initial_velocity 0,0,50" +
          EdgeConditions("clamped"),
      4e-3, "plate impulse 24x24");
}

// The charge's load law (-shell_pressure_profile charge): 50 g of TNT 0.1 m below the centre of a
// clamped 0.5 m, 5 mm plate, to 1 ms; within 5% of the FEM shell.
TEST(SphShell, ChargeLoadAgreesWithTheFemShell) {
  CompareWithTheFemShell(
      "-shell_plate_size 0.5,0.5 -shell_plate_cells 20,20 -shell_part_plate_thickness 0.005 "
      "-shell_pressure_profile charge -shell_charge_mass 0.05 -shell_charge_centre 0.25,0.25,-0.1" +
          EdgeConditions("clamped"),
      1e-3, "charge 50 g at 0.1 m, 20x20");
}

// Fracture: a clamped 0.5 m, 5 mm plate under a centred gaussian impulse (3 GPa e^(-t/20 us),
// radius 40 mm) strong enough to tear. The first bonds break inside the loaded area, the hole
// (the failed particles' reference area) changes by less than 15% from 24^2 to 48^2 cells, no
// particle leaves faster than the impulse can drive it, nothing is NaN, and the energy budget
// closes within 1% of the work done.
struct FractureResult {
  double hole_area = NAN, first_break_radius = NAN, fastest = NAN, budget = NAN;
  long broken = 0;
};

FractureResult RunTearingPlate(int cells) {
  SphPlate plate;
  MakePlate("-shell_plate_size 0.5,0.5 -shell_plate_cells " + std::to_string(cells) + "," +
                std::to_string(cells) +
                " -shell_part_plate_thickness 0.005 -shell_pressure 3e9 "
                "-shell_pressure_history exponential -shell_pressure_time 2e-5 "
                "-shell_pressure_profile gaussian -shell_pressure_radius 0.04" +
                EdgeConditions("clamped"),
            &plate);
  FractureResult result;
  undex::sph_shell::SphShellSolver solver;
  if (solver.Setup(PETSC_COMM_WORLD, plate.model, plate.numerics)) return result;
  if (solver.Run(3e-4, -1, true)) return result;
  double crack_length = 0.0;
  if (solver.BrokenBonds(&result.broken, &crack_length)) return result;
  const std::vector<char> failed = solver.OwnedFailed();
  double area = 0.0;
  for (std::size_t i = 0; i < failed.size(); ++i)
    if (failed[i]) area += plate.model.area[solver.owned_global()[i]];
  MPI_Allreduce(&area, &result.hole_area, 1, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  const double* where = solver.first_break_position();
  result.first_break_radius = std::hypot(where[0] - 0.25, where[1] - 0.25);
  std::vector<double> x, u, v, n, plastic, damage, resultants;
  solver.OutputFields(&x, &u, &v, &n, &plastic, &damage, &resultants);
  double fastest = 0.0;
  for (std::size_t i = 0; i + 2 < v.size(); i += 3)
    fastest = std::max(fastest, std::sqrt(v[i] * v[i] + v[i + 1] * v[i + 1] + v[i + 2] * v[i + 2]));
  MPI_Allreduce(&fastest, &result.fastest, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  const auto& e = solver.energies();
  result.budget =
      (e.kinetic + e.internal + e.mode_control - e.external_work + e.damped - e.initial_kinetic) /
      e.external_work;
  return result;
}

TEST(SphShell, CentredImpulseTearsAHoleThatConverges) {
  const FractureResult coarse = RunTearingPlate(24), fine = RunTearingPlate(48);
  // The impulse per area at the centre, P theta / (rho t), bounds the particles' speed.
  const double impulse_speed = 3e9 * 2e-5 / (7850.0 * 0.005);
  for (const FractureResult& r : {coarse, fine}) {
    PetscPrintf(PETSC_COMM_WORLD,
                "tearing plate: %ld broken bonds, hole %.5g m^2 (equivalent radius %.4g mm), "
                "first break %.4g mm from the centre, fastest particle %.4g m/s (impulse %.4g), "
                "budget %+.2e\n",
                r.broken, r.hole_area, 1e3 * std::sqrt(r.hole_area / kPi),
                1e3 * r.first_break_radius, r.fastest, impulse_speed, r.budget);
    EXPECT_GT(r.broken, 0);
    EXPECT_LT(r.first_break_radius, 2.0 * 0.04);
    EXPECT_LT(r.fastest, impulse_speed);
    EXPECT_LT(std::fabs(r.budget), 0.01);
  }
  EXPECT_NEAR(fine.hole_area / coarse.hole_area, 1.0, 0.15);
}

// A curved shell from a Gmsh mesh: the Scordelis-Lo roof (R = 25, L = 50, 40 degrees, t = 0.25,
// E = 4.32e8, nu = 0, 90 per area downward, in the linear range: the load times 1e-4), quarter
// model, by dynamic relaxation (damping 3/s, 30 s): the deflection at the free edge's midside
// against 0.3024 (MacNeal & Harder 1985). A curved reference is force free only because the mode
// control acts on the change of its defects (theory/sph_shell.md).
double SphRoofRatio(int cells) {
  undex::test_support::StructuredShellMesh mesh;
  const double radius = 25.0, half_angle = 40.0 * kPi / 180.0;
  mesh.surface = [=](double u, double v) {
    const double phi = v * half_angle;
    return std::array<double, 3>{u * 25.0, radius * std::sin(phi), radius * std::cos(phi)};
  };
  mesh.cells_u = mesh.cells_v = cells;
  mesh.edge_names = {"midspan", "diaphragm", "crown", "free_edge"};
  const std::string path =
      undex::test_support::WriteStructuredShellMesh("sph_roof" + std::to_string(cells), mesh);
  char monitor[96];
  std::snprintf(monitor, sizeof(monitor), "0,%.17g,%.17g", radius * std::sin(half_angle),
                radius * std::cos(half_angle));
  SphPlate plate;
  MakePlate("-shell_mesh " + path +
                " -shell_part_shell_thickness 0.25 -shell_part_shell_material roof "
                "-material_roof_model elastic -material_roof_E 4.32e8 -material_roof_nu 0 "
                "-material_roof_rho 360 -shell_area_load 0,0,-0.009 -shell_bc_diaphragm uy,uz "
                "-shell_bc_midspan ux,ry,rz -shell_bc_crown uy,rx,rz -shell_damping 3 "
                "-shell_monitor_point " +
                monitor,
            &plate);
  undex::sph_shell::SphShellSolver solver;
  if (solver.Setup(PETSC_COMM_WORLD, plate.model, plate.numerics)) return NAN;
  if (solver.Run(30.0, -1, true)) return NAN;
  return -solver.monitor_displacements().back()[2] / 1e-4 / 0.3024;
}

TEST(SphShell, ScordelisLoRoofFromAGmshMeshConverges) {
  std::vector<double> errors;
  // (Other levels: UNDEX_SPH_ROOF_CELLS, one level, no asserts on convergence.)
  std::vector<int> levels = {8, 16};
  if (std::getenv("UNDEX_SPH_ROOF_CELLS"))
    levels = {std::atoi(std::getenv("UNDEX_SPH_ROOF_CELLS"))};
  for (int cells : levels) {
    const double ratio = SphRoofRatio(cells);
    errors.push_back(ratio - 1.0);
    PetscPrintf(PETSC_COMM_WORLD, "SPH Scordelis-Lo %dx%d: w_A / 0.3024 = %.4f\n", cells, cells,
                ratio);
  }
  if (errors.size() < 2) return;
  // Too soft on coarse meshes, the error falls by more than half per halving of the spacing.
  EXPECT_LT(std::fabs(errors[1]), 0.5 * std::fabs(errors[0]));
  EXPECT_LT(std::fabs(errors[1]), 0.2);
}

// A cantilever strip (L = 1, b = 0.1, t = 0.05, nu = 0, its long edges held by symmetry: uy,
// rx, rz) under an end moment 2 pi EI / L, applied over 10 increments and held (damping 300/s):
// the exact answer is a full circle, the tip back at the root. Returns the tip's distance from
// (0, 0) over L. Options: the gradient and any UNDEX_SPH_SHELL_OPTIONS; UNDEX_SPH_CANTILEVER_ANGLE
// sets another tip rotation (the distance is then from the exact circle's tip).
double CantileverTipError(const std::string& cells, const std::string& options) {
  SphPlate plate;
  MakePlate(
      "-shell_plate_size 1,0.1 -shell_plate_cells " + cells +
          " -shell_part_plate_thickness 0.05 "
          "-material_steel_model elastic -material_steel_nu 0 -shell_monitor_point 1,0,0 "
          "-shell_bc_edge_xmin clamped -shell_bc_edge_ymin uy,rx,rz -shell_bc_edge_ymax uy,rx,rz " +
          options,
      &plate);
  const double length = 1.0, width = 0.1, t = plate.settings.thickness;
  const double bending_stiffness =
      plate.settings.material.youngs_modulus * width * t * t * t / 12.0;
  const double angle = std::getenv("UNDEX_SPH_CANTILEVER_ANGLE")
                           ? std::atof(std::getenv("UNDEX_SPH_CANTILEVER_ANGLE"))
                           : 2.0 * kPi,
               moment = angle * bending_stiffness / length;
  plate.model.damping = 300.0;
  undex::sph_shell::SphShellSolver solver;
  if (solver.Setup(PETSC_COMM_WORLD, plate.model, plate.numerics)) return NAN;
  // The tip particles share the moment by their areas.
  double tip_area = 0.0;
  for (long i = 0; i < plate.model.n_particles(); ++i)
    if (std::fabs(plate.model.position[3 * i] - length) < 1e-9) tip_area += plate.model.area[i];
  const int increments = 10;
  for (int step = 1; step <= increments + 5; ++step) {
    const double fraction = std::min(1.0, static_cast<double>(step) / increments);
    std::vector<double> moments(3 * solver.owned_particles(), 0.0);
    for (long i = 0; i < solver.owned_particles(); ++i) {
      const long g = solver.owned_global()[i];
      if (std::fabs(plate.model.position[3 * g] - length) < 1e-9)
        moments[3 * i + 1] = -fraction * moment * plate.model.area[g] / tip_area;
    }
    solver.SetOwnedPointMoments(moments);
    if (solver.Run(step * 0.015, -1, false)) return NAN;
  }
  const auto& tip = solver.monitor_displacements().back();
  const double tip_x = length + tip[0], tip_z = tip[2];
  const double radius = length / angle;
  PetscPrintf(PETSC_COMM_WORLD,
              "SPH cantilever %s %s, tip rotation %.4g: tip (%.4f, %.6f), exact (%.4f, %.6f)\n",
              cells.c_str(), options.c_str(), angle, tip_x, tip_z, radius * std::sin(angle),
              radius * (1.0 - std::cos(angle)));
  return std::hypot(tip_x - radius * std::sin(angle), tip_z - radius * (1.0 - std::cos(angle))) /
         length;
}

// With the quadratic fit's gradients the strip rolls up within 3% at 40 x 4 cells and the error
// falls by more than half from 20 x 2 (3 particles across, the fewest allowed). With the default
// corrected gradients the mode control resists the bending at the strip's one-sided edges
// (docs/verification.md: 4.0 / 9.7 / 11.9% of L at 20 x 2 / 20 x 4 / 40 x 4). (At 80 x 8, the
// thickness four spacings, either gradient stops unstable two thirds of the way.)
TEST(SphShell, CantileverWithQuadraticGradientsRollsIntoFullCircle) {
  const double coarse = CantileverTipError("20,2", "-sph_shell_gradient quadratic");
  const double fine = CantileverTipError("40,4", "-sph_shell_gradient quadratic");
  PetscPrintf(PETSC_COMM_WORLD,
              "SPH cantilever, quadratic gradients: tip error %.3g / %.3g%% of L\n", 100.0 * coarse,
              100.0 * fine);
  EXPECT_LT(fine, 0.03);
  EXPECT_LT(fine, 0.5 * coarse);
}

// Other levels and the default gradient, for the docs: UNDEX_SPH_CANTILEVER_CELLS (and
// UNDEX_SPH_SHELL_OPTIONS); run with --gtest_also_run_disabled_tests.
TEST(SphShell, DISABLED_CantileverAtOneLevel) {
  const char* cells = std::getenv("UNDEX_SPH_CANTILEVER_CELLS");
  const double error = CantileverTipError(cells ? cells : "20,4", "");
  PetscPrintf(PETSC_COMM_WORLD, "SPH cantilever: tip error %.3g%% of L\n", 100.0 * error);
  EXPECT_TRUE(std::isfinite(error));
}

}  // namespace
