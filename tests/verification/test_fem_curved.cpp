// Verification of the FEM shell on curved and folded structures against published answers:
// the Scordelis–Lo roof, the pinched cylinder with rigid diaphragms, the pinched hemisphere with
// an 18 degree hole (MacNeal & Harder 1985, Finite Elem. Anal. Des. 1), the twisted beam, and a
// T-section cantilever (a right-angle junction, as in a stiffener) against beam theory. Meshes are
// written by the test (tests/support/shell_meshes.hpp). The published answers are linear: the
// loads are scaled down so that the geometrically nonlinear solver answers in its linear range,
// and the displacements scaled back. UNDEX_FEM_CURVED_STUDY=1 adds the finer meshes of
// docs/verification/fem.md.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "fem/shell_solver.hpp"
#include "support/scoped_options.hpp"
#include "support/shell_meshes.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;
using undex::test_support::PushedOptions;
using undex::test_support::StructuredShellMesh;
using undex::test_support::WriteStructuredShellMesh;

bool FullStudy() {
  return std::getenv("UNDEX_FEM_CURVED_STUDY") != nullptr;
}

struct ShellRun {
  bool ok = false;
  std::vector<std::pair<std::string, std::array<double, 3>>> points;  // one-node sets
  std::vector<PetscInt> newton_iterations;
  PetscInt steps = 0;
  std::array<double, 3> At(const std::string& name) const {
    for (const auto& [set, u] : points)
      if (set == name) return u;
    return {NAN, NAN, NAN};
  }
};

// Static (-fem_analysis static in the options) or explicit run to end_time.
ShellRun RunShell(const std::string& options_text, double end_time = 0.0) {
  PushedOptions options(options_text);
  ShellRun run;
  undex::fem::ShellSettings settings;
  if (undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings)) return run;
  undex::fem::ShellSolver solver;
  if (solver.Setup(PETSC_COMM_WORLD, settings)) return run;
  if (settings.analysis == undex::fem::ShellAnalysis::kStatic) {
    if (solver.SolveStatic(1.0)) return run;
    run.newton_iterations = solver.static_newton_iterations();
  } else if (solver.Run(end_time, -1)) {
    return run;
  }
  if (solver.PointDisplacements(&run.points)) return run;
  run.steps = solver.steps();
  run.ok = true;
  return run;
}

// ---------------------------------------------------------------------------------------------
// Scordelis–Lo roof: R = 25, L = 50, 40 degree half-angle, t = 0.25, E = 4.32e8, nu = 0, 90 per
// unit area downward; axis along x, crown on the z axis. Quarter model x in [0, 25] (midspan
// x = 0, diaphragm x = 25), phi in [0, 40 deg] from the crown. Diaphragm: uy = uz = 0 (ux and the
// rotations free); symmetry x = 0: ux, ry, rz; symmetry at the crown y = 0: uy, rx, rz. Answer:
// vertical deflection 0.3024 at the midside of the free edge (point A: x = 0, phi = 40 deg).

constexpr double kRoofAnswer = 0.3024;
constexpr double kRoofLoadScale = 1e-4;  // 90e-4 per unit area: the linear range

std::string RoofMesh(int cells, bool triangles) {
  StructuredShellMesh mesh;
  const double radius = 25.0, half_length = 25.0, half_angle = 40.0 * kPi / 180.0;
  mesh.surface = [=](double u, double v) {
    const double phi = v * half_angle;
    return std::array<double, 3>{u * half_length, radius * std::sin(phi), radius * std::cos(phi)};
  };
  mesh.cells_u = mesh.cells_v = cells;
  mesh.triangles = triangles;
  mesh.edge_names = {"midspan", "diaphragm", "crown", "free_edge"};
  mesh.point_names = {{"point_a", 0, cells}};
  return WriteStructuredShellMesh("roof" + std::to_string(cells) + (triangles ? "_triangles" : ""),
                                  mesh);
}

std::string RoofOptionsOnMesh(const std::string& mesh, double load_scale) {
  char load[64];
  std::snprintf(load, sizeof(load), "0,0,%.17g", -90.0 * load_scale);
  return "-shell_mesh " + mesh +
         " -shell_part_shell_thickness 0.25 -shell_part_shell_material roof"
         " -material_roof_model elastic -material_roof_E 4.32e8 -material_roof_nu 0"
         " -material_roof_rho 360 -shell_area_load " +
         load + " -shell_bc_diaphragm uy,uz -shell_bc_midspan ux,ry,rz -shell_bc_crown uy,rx,rz ";
}

std::string RoofOptions(int cells, bool triangles, double load_scale) {
  return RoofOptionsOnMesh(RoofMesh(cells, triangles), load_scale);
}

// Deflection at A over the answer (static analysis, linear range).
double RoofStatic(int cells, bool triangles, std::vector<PetscInt>* iterations = nullptr) {
  const ShellRun run =
      RunShell("-fem_analysis static " + RoofOptions(cells, triangles, kRoofLoadScale));
  if (iterations) *iterations = run.newton_iterations;
  return -run.At("point_a")[2] / kRoofLoadScale / kRoofAnswer;
}

TEST(FemCurved, ScordelisLoRoofStaticQuadsConvergeToTheAnswer) {
  std::vector<int> meshes = {4, 8, 16};
  if (FullStudy()) meshes.push_back(32);
  std::vector<double> ratios;
  for (int cells : meshes) {
    std::vector<PetscInt> iterations;
    ratios.push_back(RoofStatic(cells, false, &iterations));
    PetscPrintf(PETSC_COMM_WORLD,
                "Scordelis-Lo static quads %dx%d: w_A / 0.3024 = %.4f (Newton %d iterations)\n",
                cells, cells, ratios.back(), iterations.empty() ? -1 : (int)iterations[0]);
    ASSERT_EQ(iterations.size(), 1u);
    EXPECT_LE(iterations[0], 5);  // linear load: Newton converges in a few iterations
  }
  for (size_t i = 1; i < ratios.size(); ++i)
    EXPECT_LT(std::fabs(ratios[i] - 1.0), std::fabs(ratios[i - 1] - 1.0));
  EXPECT_NEAR(ratios[2], 1.0, 0.02);  // 16 x 16
}

TEST(FemCurved, ScordelisLoRoofStaticTrianglesConvergeToTheAnswer) {
  std::vector<int> meshes = {8, 16};
  if (FullStudy()) meshes.push_back(32);
  std::vector<double> ratios;
  for (int cells : meshes) {
    ratios.push_back(RoofStatic(cells, true));
    PetscPrintf(PETSC_COMM_WORLD, "Scordelis-Lo static triangles %dx%dx2: w_A / 0.3024 = %.4f\n",
                cells, cells, ratios.back());
  }
  EXPECT_LT(std::fabs(ratios[1] - 1.0), std::fabs(ratios[0] - 1.0));
  EXPECT_NEAR(ratios[1], 1.0, 0.05);  // 16 x 16 x 2
}

// Explicit dynamic relaxation (mass-proportional damping near critical for the first mode) to
// the static answer of the same mesh.
TEST(FemCurved, ScordelisLoRoofExplicitRelaxesToTheStaticAnswer) {
  std::vector<std::pair<int, bool>> meshes = {{8, false}, {8, true}};
  if (FullStudy()) {
    meshes.push_back({16, false});
    meshes.push_back({32, false});
  }
  for (const auto& [cells, triangles] : meshes) {
    const ShellRun run =
        RunShell(RoofOptions(cells, triangles, kRoofLoadScale) + " -shell_damping 3", 30.0);
    ASSERT_TRUE(run.ok);
    const double explicit_ratio = -run.At("point_a")[2] / kRoofLoadScale / kRoofAnswer;
    const double static_ratio = RoofStatic(cells, triangles);
    PetscPrintf(PETSC_COMM_WORLD,
                "Scordelis-Lo %dx%d%s explicit (damping 3/s, 30 s, %d steps): w_A / 0.3024 = "
                "%.4f, static %.4f\n",
                cells, cells, triangles ? "x2 triangles" : " quads", (int)run.steps, explicit_ratio,
                static_ratio);
    EXPECT_NEAR(explicit_ratio / static_ratio, 1.0, 2e-3);
  }
}

// Without the drilling spring (explicit, where the stiffness may be singular) the elements on
// either side of a node line see independent bending rotations: the roof is far too soft, and
// refinement does not cure it.
TEST(FemCurved, ScordelisLoRoofWithoutDrillingSpringIsTooSoft) {
  for (int cells : {4, 8}) {
    const ShellRun run = RunShell(
        RoofOptions(cells, false, kRoofLoadScale) + " -shell_damping 3 -fem_drilling_stiffness 0",
        30.0);
    ASSERT_TRUE(run.ok);
    const double ratio = -run.At("point_a")[2] / kRoofLoadScale / kRoofAnswer;
    PetscPrintf(PETSC_COMM_WORLD,
                "Scordelis-Lo %dx%d explicit without drilling spring: w_A / 0.3024 = %.4f\n", cells,
                cells, ratio);
    EXPECT_GT(ratio, 1.3);
  }
}

// The benchmark's own load (90 per unit area; w_A = 1.2 t): the solver is geometrically
// nonlinear and answers below the linear 0.3024. The static Newton converges in one increment,
// load stepping gives the same answer, and so does explicit relaxation.
TEST(FemCurved, ScordelisLoRoofFullLoadStaticNewtonAndLoadSteps) {
  const int cells = 8;
  const ShellRun one = RunShell("-fem_analysis static " + RoofOptions(cells, false, 1.0));
  const ShellRun four =
      RunShell("-fem_analysis static -fem_static_steps 4 " + RoofOptions(cells, false, 1.0));
  ASSERT_TRUE(one.ok && four.ok);
  ASSERT_EQ(four.newton_iterations.size(), 4u);
  const double w_one = -one.At("point_a")[2], w_four = -four.At("point_a")[2];
  PetscPrintf(PETSC_COMM_WORLD,
              "Scordelis-Lo 8x8 full load static: w_A = %.6g in one increment (%d Newton "
              "iterations), %.6g in 4 (%d, %d, %d, %d)\n",
              w_one, (int)one.newton_iterations[0], w_four, (int)four.newton_iterations[0],
              (int)four.newton_iterations[1], (int)four.newton_iterations[2],
              (int)four.newton_iterations[3]);
  EXPECT_LE(one.newton_iterations[0], 8);
  for (PetscInt iterations : four.newton_iterations) EXPECT_LE(iterations, 6);
  EXPECT_NEAR(w_four / w_one, 1.0, 1e-3);
  // Geometric stiffening: clearly below the linear answer of the same mesh.
  EXPECT_LT(w_one, 0.9 * RoofStatic(cells, false) * kRoofAnswer);
}

// The same roof meshed by Gmsh from tests/verification/meshes/scordelis_lo.geo as Gmsh writes it
// by default (MSH 4.1 ASCII), in binary, and in MSH 2.2: the same deflection as the test's own
// structured mesh (the same nodes), read through PETSc's reader (4.1) and ours (2.2).
TEST(FemCurved, ScordelisLoRoofFromGmshInEveryFormat) {
  if (std::system("gmsh -version > /dev/null 2>&1") != 0) GTEST_SKIP() << "gmsh not installed";
  const std::string geometry =
      std::string(UNDEX_SOURCE_DIR) + "/tests/verification/meshes/scordelis_lo.geo";
  const double structured = RoofStatic(8, false);
  for (const std::string format : {"", "-bin", "-format msh22"}) {
    const std::string mesh =
        std::string(P_tmpdir) + "/undex_roof_gmsh" + std::to_string(format.size()) + ".msh";
    const std::string command =
        "gmsh -2 -setnumber n 8 " + format + " " + geometry + " -o " + mesh + " > /dev/null 2>&1";
    ASSERT_EQ(std::system(command.c_str()), 0) << command;
    const ShellRun run =
        RunShell("-fem_analysis static " + RoofOptionsOnMesh(mesh, kRoofLoadScale));
    ASSERT_TRUE(run.ok) << format;
    const double ratio = -run.At("point_a")[2] / kRoofLoadScale / kRoofAnswer;
    PetscPrintf(PETSC_COMM_WORLD, "Scordelis-Lo 8x8 from Gmsh (%s): w_A / 0.3024 = %.6f\n",
                format.empty() ? "MSH 4.1 ASCII" : format.c_str(), ratio);
    EXPECT_NEAR(ratio / structured, 1.0, 1e-9) << format;
  }
}

// ---------------------------------------------------------------------------------------------
// Pinched cylinder with rigid diaphragms: R = 300, L = 600, t = 3, E = 3e6, nu = 0.3, two
// opposite radial loads P = 1 at midspan. Octant x in [0, 300] (midspan x = 0, diaphragm x = 300),
// phi in [0, 90 deg] from the loaded generator (top, +z). Load P/4 = 0.25 at (0, 0, R), downward.
// Answer: radial displacement under the load 1.8248e-5.

double PinchedCylinder(int cells, bool triangles) {
  StructuredShellMesh mesh;
  const double radius = 300.0, half_length = 300.0;
  mesh.surface = [=](double u, double v) {
    const double phi = 0.5 * kPi * v;
    return std::array<double, 3>{u * half_length, radius * std::sin(phi), radius * std::cos(phi)};
  };
  mesh.cells_u = mesh.cells_v = cells;
  mesh.triangles = triangles;
  mesh.edge_names = {"midspan", "diaphragm", "top", "side"};
  mesh.point_names = {{"load_point", 0, 0}};
  const std::string path = WriteStructuredShellMesh(
      "pinched_cylinder" + std::to_string(cells) + (triangles ? "_triangles" : ""), mesh);
  const ShellRun run =
      RunShell("-fem_analysis static -shell_mesh " + path +
               " -shell_part_shell_thickness 3 -shell_part_shell_material cylinder"
               " -material_cylinder_model elastic -material_cylinder_E 3e6"
               " -material_cylinder_rho 7850"
               " -material_cylinder_nu 0.3 -shell_point_load_load_point 0,0,-0.25"
               " -shell_bc_diaphragm uy,uz -shell_bc_midspan ux,ry,rz -shell_bc_top uy,rx,rz"
               " -shell_bc_side uz,rx,ry");
  return -run.At("load_point")[2] / 1.8248e-5;
}

TEST(FemCurved, PinchedCylinderConvergesToTheAnswer) {
  std::vector<int> meshes = {8, 16};
  if (FullStudy()) meshes.push_back(32);
  std::vector<double> ratios;
  for (int cells : meshes) {
    ratios.push_back(PinchedCylinder(cells, false));
    PetscPrintf(PETSC_COMM_WORLD, "pinched cylinder quads %dx%d: w / 1.8248e-5 = %.4f\n", cells,
                cells, ratios.back());
  }
  for (size_t i = 1; i < ratios.size(); ++i)
    EXPECT_LT(std::fabs(ratios[i] - 1.0), std::fabs(ratios[i - 1] - 1.0));
  EXPECT_NEAR(ratios[1], 1.0, 0.10);  // 16 x 16
}

// Membrane action with the drilling spring: an open cylinder (R = 1, t = 0.01, steel, free ends)
// under internal pressure p = 1e5 Pa expands by p R^2 / (E t), static and explicit (octant,
// 8 x 16 quads).
TEST(FemCurved, OpenCylinderUnderPressureExpandsByTheMembraneAnswer) {
  StructuredShellMesh mesh;
  mesh.surface = [](double u, double v) {
    const double phi = 0.5 * kPi * v;
    return std::array<double, 3>{u, std::sin(phi), std::cos(phi)};
  };
  mesh.cells_u = 8;
  mesh.cells_v = 16;
  mesh.edge_names = {"midspan", "", "top", "side"};
  mesh.point_names = {{"probe", 4, 8}};
  const std::string path = WriteStructuredShellMesh("open_cylinder", mesh);
  const std::string common =
      "-shell_mesh " + path +
      " -shell_part_shell_thickness 0.01 -material_steel_model elastic"
      " -shell_pressure 1e5 -shell_bc_midspan ux,ry,rz -shell_bc_top uy,rx,rz"
      " -shell_bc_side uz,rx,ry";
  const double exact = 1e5 / (210e9 * 0.01);
  const double phi = 0.25 * kPi;
  for (const std::string analysis : {"static", "explicit"}) {
    const ShellRun run =
        analysis == "static"
            ? RunShell("-fem_analysis static " + common)
            : RunShell(common +
                           " -shell_pressure_history ramp -shell_pressure_time 2e-3"
                           " -shell_damping 3000",
                       6e-3);
    ASSERT_TRUE(run.ok) << analysis;
    const std::array<double, 3> u = run.At("probe");
    const double radial = u[1] * std::sin(phi) + u[2] * std::cos(phi);
    PetscPrintf(PETSC_COMM_WORLD, "open cylinder (%s): w / (p R^2 / E t) = %.5f\n",
                analysis.c_str(), radial / exact);
    EXPECT_NEAR(radial / exact, 1.0, 3e-3) << analysis;
  }
}

// ---------------------------------------------------------------------------------------------
// Pinched hemisphere with an 18 degree hole: R = 10, t = 0.04, E = 6.825e7, nu = 0.3; quarter
// model, azimuth in [0, 90 deg], polar angle from 18 deg (the hole) to 90 deg (the equator, free).
// Loads F = 1 (half of 2 on each symmetry plane): outward along x at (R, 0, 0), inward along y at
// (0, R, 0). Symmetry y = 0: uy, rx, rz; x = 0: ux, ry, rz; uz fixed at one equator node against
// the rigid translation. Answer: 0.094 along the load (MacNeal & Harder use 0.094; 0.0924 is the
// converged value of many elements).

std::array<double, 2> PinchedHemisphere(int cells, bool triangles) {
  StructuredShellMesh mesh;
  const double radius = 10.0, hole = 18.0 * kPi / 180.0;
  mesh.surface = [=](double u, double v) {
    const double azimuth = 0.5 * kPi * u, polar = 0.5 * kPi - v * (0.5 * kPi - hole);
    return std::array<double, 3>{radius * std::sin(polar) * std::cos(azimuth),
                                 radius * std::sin(polar) * std::sin(azimuth),
                                 radius * std::cos(polar)};
  };
  mesh.cells_u = mesh.cells_v = cells;
  mesh.triangles = triangles;
  mesh.edge_names = {"plane_y0", "plane_x0", "", ""};
  mesh.point_names = {{"load_x", 0, 0}, {"load_y", cells, 0}, {"anchor", cells / 2, 0}};
  const std::string path = WriteStructuredShellMesh(
      "hemisphere" + std::to_string(cells) + (triangles ? "_triangles" : ""), mesh);
  const double scale = 1e-3;  // the published answer is linear; w = 2.4 t at F = 1
  char loads[160];
  std::snprintf(loads, sizeof(loads),
                " -shell_point_load_load_x %.17g,0,0 -shell_point_load_load_y 0,%.17g,0", scale,
                -scale);
  const ShellRun run =
      RunShell("-fem_analysis static -shell_mesh " + path +
               " -shell_part_shell_thickness 0.04 -shell_part_shell_material sphere"
               " -material_sphere_model elastic -material_sphere_E 6.825e7"
               " -material_sphere_rho 7850"
               " -material_sphere_nu 0.3 -shell_bc_plane_y0 uy,rx,rz"
               " -shell_bc_plane_x0 ux,ry,rz -shell_bc_anchor uz" +
               std::string(loads));
  return {run.At("load_x")[0] / scale / 0.094, -run.At("load_y")[1] / scale / 0.094};
}

TEST(FemCurved, PinchedHemisphereConvergesToTheAnswer) {
  std::vector<int> meshes = {4, 8, 16};
  if (FullStudy()) meshes.push_back(32);
  std::vector<double> ratios;
  for (int cells : meshes) {
    const std::array<double, 2> ratio = PinchedHemisphere(cells, false);
    ratios.push_back(ratio[0]);
    PetscPrintf(PETSC_COMM_WORLD,
                "pinched hemisphere quads %dx%d: u_x / 0.094 = %.4f, -u_y / 0.094 = %.4f\n", cells,
                cells, ratio[0], ratio[1]);
    EXPECT_NEAR(ratio[0], ratio[1], 1e-3 * ratio[0]);  // the two load points by symmetry
  }
  EXPECT_NEAR(ratios[2], 1.0, 0.03);  // 16 x 16
}

TEST(FemCurved, PinchedHemisphereTrianglesConvergeToTheAnswer) {
  std::vector<int> meshes = {8, 16};
  if (FullStudy()) meshes.push_back(32);
  std::vector<double> ratios;
  for (int cells : meshes) {
    ratios.push_back(PinchedHemisphere(cells, true)[0]);
    PetscPrintf(PETSC_COMM_WORLD, "pinched hemisphere triangles %dx%dx2: u_x / 0.094 = %.4f\n",
                cells, cells, ratios.back());
  }
  EXPECT_LT(std::fabs(ratios[1] - 1.0), std::fabs(ratios[0] - 1.0));
  EXPECT_NEAR(ratios[1], 1.0, 0.05);  // 16 x 16 x 2
}

TEST(FemCurved, PinchedCylinderTrianglesConverge) {
  std::vector<int> meshes = {8, 16};
  if (FullStudy()) meshes.push_back(32);
  std::vector<double> ratios;
  for (int cells : meshes) {
    ratios.push_back(PinchedCylinder(cells, true));
    PetscPrintf(PETSC_COMM_WORLD, "pinched cylinder triangles %dx%dx2: w / 1.8248e-5 = %.4f\n",
                cells, cells, ratios.back());
  }
  EXPECT_LT(std::fabs(ratios[1] - 1.0), std::fabs(ratios[0] - 1.0));
}

// ---------------------------------------------------------------------------------------------
// Twisted beam (MacNeal & Harder): L = 12, width 1.1, t = 0.32, E = 29e6, nu = 0.22, pretwisted
// by 90 degrees root to tip, clamped at the root, unit tip load spread evenly over the tip nodes.
// Answers: 5.424e-3 along an in-plane load (the tip's width direction, z), 1.754e-3 along an
// out-of-plane load (y). Its quads are warped (the twist over one cell length).

std::array<double, 2> TwistedBeam(int cells_length, int cells_width, bool triangles) {
  StructuredShellMesh mesh;
  mesh.surface = [](double u, double v) {
    const double angle = 0.5 * kPi * u, across = 1.1 * (v - 0.5);
    return std::array<double, 3>{12.0 * u, across * std::cos(angle), across * std::sin(angle)};
  };
  mesh.cells_u = cells_length;
  mesh.cells_v = cells_width;
  mesh.triangles = triangles;
  mesh.edge_names = {"root", "tip", "", ""};
  mesh.point_names = {{"tip_centre", cells_length, cells_width / 2}};
  const std::string path =
      WriteStructuredShellMesh("twisted_beam" + std::to_string(cells_length) + "x" +
                                   std::to_string(cells_width) + (triangles ? "_triangles" : ""),
                               mesh);
  const std::string common = "-fem_analysis static -shell_mesh " + path +
                             " -shell_part_shell_thickness 0.32 -shell_part_shell_material beam"
                             " -material_beam_model elastic -material_beam_E 29e6"
                             " -material_beam_rho 7850"
                             " -material_beam_nu 0.22 -shell_bc_root clamped ";
  const double per_node = 1.0 / (cells_width + 1);
  char in_plane[96], out_of_plane[96];
  std::snprintf(in_plane, sizeof(in_plane), "-shell_point_load_tip 0,0,%.17g", per_node);
  std::snprintf(out_of_plane, sizeof(out_of_plane), "-shell_point_load_tip 0,%.17g,0", per_node);
  const ShellRun a = RunShell(common + in_plane);
  const ShellRun b = RunShell(common + out_of_plane);
  return {a.At("tip_centre")[2] / 5.424e-3, b.At("tip_centre")[1] / 1.754e-3};
}

// Warped quads (Belytschko-Tsay's known weakness: the flat projection misses the twist) are too
// stiff on the coarse standard mesh and converge as the warpage per cell falls; the flat
// triangles are within 2% in-plane already at 12 x 2.
TEST(FemCurved, TwistedBeamConvergesAsTheWarpageFalls) {
  std::vector<std::array<int, 2>> meshes = {{12, 2}, {24, 4}, {48, 8}};
  std::vector<std::array<double, 2>> quads, triangles;
  for (const auto& [length, width] : meshes) {
    quads.push_back(TwistedBeam(length, width, false));
    triangles.push_back(TwistedBeam(length, width, true));
    PetscPrintf(PETSC_COMM_WORLD,
                "twisted beam %dx%d: quads in-plane %.4f, out-of-plane %.4f; triangles %.4f, "
                "%.4f (of 5.424e-3, 1.754e-3)\n",
                length, width, quads.back()[0], quads.back()[1], triangles.back()[0],
                triangles.back()[1]);
  }
  for (int load = 0; load < 2; ++load) {
    for (size_t i = 1; i < meshes.size(); ++i)
      EXPECT_LT(std::fabs(quads[i][load] - 1.0), std::fabs(quads[i - 1][load] - 1.0));
    EXPECT_NEAR(quads[2][load], 1.0, 0.02);      // 48 x 8
    EXPECT_NEAR(triangles[2][load], 1.0, 0.03);  // 48 x 8 x 2
  }
  EXPECT_NEAR(triangles[0][0], 1.0, 0.02);
}

// ---------------------------------------------------------------------------------------------
// A folded structure: a T-section cantilever (flange b = 0.2 at z = 0, web h = 0.2 at y = 0 on the
// flange's mid-line, t = 0.01, length L = 4, E = 210 GPa, nu = 0), clamped at x = 0, with a tip
// load P = 100 N down spread over the web's tip nodes (its line of action through the shear centre,
// the flange-web junction: no twist). Timoshenko beam: w = P L^3 / (3 E I) + P L / (G h t), the web
// carrying the shear; the mesh's flange and web meet at a right angle along the junction.

std::string TSectionMesh(int cells_length, int cells_flange, int cells_web) {
  const std::string path = std::string(P_tmpdir) + "/undex_tsection" +
                           std::to_string(cells_length) + "_" + std::to_string(cells_flange) + "_" +
                           std::to_string(cells_web) + ".msh";
  const double length = 4.0, flange = 0.2, web = 0.2;
  const int nf = cells_flange, nw = cells_web, nl = cells_length;
  // Flange node (i along x, j across y), web node (i, k), k = 1..nw (k = 0: the junction).
  auto flange_node = [&](int i, int j) { return 1 + i * (nf + 1) + j; };
  const int web_start = (nl + 1) * (nf + 1) + 1;
  auto web_node = [&](int i, int k) {
    return k == 0 ? flange_node(i, nf / 2) : web_start + i * nw + (k - 1);
  };
  std::vector<std::array<double, 3>> nodes;
  for (int i = 0; i <= nl; ++i)
    for (int j = 0; j <= nf; ++j)
      nodes.push_back({length * i / nl, flange * (1.0 * j / nf - 0.5), 0.0});
  for (int i = 0; i <= nl; ++i)
    for (int k = 1; k <= nw; ++k) nodes.push_back({length * i / nl, 0.0, web * k / nw});
  std::vector<std::string> elements;
  auto quad = [&](int tag, int a, int b, int c, int d) {
    elements.push_back("3 2 " + std::to_string(tag) + " " + std::to_string(tag) + " " +
                       std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(c) + " " +
                       std::to_string(d));
  };
  auto line = [&](int tag, int a, int b) {
    elements.push_back("1 2 " + std::to_string(tag) + " " + std::to_string(tag) + " " +
                       std::to_string(a) + " " + std::to_string(b));
  };
  for (int i = 0; i < nl; ++i) {
    for (int j = 0; j < nf; ++j)
      quad(1, flange_node(i, j), flange_node(i + 1, j), flange_node(i + 1, j + 1),
           flange_node(i, j + 1));
    for (int k = 0; k < nw; ++k)
      quad(2, web_node(i, k), web_node(i + 1, k), web_node(i + 1, k + 1), web_node(i, k + 1));
  }
  for (int j = 0; j < nf; ++j) line(3, flange_node(0, j), flange_node(0, j + 1));
  for (int k = 0; k < nw; ++k) line(3, web_node(0, k), web_node(0, k + 1));
  for (int k = 0; k < nw; ++k) line(4, web_node(nl, k), web_node(nl, k + 1));
  elements.push_back("15 2 5 5 " + std::to_string(web_node(nl, 0)));
  undex::test_support::WriteMsh22(
      path,
      {"2 1 \"flange\"", "2 2 \"web\"", "1 3 \"root\"", "1 4 \"web_tip\"", "0 5 \"junction_tip\""},
      nodes, elements);
  return path;
}

double TSectionTipDeflection(int cells_length, int cells_flange, int cells_web,
                             const std::string& analysis, double end_time = 0.0) {
  const double load = 100.0 / (cells_web + 1);
  char point_load[96];
  std::snprintf(point_load, sizeof(point_load), " -shell_point_load_web_tip 0,0,%.17g", -load);
  const ShellRun run =
      RunShell("-fem_analysis " + analysis + " -shell_mesh " +
                   TSectionMesh(cells_length, cells_flange, cells_web) +
                   " -shell_part_flange_thickness 0.01 -shell_part_web_thickness 0.01"
                   " -shell_part_flange_material tee -shell_part_web_material tee "
                   "-material_tee_model elastic"
                   " -material_tee_nu 0 -material_tee_E 210e9 -material_tee_rho 7850"
                   " -shell_bc_root clamped" +
                   point_load + (analysis == "explicit" ? " -shell_damping 60" : ""),
               end_time);
  return -run.At("junction_tip")[2];
}

double TSectionBeamTheory() {
  const double e = 210e9, g = 0.5 * e, t = 0.01, b = 0.2, h = 0.2, length = 4.0, load = 100.0;
  const double area_flange = b * t, area_web = h * t;
  const double centroid = area_web * 0.5 * h / (area_flange + area_web);  // above the flange
  const double inertia = b * t * t * t / 12.0 + area_flange * centroid * centroid +
                         t * h * h * h / 12.0 +
                         area_web * (0.5 * h - centroid) * (0.5 * h - centroid);
  return load * length * length * length / (3.0 * e * inertia) + load * length / (g * area_web);
}

TEST(FemCurved, TSectionCantileverMatchesBeamTheory) {
  const double exact = TSectionBeamTheory();
  std::vector<std::array<int, 3>> meshes = {{20, 2, 2}, {40, 4, 4}};
  if (FullStudy()) meshes.push_back({80, 8, 8});
  std::vector<double> ratios;
  for (const auto& [length, flange, web] : meshes) {
    ratios.push_back(TSectionTipDeflection(length, flange, web, "static") / exact);
    PetscPrintf(PETSC_COMM_WORLD, "T-section %dx(%d+%d): w / beam theory %.6g = %.4f\n", length,
                flange, web, exact, ratios.back());
  }
  for (size_t i = 1; i < ratios.size(); ++i)
    EXPECT_LT(std::fabs(ratios[i] - 1.0), std::fabs(ratios[i - 1] - 1.0));
  EXPECT_NEAR(ratios[1], 1.0, 0.02);  // 40 x (4 + 4)
}

// A quad warped beyond -fem_warpage_limit is refused at set-up; below it the run goes on.
TEST(FemCurved, QuadWarpedBeyondTheLimitIsRefused) {
  StructuredShellMesh mesh;
  mesh.surface = [](double u, double v) {
    return std::array<double, 3>{u, v, 0.5 * u * v};  // one cell, warpage 0.114
  };
  mesh.cells_u = mesh.cells_v = 1;
  mesh.edge_names = {"left", "", "", ""};
  const std::string path = WriteStructuredShellMesh("warped_quad", mesh);
  for (const double limit : {0.1, 0.2}) {
    PushedOptions options("-shell_mesh " + path + " -shell_bc_left clamped -fem_warpage_limit " +
                          std::to_string(limit));
    PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
    undex::fem::ShellSettings settings;
    PetscErrorCode error = undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings);
    undex::fem::ShellSolver solver;
    if (!error) error = solver.Setup(PETSC_COMM_WORLD, settings);
    PetscPopErrorHandler();
    EXPECT_EQ(error, limit < 0.12 ? PETSC_ERR_USER_INPUT : 0) << limit;
  }
}

}  // namespace
