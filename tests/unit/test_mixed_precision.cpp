// The mixed-precision force loop (FluidPrecision::kMixed, fluid_rates.hpp): the same pair terms
// as the double loop to single-precision round-off, in 1, 2 and 3 D and for both kernels; the
// pair forces still cancel to that round-off; and it refuses the evaluations it does not cover.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sph/fluid_rates.hpp"
#include "sph/neighbour_list.hpp"
#include "support/random_particles.hpp"

namespace undex::sph {
namespace {

double LargestOf(const std::vector<double>& values, std::size_t n) {
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, std::fabs(values[i]));
  return largest;
}

double LargestDifference(const std::vector<double>& a, const std::vector<double>& b,
                         std::size_t n) {
  double largest = 0.0;
  for (std::size_t i = 0; i < n; ++i) largest = std::max(largest, std::fabs(a[i] - b[i]));
  return largest;
}

// Masses over a factor of 10, positions in [0, 1) shifted by 1000 (the loop rounds them
// relative to the particles' centre, so the shift must not cost accuracy).
Particles ShiftedGas(int dim, unsigned seed) {
  Particles p = test_support::RandomGas(dim, 400, 400, seed,
                                        [](double u) { return std::pow(10.0, u - 0.5); });
  for (double& x : p.x) x += 1000.0;
  return p;
}

// The largest difference of each rate over its largest value, measured 3e-7 to 1.8e-6 in 2D and
// 3D and up to 3.9e-5 in 1D (400 random particles on a line have pairs far closer than the
// spacing, whose separation loses more of its digits to the float positions, about 6e-8 of the
// extent): bounds 1e-5 and 1e-4.
TEST(MixedPrecision, MatchesTheDoubleLoopToSingleRoundOff) {
  const ViscosityParameters viscosity{1.0, 2.0, 0.01, 0.0};
  for (const int dim : {1, 2, 3}) {
    for (const KernelType kernel : {KernelType::kCubicSpline, KernelType::kWendlandC2}) {
      const Particles p = ShiftedGas(dim, 40 + dim);
      NeighbourList list;
      BuildNeighbourList(p, 2.0, true, &list);
      FluidRates exact, mixed;
      ComputeFluidRates(p, list, kernel, viscosity, &exact);
      ComputeFluidRates(p, list, kernel, viscosity, &mixed, PairForm::kStandard,
                        AxisForm::kCompatible, FluidPrecision::kMixed);
      const std::size_t n = p.n_owned;
      const std::vector<double>* fields[2][6] = {
          {&exact.ax, &exact.ay, &exact.az, &exact.density_rate, &exact.energy_rate, &exact.max_mu},
          {&mixed.ax, &mixed.ay, &mixed.az, &mixed.density_rate, &mixed.energy_rate,
           &mixed.max_mu}};
      double largest_relative = 0.0;
      for (int field = 0; field < 6; ++field) {
        if (field >= dim && field < 3) continue;
        const double scale = LargestOf(*fields[0][field], n);
        ASSERT_GT(scale, 0.0) << "dim " << dim << ", field " << field;
        const double relative = LargestDifference(*fields[0][field], *fields[1][field], n) / scale;
        EXPECT_LT(relative, dim == 1 ? 1e-4 : 1e-5)
            << "dim " << dim << ", kernel " << static_cast<int>(kernel) << ", field " << field;
        largest_relative = std::max(largest_relative, relative);
      }
      // Single precision, not a double loop by another name.
      EXPECT_GT(largest_relative, 1e-9) << "dim " << dim;
    }
  }
}

// sum_i m_i a_i = 0 up to the rounding of the float sums: each pair's force acts on both sides,
// but each side's sum is rounded on its own.
TEST(MixedPrecision, PairForcesCancelToSingleRoundOff) {
  const ViscosityParameters viscosity{1.0, 2.0, 0.01, 0.0};
  const Particles p = ShiftedGas(3, 7);
  NeighbourList list;
  BuildNeighbourList(p, 2.0, true, &list);
  FluidRates rates;
  ComputeFluidRates(p, list, KernelType::kCubicSpline, viscosity, &rates, PairForm::kStandard,
                    AxisForm::kCompatible, FluidPrecision::kMixed);
  const std::vector<double>* accelerations[3] = {&rates.ax, &rates.ay, &rates.az};
  for (int axis = 0; axis < 3; ++axis) {
    double momentum = 0.0, magnitude = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      momentum += p.mass[i] * (*accelerations[axis])[i];
      magnitude += p.mass[i] * std::fabs((*accelerations[axis])[i]);
    }
    ASSERT_GT(magnitude, 0.0);
    EXPECT_LT(std::fabs(momentum), 1e-6 * magnitude) << "axis " << axis;
  }
}

TEST(MixedPrecision, RefusesWhatItDoesNotCover) {
  const Particles planar = ShiftedGas(2, 3);
  NeighbourList half, full;
  BuildNeighbourList(planar, 2.0, true, &half);
  BuildNeighbourList(planar, 2.0, false, &full);
  const ViscosityParameters plain{1.0, 2.0, 0.01, 0.0};
  const ViscosityParameters heat{1.0, 2.0, 0.01, 0.3};
  ViscosityParameters switched = plain;
  switched.use_switch = true;
  Particles rings = planar;
  rings.geometry = Geometry::kAxisymmetric;
  EXPECT_TRUE(MixedPrecisionApplies(planar, half, plain, PairForm::kStandard));
  EXPECT_FALSE(MixedPrecisionApplies(planar, full, plain, PairForm::kStandard));
  EXPECT_FALSE(MixedPrecisionApplies(planar, half, heat, PairForm::kStandard));
  EXPECT_FALSE(MixedPrecisionApplies(planar, half, switched, PairForm::kStandard));
  EXPECT_FALSE(MixedPrecisionApplies(rings, half, plain, PairForm::kStandard));
  for (const PairForm form :
       {PairForm::kVolume, PairForm::kInterfaceRiemann, PairForm::kInterfaceVolume}) {
    EXPECT_FALSE(MixedPrecisionApplies(planar, half, plain, form));
  }
  FluidRates rates;
  EXPECT_THROW(
      ComputeFluidRates(planar, full, KernelType::kCubicSpline, plain, &rates, PairForm::kStandard,
                        AxisForm::kCompatible, FluidPrecision::kMixed),
      std::invalid_argument);
}

}  // namespace
}  // namespace undex::sph
