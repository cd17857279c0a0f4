// The FEM shell solver gives the same answer on 1 rank and on all ranks of the world
// communicator (dynamic elastoplastic runs of a quad and of a triangle plate, and of a plate under
// a charge's load law, compared to round-off).
#include <gtest/gtest.h>
#include <petscsys.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fem/shell_solver.hpp"
#include "support/scoped_options.hpp"

namespace {

using undex::test_support::PushedOptions;

struct RunResult {
  double centre_deflection = NAN;
  double internal = NAN, kinetic = NAN, hourglass = NAN, plastic_strain = NAN;
  size_t eroded = 0;
};

// Runs the shell solver to 1 ms with the options pushed around it.
RunResult RunShell(MPI_Comm comm, const std::string& options_text) {
  PushedOptions options(options_text);
  RunResult result;
  undex::fem::ShellSettings settings;
  if (undex::fem::ReadShellSettings(comm, &settings)) return result;
  undex::fem::ShellSolver solver;
  if (solver.Setup(comm, settings)) return result;
  if (solver.Run(1e-3, -1)) return result;
  result.centre_deflection = solver.monitor_displacements().back()[2];
  PetscInt local_cells = solver.local_cells(), min_cells;
  MPI_Allreduce(&local_cells, &min_cells, 1, MPIU_INT, MPI_MIN, comm);
  if (comm == PETSC_COMM_WORLD) {
    EXPECT_GT(min_cells, 0);  // every rank holds part of the plate
  }
  result.internal = solver.energies().internal;
  result.kinetic = solver.energies().kinetic;
  result.hourglass = solver.energies().hourglass;
  if (solver.MaxPlasticStrain(&result.plastic_strain)) return result;
  std::vector<std::array<double, 4>> eroded;
  if (solver.ErodedElements(&eroded)) return result;
  result.eroded = eroded.size();
  return result;
}

// The loaded plate: a clamped 0.5 m, 5 mm plate given an initial velocity and a decaying pressure.
const char* const kImpulseLoad =
    "-shell_part_plate_thickness 0.005 -shell_initial_velocity 0,0,40 -shell_pressure 1e5 "
    "-shell_pressure_history exponential -shell_pressure_time 1e-4 ";

RunResult RunImpulsePlate(MPI_Comm comm, const std::string& extra = "") {
  return RunShell(comm, std::string(kImpulseLoad) +
                            "-shell_plate_size 0.5,0.5 -shell_plate_cells 10,10 "
                            "-shell_bc_edge_xmin clamped -shell_bc_edge_xmax clamped "
                            "-shell_bc_edge_ymin clamped -shell_bc_edge_ymax clamped " +
                            extra);
}

// Writes (on rank 0 of the world) an MSH 2.2 plate of 10 x 10 cells on [0, 0.5]^2: quads in the
// left half, each quad a, b, c, d of the right half as the triangles a, b, c and a, c, d; the
// boundary lines form the group "boundary". Returns the path. Collective on the world.
std::string WriteMixedGmshPlate() {
  const std::string path = std::string(P_tmpdir) + "/undex_fem_ranks_mixed.msh";
  PetscMPIInt rank;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (rank == 0) {
    const int n = 10;
    const auto node = [&](int i, int j) { return std::to_string(1 + j * (n + 1) + i); };
    std::vector<std::string> elements;
    for (int j = 0; j < n; ++j) {
      for (int i = 0; i < n; ++i) {
        const std::string a = node(i, j), b = node(i + 1, j), c = node(i + 1, j + 1),
                          d = node(i, j + 1);
        if (i < n / 2) {
          elements.push_back("3 2 2 2 " + a + " " + b + " " + c + " " + d);
        } else {
          elements.push_back("2 2 2 2 " + a + " " + b + " " + c);
          elements.push_back("2 2 2 2 " + a + " " + c + " " + d);
        }
      }
    }
    for (int k = 0; k < n; ++k) {
      elements.push_back("1 2 1 1 " + node(k, 0) + " " + node(k + 1, 0));
      elements.push_back("1 2 1 1 " + node(k, n) + " " + node(k + 1, n));
      elements.push_back("1 2 1 1 " + node(0, k) + " " + node(0, k + 1));
      elements.push_back("1 2 1 1 " + node(n, k) + " " + node(n, k + 1));
    }
    FILE* file = std::fopen(path.c_str(), "w");
    std::fprintf(file, "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n2\n");
    std::fprintf(file, "1 1 \"boundary\"\n2 2 \"plate\"\n$EndPhysicalNames\n");
    std::fprintf(file, "$Nodes\n%d\n", (n + 1) * (n + 1));
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i)
        std::fprintf(file, "%s %.17g %.17g 0\n", node(i, j).c_str(), 0.5 * i / n, 0.5 * j / n);
    std::fprintf(file, "$EndNodes\n$Elements\n%zu\n", elements.size());
    for (size_t e = 0; e < elements.size(); ++e)
      std::fprintf(file, "%zu %s\n", e + 1, elements[e].c_str());
    std::fprintf(file, "$EndElements\n");
    std::fclose(file);
  }
  MPI_Barrier(PETSC_COMM_WORLD);
  return path;
}

// The run on all ranks reproduces the one-rank run: centre deflection, energies and plastic
// strain within `tolerance` (relative; the hourglass energy relative to the internal energy).
void ExpectRunsAgree(const RunResult& parallel, const RunResult& serial, double tolerance) {
  EXPECT_NEAR(parallel.centre_deflection, serial.centre_deflection,
              tolerance * std::fabs(serial.centre_deflection));
  EXPECT_NEAR(parallel.internal, serial.internal, tolerance * serial.internal);
  EXPECT_NEAR(parallel.kinetic, serial.kinetic, tolerance * serial.kinetic);
  EXPECT_NEAR(parallel.hourglass, serial.hourglass, tolerance * std::fabs(serial.internal));
  EXPECT_NEAR(parallel.plastic_strain, serial.plastic_strain, tolerance * serial.plastic_strain);
}

TEST(FemRanks, OneRankAndAllRanksAgreeToRoundOff) {
  const RunResult parallel = RunImpulsePlate(PETSC_COMM_WORLD);
  const RunResult serial = RunImpulsePlate(PETSC_COMM_SELF);
  ASSERT_GT(serial.plastic_strain, 0.0);  // the run is elastoplastic
  PetscPrintf(PETSC_COMM_WORLD, "centre deflection: all ranks %.17g, one rank %.17g\n",
              parallel.centre_deflection, serial.centre_deflection);
  ExpectRunsAgree(parallel, serial, 1e-9);
}

TEST(FemRanks, ErosionAgreesOnOneRankAndAllRanks) {
  const std::string tearing = "-shell_initial_velocity 0,0,150 -material_steel_failure_d1 0.1";
  const RunResult parallel = RunImpulsePlate(PETSC_COMM_WORLD, tearing);
  const RunResult serial = RunImpulsePlate(PETSC_COMM_SELF, tearing);
  ASSERT_GT(serial.eroded, 0u);
  EXPECT_EQ(parallel.eroded, serial.eroded);
  EXPECT_NEAR(parallel.centre_deflection, serial.centre_deflection,
              1e-9 * std::fabs(serial.centre_deflection));
  EXPECT_NEAR(parallel.internal, serial.internal, 1e-9 * serial.internal);
}

TEST(FemRanks, TrianglePlateAgreesOnOneRankAndAllRanksToRoundOff) {
  // Triangles are 3-vertex DMPlex cells, partitioned like the quads. Rate-independent J2: the
  // Cowper-Symonds factor 1 + (eps_dot/D)^(1/q) has an infinite slope at eps_dot = 0 and lifts
  // the rank-order round-off of points that start to yield to about 1e-10 (quads: 1e-12); without
  // it both element kinds agree to about 1e-16 (10 x 10 plate, 2 ranks).
  const std::string triangles = "-shell_plate_elements triangle -material_steel_rate_law none";
  const RunResult parallel = RunImpulsePlate(PETSC_COMM_WORLD, triangles);
  const RunResult serial = RunImpulsePlate(PETSC_COMM_SELF, triangles);
  ASSERT_GT(serial.plastic_strain, 0.0);  // the run is elastoplastic
  ASSERT_GT(std::fabs(serial.centre_deflection), 1e-3);
  PetscPrintf(PETSC_COMM_WORLD, "triangle centre deflection: all ranks %.17g, one rank %.17g\n",
              parallel.centre_deflection, serial.centre_deflection);
  ExpectRunsAgree(parallel, serial, 1e-12);
  EXPECT_EQ(parallel.hourglass, 0.0);  // triangles have no hourglass modes
}

TEST(FemRanks, MixedGmshMeshAgreesOnOneRankAndAllRanksToRoundOff) {
  // Gmsh quads and triangles in one DMPlex (4- and 3-vertex cells) split over the ranks;
  // rate-independent J2 as in the triangle plate test.
  const std::string mixed =
      std::string(kImpulseLoad) + "-shell_mesh " + WriteMixedGmshPlate() +
      " -shell_bc_boundary clamped -shell_monitor_point 0.25,0.25,0 -material_steel_rate_law none";
  const RunResult parallel = RunShell(PETSC_COMM_WORLD, mixed);
  const RunResult serial = RunShell(PETSC_COMM_SELF, mixed);
  ASSERT_GT(serial.plastic_strain, 0.0);
  ASSERT_GT(std::fabs(serial.centre_deflection), 1e-3);
  PetscPrintf(PETSC_COMM_WORLD, "mixed mesh centre deflection: all ranks %.17g, one rank %.17g\n",
              parallel.centre_deflection, serial.centre_deflection);
  ExpectRunsAgree(parallel, serial, 1e-12);
}

TEST(FemRanks, ChargeLoadWithRadiationAgreesOnOneRankAndAllRanks) {
  // -shell_pressure_profile charge (each cell's own history from its distance) with the radiation
  // term (each cell's own normal velocity): 50 g of TNT 0.1 m below the clamped plate's centre.
  const std::string charge =
      "-shell_plate_size 0.5,0.5 -shell_plate_cells 10,10 -shell_part_plate_thickness 0.005 "
      "-shell_bc_edge_xmin clamped -shell_bc_edge_xmax clamped -shell_bc_edge_ymin clamped "
      "-shell_bc_edge_ymax clamped -shell_pressure_profile charge -shell_charge_mass 0.05 "
      "-shell_charge_centre 0.25,0.25,-0.1 -shell_pressure_impedance 1.48e6 "
      "-fem_erosion_fraction 0 -material_steel_rate_law none";
  const RunResult parallel = RunShell(PETSC_COMM_WORLD, charge);
  const RunResult serial = RunShell(PETSC_COMM_SELF, charge);
  ASSERT_GT(serial.plastic_strain, 0.0);
  ASSERT_GT(serial.centre_deflection, 1e-3);  // pushed away from the charge
  PetscPrintf(PETSC_COMM_WORLD, "charge centre deflection: all ranks %.17g, one rank %.17g\n",
              parallel.centre_deflection, serial.centre_deflection);
  ExpectRunsAgree(parallel, serial, 1e-10);
}

}  // namespace
