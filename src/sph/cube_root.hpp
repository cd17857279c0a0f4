// The cube root of the smoothing-length update h = eta (m / rho)^(1/3), without the library
// call (std::cbrt is a few per cent of a 3D SPH step): an initial estimate from the exponent
// bits (dividing the biased exponent and mantissa by three, about 3% off), then three Halley
// steps y <- y - y (y^3 - x) / (2 y^3 + x), each cubing the relative error, written as a
// correction so that the result is within a few ulp of cbrt(x) (relative 7e-16, measured against
// std::cbrt in tests/unit/test_cube_root.cpp). Outside [1e-200, 1e200] (and for zero, negative,
// infinite or NaN x) it is std::cbrt.
#pragma once
#include <cmath>
#include <cstdint>
#include <cstring>

namespace undex::sph {

inline double CubeRoot(double x) {
  if (!(x >= 1e-200 && x <= 1e200)) return std::cbrt(x);
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  bits = bits / 3 + 0x2A9F7893782DA1CEull;  // (1023 - 1023 / 3) << 52, tuned for the mantissa
  double y;
  std::memcpy(&y, &bits, sizeof y);
  for (int step = 0; step < 3; ++step) {
    const double y3 = y * y * y;
    y -= y * (y3 - x) / (2.0 * y3 + x);
  }
  return y;
}

}  // namespace undex::sph
