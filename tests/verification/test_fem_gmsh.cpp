// Gmsh input of the FEM shell solver: a Gmsh plate reproduces the built-in plate, a T-joint
// (stiffener web standing on a plate, parts with their own thickness) runs with a closed energy
// budget and a stiffened response, and bad meshes are refused.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fem/shell_solver.hpp"
#include "support/scoped_options.hpp"
#include "support/shell_meshes.hpp"

namespace {

using undex::test_support::PushedOptions;

// Writes an MSH 2.2 file: an nx x ny plate on [0,1]^2 (surface group "plate", boundary curves
// "boundary", the centre node as point group "centre") and, when web_cells > 0, a web in the plane
// x = 0.5 of height 0.2 (surface group "web") sharing the plate's nodes along x = 0.5. `bow_tie`
// swaps two nodes of the first quad. Plate quads a, b, c, d in columns i >= `triangles_from` (when
// >= 0) are written as the two triangles a, b, c and a, c, d (Gmsh type 2): a mixed mesh.
std::string WriteMesh(const std::string& name, int nx, int ny, int web_cells, bool bow_tie,
                      int triangles_from = -1) {
  const std::string path = std::string(P_tmpdir) + "/undex_fem_" + name + ".msh";
  std::vector<std::array<double, 3>> nodes;
  auto node = [&](int i, int j) { return 1 + j * (nx + 1) + i; };
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) nodes.push_back({1.0 * i / nx, 1.0 * j / ny, 0.0});
  const int web_start = static_cast<int>(nodes.size()) + 1;
  // Web node (j, k), k = 1..web_cells above the plate line x = 0.5.
  auto web_node = [&](int j, int k) {
    return k == 0 ? node(nx / 2, j) : web_start + j * web_cells + (k - 1);
  };
  for (int j = 0; j <= ny && web_cells > 0; ++j)
    for (int k = 1; k <= web_cells; ++k) nodes.push_back({0.5, 1.0 * j / ny, 0.2 * k / web_cells});
  std::vector<std::string> elements;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      int a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1), d = node(i, j + 1);
      if (bow_tie && i == 0 && j == 0) std::swap(b, c);
      if (triangles_from >= 0 && i >= triangles_from) {
        elements.push_back("2 2 2 2 " + std::to_string(a) + " " + std::to_string(b) + " " +
                           std::to_string(c));
        elements.push_back("2 2 2 2 " + std::to_string(a) + " " + std::to_string(c) + " " +
                           std::to_string(d));
        continue;
      }
      elements.push_back("3 2 2 2 " + std::to_string(a) + " " + std::to_string(b) + " " +
                         std::to_string(c) + " " + std::to_string(d));
    }
  for (int j = 0; j < ny && web_cells > 0; ++j)
    for (int k = 0; k < web_cells; ++k)
      elements.push_back(
          "3 2 3 3 " + std::to_string(web_node(j, k)) + " " + std::to_string(web_node(j + 1, k)) +
          " " + std::to_string(web_node(j + 1, k + 1)) + " " + std::to_string(web_node(j, k + 1)));
  for (int i = 0; i < nx; ++i) {
    elements.push_back("1 2 1 1 " + std::to_string(node(i, 0)) + " " +
                       std::to_string(node(i + 1, 0)));
    elements.push_back("1 2 1 1 " + std::to_string(node(i, ny)) + " " +
                       std::to_string(node(i + 1, ny)));
  }
  for (int j = 0; j < ny; ++j) {
    elements.push_back("1 2 1 1 " + std::to_string(node(0, j)) + " " +
                       std::to_string(node(0, j + 1)));
    elements.push_back("1 2 1 1 " + std::to_string(node(nx, j)) + " " +
                       std::to_string(node(nx, j + 1)));
  }
  elements.push_back("15 2 4 4 " + std::to_string(node(nx / 2, ny / 2)));  // "centre" point
  std::vector<std::string> groups = {"0 4 \"centre\"", "1 1 \"boundary\"", "2 2 \"plate\""};
  if (web_cells > 0) groups.push_back("2 3 \"web\"");
  undex::test_support::WriteMsh22(path, groups, nodes, elements);
  return path;
}

struct RunResult {
  double deflection = NAN, mass = NAN, budget_error = NAN;
  double centre_group_deflection = NAN;  // uz of the "centre" point group, when present
};

RunResult RunShell(const std::string& options_text, double end_time) {
  PushedOptions options(options_text);
  RunResult result;
  undex::fem::ShellSettings settings;
  if (undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings)) return result;
  undex::fem::ShellSolver solver;
  if (solver.Setup(PETSC_COMM_WORLD, settings)) return result;
  if (solver.Run(end_time, -1)) return result;
  const undex::fem::ShellEnergies& e = solver.energies();
  result.deflection = solver.monitor_displacements().back()[2];
  std::vector<std::pair<std::string, std::array<double, 3>>> points;
  if (solver.PointDisplacements(&points)) return result;
  for (const auto& [name, value] : points)
    if (name == "centre") result.centre_group_deflection = value[2];
  result.mass = solver.total_mass();
  result.budget_error =
      (e.kinetic + e.internal + e.hourglass - e.external_work - e.initial_kinetic) /
      std::max(e.external_work + e.initial_kinetic, 1e-300);
  return result;
}

TEST(FemGmsh, GmshPlateReproducesBuiltInPlate) {
  const std::string mesh = WriteMesh("plate", 8, 8, 0, false);
  const std::string common =
      " -shell_part_plate_thickness 0.005 -shell_initial_velocity 0,0,30 -shell_pressure 2e5";
  const RunResult gmsh =
      RunShell("-shell_mesh " + mesh + " -shell_bc_boundary clamped" + common, 1e-3);
  const RunResult builtin = RunShell(
      "-shell_plate_cells 8,8 -shell_bc_edge_xmin clamped -shell_bc_edge_xmax clamped "
      "-shell_bc_edge_ymin clamped -shell_bc_edge_ymax clamped" +
          common,
      1e-3);
  ASSERT_TRUE(std::isfinite(gmsh.deflection));
  EXPECT_GT(gmsh.deflection, 0.01);
  EXPECT_NEAR(gmsh.deflection, builtin.deflection, 1e-9 * builtin.deflection);
  EXPECT_NEAR(gmsh.mass, builtin.mass, 1e-12 * builtin.mass);
  // The Physical Point "centre" reports the centre node's displacement (the monitor's node).
  EXPECT_EQ(gmsh.centre_group_deflection, gmsh.deflection);
}

// A mixed mesh: a clamped 1 m, 10 mm plate of 16 x 16 cells, the left half quads and the right
// half triangles (Gmsh types 3 and 2), relaxed under q = 1 kPa: the mass is exact and the centre
// deflection within 3% of 0.00126 q a^4 / D.
TEST(FemGmsh, MixedQuadTriangleMeshDeflectsLikeTheory) {
  const std::string mesh = WriteMesh("mixed", 16, 16, 0, false, 8);
  const RunResult mixed =
      RunShell("-shell_mesh " + mesh +
                   " -shell_bc_boundary clamped -shell_part_plate_thickness 0.01 "
                   "-material_steel_model elastic"
                   " -shell_pressure 1000 -shell_pressure_history ramp -shell_pressure_time 0.005"
                   " -shell_damping 1100",
               0.03);
  const double exact = 0.00126 * 1000.0 / (210e9 * 1e-6 / (12.0 * (1.0 - 0.09)));
  PetscPrintf(PETSC_COMM_WORLD, "mixed 16x16 (half triangles): w = %.6g, exact %.6g (%+.2f%%)\n",
              mixed.deflection, exact, 100.0 * (mixed.deflection / exact - 1.0));
  ASSERT_TRUE(std::isfinite(mixed.deflection));
  EXPECT_NEAR(mixed.mass, 7850.0 * 0.01, 1e-9 * 78.5);
  EXPECT_NEAR(mixed.deflection / exact, 1.0, 0.03);
}

TEST(FemGmsh, StiffenerWebOnPlateTJoint) {
  const std::string mesh = WriteMesh("tjoint", 8, 8, 2, false);
  const std::string common = "-shell_mesh " + mesh +
                             " -shell_bc_boundary clamped -shell_part_plate_thickness 0.005"
                             " -shell_part_web_thickness 0.008 -material_steel_model elastic"
                             " -shell_pressure 1e4 -shell_pressure_history ramp"
                             " -shell_pressure_time 1e-3 -shell_monitor_point ";
  const RunResult on_web = RunShell(common + "0.5,0.5,0", 2e-3);
  const RunResult in_bay = RunShell(common + "0.25,0.5,0", 2e-3);
  ASSERT_TRUE(std::isfinite(on_web.deflection) && std::isfinite(in_bay.deflection));
  // Mass: rho (t_plate * 1 + t_web * 0.2 * 1).
  EXPECT_NEAR(on_web.mass, 7850.0 * (0.005 + 0.008 * 0.2), 1e-9 * on_web.mass);
  // The web stiffens the plate along x = 0.5: the bay deflects much more than the web line.
  PetscPrintf(PETSC_COMM_WORLD, "T-joint: w(web line) = %.4g m, w(bay) = %.4g m, budget %.2g\n",
              on_web.deflection, in_bay.deflection, in_bay.budget_error);
  EXPECT_GT(in_bay.deflection, 0.0);
  EXPECT_LT(std::fabs(on_web.deflection), 0.5 * in_bay.deflection);
  EXPECT_LT(std::fabs(in_bay.budget_error), 1e-2);
}

TEST(FemGmsh, InvertedQuadIsRefused) {
  const std::string mesh = WriteMesh("bowtie", 4, 4, 0, true);
  PushedOptions options("-shell_mesh " + mesh + " -shell_bc_boundary clamped");
  PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
  undex::fem::ShellSettings settings;
  PetscErrorCode error = undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings);
  undex::fem::ShellSolver solver;
  if (!error) error = solver.Setup(PETSC_COMM_WORLD, settings);
  PetscPopErrorHandler();
  EXPECT_EQ(error, PETSC_ERR_USER_INPUT);
}

}  // namespace
