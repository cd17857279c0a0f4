// Benchmark (not a test): the fluid force loop alone (ComputeFluidRates, src/sph/fluid_rates.cpp)
// on the periodic 3D box of bench/sph_throughput after a few steps, called repeatedly on the same
// state, one rank. Prints the median and the fastest call, nanoseconds per listed pair, and the
// per-particle part of a call (the same call with every neighbour row empty). Timing one kernel
// on a fixed state many times resolves changes of a few per cent that whole-step runs on a shared
// machine do not; to compare two builds, alternate their runs (docs/performance.md).
// Run: build/bench/fluid_rates_loop [-bench_n 40] [-bench_calls 30] [-sph_* solver options]
#include <petscsys.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "benchmark_box.hpp"
#include "sph/fluid_rates.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/neighbour_list.hpp"

namespace {

// Seconds of each of `calls` evaluations of the rates on `list`, sorted.
std::vector<double> TimeCalls(const undex::sph::Particles& particles,
                              const undex::sph::NeighbourList& list,
                              const undex::sph::ViscosityParameters& viscosity, PetscInt calls,
                              undex::sph::FluidRates* rates) {
  std::vector<double> seconds;
  for (PetscInt call = 0; call < calls; ++call) {
    const double start = MPI_Wtime();
    undex::sph::ComputeFluidRates(particles, list, undex::sph::KernelType::kCubicSpline, viscosity,
                                  rates);
    seconds.push_back(MPI_Wtime() - start);
  }
  std::sort(seconds.begin(), seconds.end());
  return seconds;
}

PetscErrorCode RunBenchmark(MPI_Comm comm) {
  PetscInt n = 40, calls = 30, warmup = 3;
  undex::materials::MaterialLibrary materials;
  undex::sph::FluidSolver solver;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "bench_", "Force loop benchmark", nullptr);
  PetscCall(
      PetscOptionsInt("-n", "Particles per side of the periodic box", nullptr, n, &n, nullptr));
  PetscCall(
      PetscOptionsInt("-calls", "Timed calls of the force loop", nullptr, calls, &calls, nullptr));
  PetscCall(PetscOptionsInt("-warmup", "Solver steps before the calls", nullptr, warmup, &warmup,
                            nullptr));
  PetscOptionsEnd();
  PetscCheck(n > 0 && calls > 0 && warmup >= 0, comm, PETSC_ERR_USER_INPUT,
             "-bench_n and -bench_calls must be positive and -bench_warmup not negative");
  PetscCall(SetUpBenchmarkBox(comm, n, warmup, &materials, &solver));
  const undex::sph::Particles& particles = solver.particles();
  // The pairs within the support now (the solver's own loop list also keeps a small margin).
  undex::sph::NeighbourList active, empty;
  undex::sph::CompactNeighbourList(particles, solver.neighbour_list(), &active);
  empty.half = active.half;
  empty.offsets.assign(active.offsets.size(), 0);
  const undex::sph::ViscosityParameters viscosity;  // the solver's defaults
  undex::sph::FluidRates rates;
  const std::vector<double> loop = TimeCalls(particles, active, viscosity, calls, &rates);
  const std::vector<double> per_particle = TimeCalls(particles, empty, viscosity, calls, &rates);
  const double pairs = static_cast<double>(active.n_pairs());
  PetscCall(PetscPrintf(comm,
                        "# fluid_rates_loop: periodic 3D box, %zu owned + %zu ghost particles, "
                        "%.0f listed pairs (%.1f per owned particle), %d calls\n",
                        particles.n_owned, particles.n_ghost(), pairs,
                        pairs / static_cast<double>(particles.n_owned), static_cast<int>(calls)));
  PetscCall(PetscPrintf(comm, "%12s %12s %14s %16s\n", "median ms", "fastest ms", "ns/pair",
                        "empty rows ms"));
  PetscCall(PetscPrintf(comm, "%12.2f %12.2f %14.2f %16.2f\n", 1e3 * loop[loop.size() / 2],
                        1e3 * loop.front(), 1e9 * loop[loop.size() / 2] / pairs,
                        1e3 * per_particle[per_particle.size() / 2]));
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char** argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscCall(RunBenchmark(PETSC_COMM_WORLD));
  PetscCall(PetscFinalize());
  return 0;
}
