// CubeRoot (src/sph/cube_root.hpp) against std::cbrt: within 1e-15 relative (about 4.5 ulp) over
// 60 decades, and std::cbrt itself outside its fast range and for the special values.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "sph/cube_root.hpp"

namespace undex::sph {
namespace {

TEST(CubeRoot, AgreesWithTheLibraryToRoundOff) {
  std::mt19937_64 generator(3);
  std::uniform_real_distribution<double> decade(-30.0, 30.0);
  double worst = 0.0;
  for (int k = 0; k < 200000; ++k) {
    const double x = std::pow(10.0, decade(generator));
    worst = std::max(worst, std::fabs(CubeRoot(x) - std::cbrt(x)) / std::cbrt(x));
  }
  EXPECT_LT(worst, 1e-15);
  for (const double x : {8.0, 27.0, 1e-6, 1e-9, 0.125}) {
    EXPECT_NEAR(CubeRoot(x), std::cbrt(x), 1e-15 * std::cbrt(x)) << x;
  }
}

TEST(CubeRoot, OutsideItsRangeIsTheLibrarys) {
  const double infinity = std::numeric_limits<double>::infinity();
  for (const double x : {0.0, -8.0, 1e-250, 1e250, infinity, std::numeric_limits<double>::min()}) {
    EXPECT_EQ(CubeRoot(x), std::cbrt(x)) << x;
  }
  EXPECT_TRUE(std::isnan(CubeRoot(std::numeric_limits<double>::quiet_NaN())));
}

}  // namespace
}  // namespace undex::sph
