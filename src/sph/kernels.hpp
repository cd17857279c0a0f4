// SPH smoothing kernels with compact support 2h: cubic B-spline (Monaghan & Lattanzio 1985) and
// Wendland C2 (Wendland 1995; 1D form of the same smoothness), normalised in 1, 2 and 3 D.
// W(r, h) = sigma_d / h^d * f(q), q = r / h. The gradient is returned as a factor F with
// grad_i W(x_i - x_j, h) = F * (x_i - x_j), F = sigma_d / h^(d+2) * f'(q) / q, so no division
// by r is needed at q -> 0.
#pragma once
#include <cmath>

namespace undex::sph {

enum class KernelType : int { kCubicSpline = 0, kWendlandC2 = 1 };

inline constexpr double kKernelSupport = 2.0;  // support radius in units of h
inline constexpr double kPi = 3.14159265358979323846;

// Normalisation sigma_d of f(q) so that the kernel integrates to one in `dim` dimensions.
inline double KernelNormalisation(KernelType type, int dim) {
  if (type == KernelType::kCubicSpline) {
    return dim == 1 ? 2.0 / 3.0 : dim == 2 ? 10.0 / (7.0 * kPi) : 1.0 / kPi;
  }
  return dim == 1 ? 5.0 / 8.0 : dim == 2 ? 7.0 / (4.0 * kPi) : 21.0 / (16.0 * kPi);
}

// max(t, 0) as a compare-and-select (std::fmax is a library call when NaN rules apply).
template <class T>
inline T PositivePart(T t) {
  return t > T(0) ? t : T(0);
}

// Shape f(q) and f'(q)/q of each kernel, templated so pair loops can be specialised.
template <KernelType type>
inline double KernelShape(double q, int dim);
template <KernelType type>
inline double KernelShapeDerivativeOverQ(double q, int dim);

// The pieces are written without branches (both evaluated, one selected; t = max(2 - q, 0)
// makes the outer piece vanish for q >= 2) so that pair loops compile to blends and vectorise;
// the values are the same as the piecewise definitions.
template <>
inline double KernelShape<KernelType::kCubicSpline>(double q, int) {
  const double inner = 1.0 - 1.5 * q * q + 0.75 * q * q * q;
  const double t = PositivePart(2.0 - q);
  const double outer = 0.25 * t * t * t;
  return q < 1.0 ? inner : outer;
}

template <>
inline double KernelShapeDerivativeOverQ<KernelType::kCubicSpline>(double q, int) {
  if (q < 1.0) return -3.0 + 2.25 * q;
  if (q < 2.0) {
    const double t = 2.0 - q;
    return -0.75 * t * t / q;
  }
  return 0.0;
}

// Wendland C2: f = (1 - q/2)^4 (2q + 1) in 2D/3D, f = (1 - q/2)^3 (1.5q + 1) in 1D.
template <>
inline double KernelShape<KernelType::kWendlandC2>(double q, int dim) {
  const double t = PositivePart(1.0 - 0.5 * q);
  if (dim == 1) return t * t * t * (1.5 * q + 1.0);
  const double t2 = t * t;
  return t2 * t2 * (2.0 * q + 1.0);
}

template <>
inline double KernelShapeDerivativeOverQ<KernelType::kWendlandC2>(double q, int dim) {
  const double t = PositivePart(1.0 - 0.5 * q);
  if (dim == 1) return -3.0 * t * t;
  return -5.0 * t * t * t;
}

// The same f'(q)/q given 1/q as well, so the hot loop needs no division here (q > 0); branch
// free like KernelShape. T is the loop's arithmetic type (double, or float in the
// mixed-precision loop); the constants are exact in both.
template <KernelType type, class T>
inline T KernelShapeDerivativeOverQ(T q, T inverse_q, int dim) {
  if constexpr (type == KernelType::kCubicSpline) {
    const T inner = T(-3.0) + T(2.25) * q;
    const T t = PositivePart(T(2.0) - q);
    const T outer = T(-0.75) * t * t * inverse_q;
    return q < T(1.0) ? inner : outer;
  } else {
    const T t = PositivePart(T(1.0) - T(0.5) * q);
    if (dim == 1) return T(-3.0) * t * t;
    return T(-5.0) * t * t * t;
  }
}

// Runtime-dispatched kernel for code off the hot path (probes, tests, set-up).
struct Kernel {
  KernelType type = KernelType::kCubicSpline;
  int dim = 3;

  double Value(double r, double h) const {
    const double q = r / h;
    const double f = type == KernelType::kCubicSpline
                         ? KernelShape<KernelType::kCubicSpline>(q, dim)
                         : KernelShape<KernelType::kWendlandC2>(q, dim);
    return KernelNormalisation(type, dim) / std::pow(h, dim) * f;
  }
  // F with grad_i W = F * (x_i - x_j).
  double GradientFactor(double r, double h) const {
    const double q = r / h;
    const double g = type == KernelType::kCubicSpline
                         ? KernelShapeDerivativeOverQ<KernelType::kCubicSpline>(q, dim)
                         : KernelShapeDerivativeOverQ<KernelType::kWendlandC2>(q, dim);
    return KernelNormalisation(type, dim) / std::pow(h, dim + 2) * g;
  }
};

}  // namespace undex::sph
