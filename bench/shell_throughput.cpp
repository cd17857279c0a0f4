// Benchmark: microseconds per element-cycle of the explicit FEM shell solver (Belytschko–Tsay,
// 5 integration points, elastoplastic steel) on an n x n clamped plate with an initial velocity.
// Usage: shell_throughput [-cells 200] [-steps 100]   (mpiexec -n N for N ranks)
#include <petscsys.h>

#include <string>

#include "fem/shell_solver.hpp"

static PetscErrorCode RunBenchmark() {
  PetscInt cells = 200, steps = 100;
  PetscFunctionBeginUser;
  PetscOptionsBegin(PETSC_COMM_WORLD, nullptr, "Shell throughput benchmark", nullptr);
  PetscCall(PetscOptionsInt("-cells", "Cells per plate side", nullptr, cells, &cells, nullptr));
  PetscCall(PetscOptionsInt("-steps", "Time steps to time", nullptr, steps, &steps, nullptr));
  PetscOptionsEnd();
  const std::string text = "-shell_plate_cells " + std::to_string(cells) + "," +
                           std::to_string(cells) +
                           " -shell_part_plate_thickness 0.005 -shell_initial_velocity 0,0,50"
                           " -shell_bc_edge_xmin clamped -shell_bc_edge_xmax clamped"
                           " -shell_bc_edge_ymin clamped -shell_bc_edge_ymax clamped";
  PetscCall(PetscOptionsInsertString(nullptr, text.c_str()));
  undex::fem::ShellSettings settings;
  PetscCall(undex::fem::ReadShellSettings(PETSC_COMM_WORLD, &settings));
  undex::fem::ShellSolver solver;
  PetscCall(solver.Setup(PETSC_COMM_WORLD, settings));
  PetscCall(solver.Run(1.0, 2));  // warm-up
  PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
  const double start = MPI_Wtime();
  PetscCall(solver.Run(1.0, steps));
  PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
  const double seconds = MPI_Wtime() - start;
  PetscMPIInt ranks;
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &ranks));
  const double element_cycles = static_cast<double>(solver.global_cells()) * steps;
  double plastic;
  PetscCall(solver.MaxPlasticStrain(&plastic));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD,
                        "shell_throughput: %d x %d cells, %d steps, %d ranks: %.3f us per "
                        "element-cycle (%.3f us x ranks), max plastic strain %.3g\n",
                        (int)cells, (int)cells, (int)steps, ranks, 1e6 * seconds / element_cycles,
                        1e6 * seconds * ranks / element_cycles, plastic));
  PetscFunctionReturn(0);
}

int main(int argc, char** argv) {
  if (PetscInitialize(&argc, &argv, nullptr, nullptr)) return 1;
  const PetscErrorCode error = RunBenchmark();
  if (PetscFinalize()) return 1;
  return error ? 1 : 0;
}
