// Benchmark (not a test): the fluid force loop alone (ComputeFluidRates, src/sph/fluid_rates.cpp)
// on the periodic 3D box of bench/sph_throughput after a few steps, called repeatedly on the same
// state, one rank, in double and in mixed precision (-sph_precision, fluid_rates.hpp) call by
// call alternately. Prints per precision the median and the fastest call, nanoseconds per listed
// pair and the per-particle part of a call (the same call with every neighbour row empty); then
// the median of the paired mixed / double ratios and the largest difference of each rate
// between the two, relative to its largest value. Timing one kernel on a fixed state many times
// resolves changes of a few per cent that whole-step runs on a shared machine do not; to compare
// two builds, alternate their runs (docs/performance.md).
// Run: build/bench/fluid_rates_loop [-bench_n 40] [-bench_calls 30] [-sph_* solver options]
#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "benchmark_box.hpp"
#include "sph/fluid_rates.hpp"
#include "sph/fluid_solver.hpp"
#include "sph/neighbour_list.hpp"

namespace {

using undex::sph::FluidPrecision;

// Seconds of one evaluation of the rates on `list`.
double TimeCall(const undex::sph::Particles& particles, const undex::sph::NeighbourList& list,
                const undex::sph::ViscosityParameters& viscosity, FluidPrecision precision,
                undex::sph::FluidRates* rates) {
  const double start = MPI_Wtime();
  undex::sph::ComputeFluidRates(particles, list, undex::sph::KernelType::kCubicSpline, viscosity,
                                rates, undex::sph::PairForm::kStandard,
                                undex::sph::AxisForm::kCompatible, precision);
  return MPI_Wtime() - start;
}

double Median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

// The largest |a_k - b_k| over the largest |a_k|, owned particles.
double RelativeDifference(const std::vector<double>& a, const std::vector<double>& b,
                          std::size_t n) {
  double largest = 0.0, difference = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    largest = std::max(largest, std::abs(a[k]));
    difference = std::max(difference, std::abs(a[k] - b[k]));
  }
  return largest > 0.0 ? difference / largest : difference;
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
  const FluidPrecision precisions[2] = {FluidPrecision::kDouble, FluidPrecision::kMixed};
  undex::sph::FluidRates rates[2];
  std::vector<double> loop[2], per_particle[2], ratio;
  for (PetscInt call = 0; call < calls; ++call) {
    for (int k = 0; k < 2; ++k) {  // alternating which goes first
      const int m = (call % 2 == 0) ? k : 1 - k;
      loop[m].push_back(TimeCall(particles, active, viscosity, precisions[m], &rates[m]));
    }
    ratio.push_back(loop[1].back() / loop[0].back());
  }
  undex::sph::FluidRates scratch;
  for (PetscInt call = 0; call < calls; ++call) {
    for (int m = 0; m < 2; ++m) {
      per_particle[m].push_back(TimeCall(particles, empty, viscosity, precisions[m], &scratch));
    }
  }
  const double pairs = static_cast<double>(active.n_pairs());
  PetscCall(PetscPrintf(comm,
                        "# fluid_rates_loop: periodic 3D box, %zu owned + %zu ghost particles, "
                        "%.0f listed pairs (%.1f per owned particle), %d calls\n",
                        particles.n_owned, particles.n_ghost(), pairs,
                        pairs / static_cast<double>(particles.n_owned), static_cast<int>(calls)));
  PetscCall(PetscPrintf(comm, "%10s %12s %12s %14s %16s\n", "precision", "median ms", "fastest ms",
                        "ns/pair", "empty rows ms"));
  for (int m = 0; m < 2; ++m) {
    const double median = Median(loop[m]);
    PetscCall(PetscPrintf(comm, "%10s %12.2f %12.2f %14.2f %16.2f\n", m == 0 ? "double" : "mixed",
                          1e3 * median, 1e3 * *std::min_element(loop[m].begin(), loop[m].end()),
                          1e9 * median / pairs, 1e3 * Median(per_particle[m])));
  }
  const std::size_t n_owned = particles.n_owned;
  PetscCall(PetscPrintf(
      comm,
      "mixed / double, median of the paired calls: %.3f; largest difference over largest value: "
      "a_x %.2e, drho/dt %.2e, de/dt %.2e, mu %.2e\n",
      Median(ratio), RelativeDifference(rates[0].ax, rates[1].ax, n_owned),
      RelativeDifference(rates[0].density_rate, rates[1].density_rate, n_owned),
      RelativeDifference(rates[0].energy_rate, rates[1].energy_rate, n_owned),
      RelativeDifference(rates[0].max_mu, rates[1].max_mu, n_owned)));
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char** argv) {
  PetscCall(PetscInitialize(&argc, &argv, nullptr, nullptr));
  PetscCall(RunBenchmark(PETSC_COMM_WORLD));
  PetscCall(PetscFinalize());
  return 0;
}
