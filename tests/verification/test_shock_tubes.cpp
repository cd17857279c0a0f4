// Shock tubes against the exact Riemann solution: Sod (L1 density error at three resolutions and
// its fitted order, against PySPH's published figures), a strong shock (pressure ratio 1e5), a
// double rarefaction to near vacuum, and a stiffened-gas water-air tube. The solver runs
// in-process through FluidSolver and the shock_tube scene, configured by PETSc options.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

#include "analytic/exact_riemann.hpp"
#include "analytic/l1_error.hpp"
#include "app/scenes/fluid_scene.hpp"
#include "materials/material_library.hpp"
#include "sph/fluid_solver.hpp"
#include "support/scoped_options.hpp"

namespace undex {
namespace {

using test_support::OptionList;
using test_support::ScopedOptions;

struct TubeResult {
  bool finished = false;   // reached the end time without an error
  bool admissible = true;  // no NaN, no non-positive density, on every rank
  double time = 0.0;
  long steps = 0;
  double l1 = 0.0;  // sum over ranks of sum_j (m_j/rho_j) |rho_j - rho_exact(x_j)|
  double wall_seconds = 0.0;
  double min_density = 0.0;
  long n_particles = 0;
  std::vector<double> x, density, velocity, pressure;  // this rank's owned particles at the end
};

struct TubeSetup {
  std::string name;
  analytic::RiemannProblem problem;  // the exact solution's states and gases
  OptionList options;                // scene, material and solver options
  double x0 = 0.0;
  double end_time = 0.0;
  double window_lower = -0.4, window_upper = 0.4;
};

// Runs the shock_tube scene to setup.end_time and measures the L1 density error in the window.
// Collective on PETSC_COMM_WORLD.
PetscErrorCode RunShockTube(const TubeSetup& setup, TubeResult* result) {
  const MPI_Comm comm = PETSC_COMM_WORLD;
  PetscFunctionBeginUser;
  ScopedOptions scoped(setup.options);
  const auto start = std::chrono::steady_clock::now();
  materials::MaterialLibrary materials;
  PetscCall(materials.SetFromOptions(comm));
  FluidScene scene;
  PetscCall(CreateFluidScene(comm, "shock_tube", materials, &scene));
  sph::FluidSolver solver;
  PetscCall(solver.SetFromOptions(comm));
  PetscCall(solver.Setup(&materials, scene.domain, std::move(scene.particles)));
  // Steps stop at end_time exactly; an unstable state makes Step fail, which ends the run here.
  PetscErrorCode step_error = 0;
  PetscCall(PetscPushErrorHandler(PetscReturnErrorHandler, nullptr));
  while (solver.time() < setup.end_time * (1.0 - 1e-12)) {
    step_error = solver.Step(setup.end_time - solver.time());
    if (step_error) break;
  }
  PetscCall(PetscPopErrorHandler());
  result->finished = step_error == 0;
  result->time = solver.time();
  result->steps = solver.step_count();
  result->wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const sph::Particles& particles = solver.particles();
  const std::size_t n_owned = particles.n_owned;
  analytic::RiemannSolution exact;
  PetscCheck(analytic::SolveExactRiemann(setup.problem, &exact), comm, PETSC_ERR_PLIB,
             "exact Riemann solver failed for %s", setup.name.c_str());
  const double time = solver.time();
  const double x0 = setup.x0;
  auto exact_density = [&](double x) {
    return analytic::SampleExactRiemann(exact, (x - x0) / time).density;
  };
  double local_l1 =
      analytic::DensityL1Error(particles.x.data(), particles.mass.data(), particles.density.data(),
                               n_owned, setup.window_lower, setup.window_upper, exact_density);
  int local_bad = 0;
  double local_min = 1e300;
  for (std::size_t i = 0; i < n_owned; ++i) {
    const double rho = particles.density[i];
    if (!(rho > 0.0) || !std::isfinite(particles.x[i]) || !std::isfinite(particles.vx[i]) ||
        !std::isfinite(particles.pressure[i]) || !std::isfinite(particles.energy[i])) {
      local_bad = 1;
    }
    local_min = std::min(local_min, rho);
  }
  int any_bad = 0;
  long local_n = static_cast<long>(n_owned), global_n = 0;
  PetscCallMPI(MPI_Allreduce(&local_l1, &result->l1, 1, MPI_DOUBLE, MPI_SUM, comm));
  PetscCallMPI(MPI_Allreduce(&local_bad, &any_bad, 1, MPI_INT, MPI_MAX, comm));
  PetscCallMPI(MPI_Allreduce(&local_min, &result->min_density, 1, MPI_DOUBLE, MPI_MIN, comm));
  PetscCallMPI(MPI_Allreduce(&local_n, &global_n, 1, MPI_LONG, MPI_SUM, comm));
  result->admissible = any_bad == 0;
  result->n_particles = global_n;
  result->x.assign(particles.x.begin(), particles.x.begin() + n_owned);
  result->density.assign(particles.density.begin(), particles.density.begin() + n_owned);
  result->velocity.assign(particles.vx.begin(), particles.vx.begin() + n_owned);
  result->pressure.assign(particles.pressure.begin(), particles.pressure.begin() + n_owned);
  PetscFunctionReturn(0);
}

// One machine-readable line per figure, for bench/verification/sph_verification.py.
void Report(const std::string& benchmark, const std::string& key, double value) {
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (rank == 0) std::printf("VERIFY %s %s %.6g\n", benchmark.c_str(), key.c_str(), value);
  ::testing::Test::RecordProperty(benchmark + "_" + key, std::to_string(value));
}

// With UNDEX_VERIFICATION_DIR set, writes <dir>/<name>.csv: x, rho, u, p of the final particles
// (rank 0's share: run these on one rank), and <dir>/<name>_exact.csv: the exact solution on
// 2001 points over the tube, for the profile plots of bench/verification/sph_verification.py.
void WriteProfile(const std::string& name, const TubeResult& result, const TubeSetup& setup,
                  double tube_lower, double tube_upper) {
  const char* dir = std::getenv("UNDEX_VERIFICATION_DIR");
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  if (!dir || rank != 0) return;
  analytic::RiemannSolution exact;
  if (!analytic::SolveExactRiemann(setup.problem, &exact)) return;
  const std::string path = std::string(dir) + "/" + name + ".csv";
  if (FILE* file = std::fopen(path.c_str(), "w")) {
    std::fprintf(file, "x,density,velocity,pressure\n");
    for (std::size_t i = 0; i < result.x.size(); ++i) {
      std::fprintf(file, "%.10g,%.10g,%.10g,%.10g\n", result.x[i], result.density[i],
                   result.velocity[i], result.pressure[i]);
    }
    std::fclose(file);
  }
  const std::string exact_path = std::string(dir) + "/" + name + "_exact.csv";
  if (FILE* file = std::fopen(exact_path.c_str(), "w")) {
    std::fprintf(file, "x,density,velocity,pressure\n");
    const int n_points = 2001;
    for (int k = 0; k < n_points; ++k) {
      const double x = tube_lower + (tube_upper - tube_lower) * k / (n_points - 1);
      const analytic::SampledState state =
          analytic::SampleExactRiemann(exact, (x - setup.x0) / result.time);
      std::fprintf(file, "%.10g,%.10g,%.10g,%.10g\n", x, state.density, state.velocity,
                   state.pressure);
    }
    std::fclose(file);
  }
}

analytic::RiemannProblem IdealTube(analytic::PrimitiveState left, analytic::PrimitiveState right) {
  analytic::RiemannProblem problem;
  problem.left = left;
  problem.right = right;
  problem.left_gas = problem.right_gas = analytic::GasLaw{1.4, 0.0};
  return problem;
}

std::string StateOption(const analytic::PrimitiveState& state) {
  char text[128];
  std::snprintf(text, sizeof(text), "%.17g,%.17g,%.17g", state.density, state.velocity,
                state.pressure);
  return text;
}

// The SPH settings of these tests: summation density (the default) with h = 1.0 (m/rho) in 1D.
// With the cubic spline the lattice sum sum_j m W(x_i - x_j, h) of a uniform 1D lattice equals
// rho exactly at h/dx = 1 and 2, but is 0.35% high at the default h/dx = 1.3 (0.18% at 1.2); that
// uniform offset alone adds about 0.0027 to the Sod L1 at every resolution and stops its
// convergence (docs/verification/sph.md has the figures for both).
const OptionList kSolverOptions = {{"-sph_density", "summation"}, {"-sph_h_factor", "1.0"}};

OptionList WithSolverOptions(OptionList options) {
  options.insert(options.end(), kSolverOptions.begin(), kSolverOptions.end());
  return options;
}

// An ideal-gas (air, gamma = 1.4) tube on [-0.5, 0.5] with the interface at 0.
TubeSetup AirTube(const std::string& name, analytic::PrimitiveState left,
                  analytic::PrimitiveState right, int n_left, double end_time,
                  const std::string& boundary) {
  TubeSetup setup;
  setup.name = name;
  setup.problem = IdealTube(left, right);
  setup.end_time = end_time;
  setup.options = WithSolverOptions({{"-shock_tube_left", StateOption(left)},
                                     {"-shock_tube_right", StateOption(right)},
                                     {"-shock_tube_x0", "0"},
                                     {"-shock_tube_range", "-0.5,0.5"},
                                     {"-shock_tube_n_left", std::to_string(n_left)},
                                     {"-shock_tube_boundary", boundary}});
  return setup;
}

// Least-squares slope of log(error) against log(n): the observed order of convergence.
double FittedOrder(const std::vector<double>& n, const std::vector<double>& error) {
  double mean_x = 0, mean_y = 0;
  for (std::size_t k = 0; k < n.size(); ++k) {
    mean_x += std::log(n[k]) / n.size();
    mean_y += std::log(error[k]) / n.size();
  }
  double sxy = 0, sxx = 0;
  for (std::size_t k = 0; k < n.size(); ++k) {
    sxy += (std::log(n[k]) - mean_x) * (std::log(error[k]) - mean_y);
    sxx += (std::log(n[k]) - mean_x) * (std::log(n[k]) - mean_x);
  }
  return -sxy / sxx;
}

// Sod (1978): 1,0,1 | 0.125,0,0.1, gamma = 1.4, t = 0.15, L1 over -0.4 < x < 0.4, at 160, 320 and
// 640 particles left of the interface. `extra_options` override the test's SPH settings. Returns
// the L1 errors; reports them (tagged `tag`_<n>) and the fitted order (`tag`).
std::vector<double> SodConvergence(const std::string& tag, const OptionList& extra_options) {
  const std::vector<int> resolutions = {160, 320, 640};
  std::vector<double> n_values, l1_values;
  for (int n_left : resolutions) {
    TubeSetup setup = AirTube(tag + "_" + std::to_string(n_left), {1.0, 0.0, 1.0},
                              {0.125, 0.0, 0.1}, n_left, 0.15, "wall");
    for (const auto& option : extra_options) {
      bool replaced = false;
      for (auto& existing : setup.options) {
        if (existing.first == option.first) existing.second = option.second, replaced = true;
      }
      if (!replaced) setup.options.push_back(option);
    }
    TubeResult result;
    EXPECT_EQ(RunShockTube(setup, &result), 0);
    EXPECT_TRUE(result.finished) << setup.name << " stopped at t = " << result.time;
    EXPECT_TRUE(result.admissible) << setup.name;
    Report(setup.name, "l1", result.l1);
    Report(setup.name, "steps", result.steps);
    Report(setup.name, "wall_s", result.wall_seconds);
    WriteProfile(setup.name, result, setup, -0.5, 0.5);
    n_values.push_back(n_left);
    l1_values.push_back(result.finished ? result.l1 : 1.0);
  }
  Report(tag, "order", FittedOrder(n_values, l1_values));
  return l1_values;
}

// Reference: PySPH's Sod shock-tube example (scheme mpm, h/dx = 1.2), L1 = 0.0092, 0.0051, 0.0026
// at 160, 320 and 640 particles on the left (order about 0.9). Measured here: 0.00457, 0.00237,
// 0.00119, order 0.97.
TEST(ShockTube, SodMatchesOrBeatsPySphAndConverges) {
  const std::vector<double> pysph_l1 = {0.0092, 0.0051, 0.0026};
  const std::vector<double> l1 = SodConvergence("sod", {});
  ASSERT_EQ(l1.size(), pysph_l1.size());
  for (std::size_t k = 0; k < l1.size(); ++k) EXPECT_LE(l1[k], pysph_l1[k]) << "resolution " << k;
  EXPECT_GE(FittedOrder({160, 320, 640}, l1), 0.8);
}

// The mixed-precision force loop (-sph_precision mixed) on the same three tubes: the L1 errors
// within 0.5% of the double loop's (measured 0.006%, 0.03%, 0.1%), so within PySPH's too.
TEST(ShockTube, SodMixedPrecisionMatchesDouble) {
  const std::vector<double> pysph_l1 = {0.0092, 0.0051, 0.0026};
  const std::vector<double> exact = SodConvergence("sod_double", {});
  const std::vector<double> mixed = SodConvergence("sod_mixed", {{"-sph_precision", "mixed"}});
  ASSERT_EQ(mixed.size(), exact.size());
  for (std::size_t k = 0; k < mixed.size(); ++k) {
    EXPECT_LE(std::abs(mixed[k] - exact[k]), 5e-3 * exact[k]) << "resolution " << k;
    EXPECT_LE(mixed[k], pysph_l1[k]) << "resolution " << k;
  }
}

// The same at the solver's default h = 1.3 (m/rho), where the 1D lattice sum is 0.35% high: the
// error stalls near 0.0027 (measured 0.0068, 0.0044, 0.0031, order 0.6). For the docs, not the
// suite: verification_tests --gtest_also_run_disabled_tests --gtest_filter='*DISABLED_SodAt*'
TEST(ShockTube, DISABLED_SodAtDefaultSmoothingLength) {
  const std::vector<double> l1 = SodConvergence("sod_h1.3", {{"-sph_h_factor", "1.3"}});
  for (std::size_t k = 1; k < l1.size(); ++k) EXPECT_LT(l1[k], l1[k - 1]);
  // The floor: 0.8 (window length) x 0.0035 (lattice-sum excess) of uniform offset.
  EXPECT_GT(l1.back(), 0.8 * 0.0030);
}

// Runs a tube that must reach its end time with an admissible state, reports its figures and
// checks the L1 error against a bound measured with this code (see the test).
void ExpectTubeWithinBound(const TubeSetup& setup, double tube_lower, double tube_upper,
                           double l1_bound) {
  TubeResult result;
  ASSERT_EQ(RunShockTube(setup, &result), 0);
  EXPECT_TRUE(result.finished) << setup.name << " stopped at t = " << result.time;
  EXPECT_TRUE(result.admissible) << setup.name << ": NaN or non-positive density";
  EXPECT_GT(result.min_density, 0.0);
  Report(setup.name, "l1", result.l1);
  Report(setup.name, "min_density", result.min_density);
  Report(setup.name, "steps", result.steps);
  Report(setup.name, "wall_s", result.wall_seconds);
  WriteProfile(setup.name, result, setup, tube_lower, tube_upper);
  EXPECT_LE(result.l1, l1_bound) << setup.name;
}

// Toro (2009) Test 3: 1,0,1000 | 1,0,0.01, pressure ratio 1e5, t = 0.012. L1 measured 0.0052 at
// n_left = 400 (0.0107 at 200: first order); the bound is that x 1.2.
TEST(ShockTube, StrongShockPressureRatio1e5) {
  TubeSetup setup =
      AirTube("strong_shock_400", {1.0, 0.0, 1000.0}, {1.0, 0.0, 0.01}, 400, 0.012, "wall");
  ExpectTubeWithinBound(setup, -0.5, 0.5, 1.2 * 0.0052);
}

// Toro (2009) Test 2, the 123 problem: 1,-2,0.4 | 1,2,0.4, two rarefactions leaving a near vacuum
// (exact star density 0.0219) at t = 0.15. Open ends: the outflow is supersonic (|u| = 2 > c =
// 0.75), so nothing from the ends reaches the window. L1 measured 0.00044 at n_left = 400
// (0.0019 at 200); the bound is that x 1.2.
TEST(ShockTube, DoubleRarefactionToNearVacuum) {
  TubeSetup setup =
      AirTube("double_rarefaction_400", {1.0, -2.0, 0.4}, {1.0, 2.0, 0.4}, 400, 0.15, "open");
  ExpectTubeWithinBound(setup, -0.5, 0.5, 1.2 * 0.00044);
}

// Water-air: stiffened-gas water (gamma 4.4, p_inf 6e8 Pa, 1000 kg/m^3, 1 GPa) against air (50
// kg/m^3, 1 bar) on [0, 1] with the interface at 0.7, t = 240 us: a rarefaction into the water, a
// shock into the air. Equal-mass particles leave the air 20 times coarser (30 particles at
// n_left = 1400). L1 over 0.1 < x < 0.95 measured 0.98 kg/m^2 (0.12% of rho_water x length; 1.96
// at 700); the bound is that x 1.2.
TEST(ShockTube, StiffenedWaterAir) {
  TubeSetup setup;
  setup.name = "water_air_1400";
  setup.problem.left = {1000.0, 0.0, 1.0e9};
  setup.problem.right = {50.0, 0.0, 1.0e5};
  setup.problem.left_gas = {4.4, 6.0e8};
  setup.problem.right_gas = {1.4, 0.0};
  setup.x0 = 0.7;
  setup.end_time = 2.4e-4;
  setup.window_lower = 0.1;
  setup.window_upper = 0.95;
  setup.options = WithSolverOptions({{"-materials", "liquid,air"},
                                     {"-material_liquid_eos", "stiffened"},
                                     {"-material_liquid_gamma", "4.4"},
                                     {"-material_liquid_p_inf", "6e8"},
                                     {"-shock_tube_left_material", "liquid"},
                                     {"-shock_tube_right_material", "air"},
                                     {"-shock_tube_left", StateOption(setup.problem.left)},
                                     {"-shock_tube_right", StateOption(setup.problem.right)},
                                     {"-shock_tube_x0", "0.7"},
                                     {"-shock_tube_range", "0,1"},
                                     {"-shock_tube_n_left", "1400"},
                                     {"-shock_tube_boundary", "wall"}});
  ExpectTubeWithinBound(setup, 0.0, 1.0, 1.2 * 0.98);
}

}  // namespace
}  // namespace undex
