// Benchmark (not a test): SPH fluid throughput on the periodic 3D box (simple cubic lattice,
// h/dx = 1.3, support 2.6 dx). Prints particle-steps per second, nanoseconds per pair
// interaction, the mean neighbour count, memory per particle (the solver's arrays) and how the
// cost grows with N.
// Run: [mpiexec -n R] build/bench/sph_throughput [-bench_n 22,40,100] [-bench_steps 20]
//      [-sph_* solver options, e.g. -sph_density continuity -sph_kernel wendland]
#include <petscsys.h>

#include <cmath>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include "benchmark_box.hpp"
#include "core/error.hpp"
#include "core/stages.hpp"
#include "materials/material_library.hpp"
#include "sph/fluid_solver.hpp"

namespace {

// Pairs (i, j), i owned, closer than the kernel support 2 hbar: the interactions that matter
// (the neighbour list also holds the Verlet-skin pairs). Counted once per owned particle: a pair
// of two owned particles, or of i and a translated ghost when the list holds such a pair in one
// row only (FluidSolver::TranslatedPairsOnce; otherwise every ghost counts as one side), counts
// for both sides.
long CountInteractingNeighbours(const undex::sph::FluidSolver& solver) {
  const undex::sph::Particles& p = solver.particles();
  const undex::sph::NeighbourList& list = solver.neighbour_list();
  const std::vector<undex::sph::GhostKind> kinds =
      solver.TranslatedPairsOnce()
          ? solver.domain().ghost_kinds()
          : std::vector<undex::sph::GhostKind>(p.n_ghost(), undex::sph::GhostKind::kMirror);
  long count = 0;
  for (std::size_t i = 0; i < list.n_owned(); ++i) {
    for (std::int64_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::size_t j = list.indices[k];
      const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
      const double support = p.smoothing_length[i] + p.smoothing_length[j];  // 2 hbar
      const bool both_sides =
          j < p.n_owned || kinds[j - p.n_owned] != undex::sph::GhostKind::kMirror;
      if (dx * dx + dy * dy + dz * dz < support * support) count += both_sides ? 2 : 1;
    }
  }
  return count;
}

// CPU seconds used by this process (all threads): on a shared machine the wall clock also
// counts time the process waited for a core, this does not.
double ProcessCpuSeconds() {
  timespec now{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &now);
  return static_cast<double>(now.tv_sec) + 1e-9 * static_cast<double>(now.tv_nsec);
}

// Bytes held by the solver's per-particle data on this rank: every particle field (owned and
// ghost), the neighbour list (candidates with the skin), and, estimated from the list, its
// per-evaluation compacted copy and the two sets of rate arrays (6 doubles per particle each),
// and the pair loops' packed records kept with the rates.
double SolverBytes(const undex::sph::FluidSolver& solver) {
  auto& particles = const_cast<undex::sph::Particles&>(solver.particles());  // read only
  double bytes = 0.0;
  particles.ForEachField([&bytes](const char*, auto& field) {
    bytes += static_cast<double>(field.capacity() * sizeof(field[0]));
  });
  const undex::sph::NeighbourList& list = solver.neighbour_list();
  const double list_bytes = static_cast<double>(list.offsets.capacity() * sizeof(std::int64_t) +
                                                list.indices.capacity() * sizeof(std::int32_t));
  bytes += 2.0 * list_bytes;  // list + compacted copy
  bytes += 2.0 * 6.0 * sizeof(double) * static_cast<double>(particles.size());  // rate arrays
  bytes += static_cast<double>(solver.rate_storage_bytes());  // the pair loops' packed records
  return bytes;
}

struct Measurement {
  long n_particles = 0;
  double seconds_per_step = 0, particle_steps_per_second = 0, ns_per_pair = 0;
  double mean_neighbours = 0, bytes_per_particle = 0, pairs_per_step = 0;
  double listed_per_particle = 0;  // neighbour-list entries per owned particle (with the skin)
  long rebuilds = 0;               // neighbour-list rebuilds during the timed steps
  long compactions = 0;            // compactions of the list (to 2 hbar + margin), likewise
  double cpu_fraction = 0;         // CPU seconds / wall seconds of the timed steps (all ranks)
  // Seconds per step (rank 0) in the pair loops and EOS, in the neighbour search (list reuse
  // check, rebuilds, ghost refresh) and, inside both, the halo exchange.
  double forces = 0, neighbour_search = 0, halo = 0, integration = 0;
};

PetscErrorCode MeasureBox(MPI_Comm comm, PetscInt n, PetscInt steps, PetscInt warmup,
                          Measurement* result) {
  undex::materials::MaterialLibrary materials;
  undex::sph::FluidSolver solver;
  PetscFunctionBeginUser;
  PetscCall(SetUpBenchmarkBox(comm, n, warmup, &materials, &solver));
  PetscCallMPI(MPI_Barrier(comm));
  undex::ResetStageTimes();
  const long rebuilds_before = solver.n_rebuilds();
  const long compactions_before = solver.n_compactions();
  const double start = MPI_Wtime(), cpu_start = ProcessCpuSeconds();
  for (PetscInt s = 0; s < steps; ++s) PetscCall(solver.Step(1e30));
  const double cpu_local = ProcessCpuSeconds() - cpu_start;
  PetscCallMPI(MPI_Barrier(comm));
  const double elapsed = MPI_Wtime() - start;
  double cpu_global = 0.0;
  PetscCallMPI(MPI_Allreduce(&cpu_local, &cpu_global, 1, MPI_DOUBLE, MPI_SUM, comm));
  result->rebuilds = solver.n_rebuilds() - rebuilds_before;
  result->compactions = solver.n_compactions() - compactions_before;
  result->forces = undex::StageSeconds(undex::Stage::kForces) / steps;
  result->neighbour_search = undex::StageSeconds(undex::Stage::kNeighbourSearch) / steps;
  result->halo = undex::StageSeconds(undex::Stage::kHaloExchange) / steps;
  result->integration = undex::StageSeconds(undex::Stage::kIntegration) / steps;

  long local[3] = {static_cast<long>(solver.particles().n_owned),
                   CountInteractingNeighbours(solver), solver.neighbour_list().n_pairs()};
  long global[3] = {0, 0, 0};
  double memory_local = SolverBytes(solver), memory_global = 0.0;
  PetscCallMPI(MPI_Allreduce(local, global, 3, MPI_LONG, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(&memory_local, &memory_global, 1, MPI_DOUBLE, MPI_SUM, comm));
  result->n_particles = global[0];
  result->seconds_per_step = elapsed / steps;
  result->particle_steps_per_second = global[0] * steps / elapsed;
  result->mean_neighbours = static_cast<double>(global[1]) / global[0];
  result->pairs_per_step = 0.5 * global[1];  // each interacting pair once
  result->listed_per_particle = static_cast<double>(global[2]) / global[0];
  int n_ranks = 1;
  PetscCallMPI(MPI_Comm_size(comm, &n_ranks));
  // Core-nanoseconds per unique pair per step (all ranks' time, as a per-core cost).
  result->ns_per_pair = 1e9 * elapsed * n_ranks / (steps * result->pairs_per_step);
  result->bytes_per_particle = memory_global / global[0];
  result->cpu_fraction = cpu_global / (elapsed * n_ranks);
  PetscFunctionReturn(0);
}

PetscErrorCode RunBenchmark(MPI_Comm comm) {
  PetscInt sizes[16] = {22, 40, 47, 100};
  PetscInt n_sizes = 16, steps = 20, warmup = 3;  // up to 16 sizes; 4 by default
  int n_ranks = 1;
  PetscFunctionBeginUser;
  PetscOptionsBegin(comm, "bench_", "SPH throughput benchmark", nullptr);
  PetscBool sizes_given = PETSC_FALSE;
  PetscCall(PetscOptionsIntArray("-n", "Particles per side of the periodic box (a list)", nullptr,
                                 sizes, &n_sizes, &sizes_given));
  if (!sizes_given) n_sizes = 4;  // (PETSc sets the count to 0 when the option is absent)
  PetscCall(PetscOptionsInt("-steps", "Timed steps per size", nullptr, steps, &steps, nullptr));
  PetscCall(PetscOptionsInt("-warmup", "Untimed steps first", nullptr, warmup, &warmup, nullptr));
  PetscOptionsEnd();
  PetscCheck(steps > 0 && n_sizes > 0, comm, PETSC_ERR_USER_INPUT,
             "-bench_steps and -bench_n must be positive");
  PetscCallMPI(MPI_Comm_size(comm, &n_ranks));
  PetscCall(
      PetscPrintf(comm,
                  "# sph_throughput: periodic 3D box, h/dx = 1.3 (support 2.6 dx), %d rank(s), "
                  "%d timed steps\n",
                  n_ranks, static_cast<int>(steps)));
  PetscCall(PetscPrintf(comm, "%10s %12s %14s %10s %12s %10s %14s\n", "particles", "neighbours",
                        "Mparticle-st/s", "ns/pair", "s/step", "B/particle", "cost/N (rel.)"));
  std::vector<Measurement> results;
  double first_cost_per_particle = 0.0;
  for (PetscInt k = 0; k < n_sizes; ++k) {
    Measurement m;
    PetscCall(MeasureBox(comm, sizes[k], steps, warmup, &m));
    const double cost_per_particle = m.seconds_per_step / m.n_particles;
    if (k == 0) first_cost_per_particle = cost_per_particle;
    PetscCall(PetscPrintf(comm, "%10ld %12.1f %14.3f %10.2f %12.4e %10.0f %14.2f\n", m.n_particles,
                          m.mean_neighbours, 1e-6 * m.particle_steps_per_second, m.ns_per_pair,
                          m.seconds_per_step, m.bytes_per_particle,
                          cost_per_particle / first_cost_per_particle));
    results.push_back(m);
  }
  // Where the time goes (rank 0's stage clocks; halo exchange is inside the other two stages).
  PetscCall(PetscPrintf(comm, "# per step, rank 0: %10s %8s %8s %8s %8s %8s %8s %8s %8s\n",
                        "particles", "forces", "nbr+halo", "halo", "integr.", "rebuilds",
                        "compact.", "listed/i", "cpu/wall"));
  for (const Measurement& m : results) {
    PetscCall(PetscPrintf(
        comm, "#                   %10ld %7.1f%% %7.1f%% %7.1f%% %7.1f%% %8ld %8ld %8.1f %8.2f\n",
        m.n_particles, 100.0 * m.forces / m.seconds_per_step,
        100.0 * m.neighbour_search / m.seconds_per_step, 100.0 * m.halo / m.seconds_per_step,
        100.0 * m.integration / m.seconds_per_step, m.rebuilds, m.compactions,
        m.listed_per_particle, m.cpu_fraction));
  }
  PetscFunctionReturn(0);
}

}  // namespace

int main(int argc, char** argv) {
  if (PetscInitialize(&argc, &argv, nullptr, "SPH throughput benchmark\n")) return 1;
  PetscErrorCode ierr = undex::InstallErrorHandler();
  if (!ierr) ierr = RunBenchmark(PETSC_COMM_WORLD);
  const PetscErrorCode finalize_error = PetscFinalize();
  return (ierr || finalize_error) ? 1 : 0;
}
