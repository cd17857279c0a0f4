// Gauss–Legendre quadrature on [-1, 1]; see gauss_legendre.hpp.
#include "core/gauss_legendre.hpp"

#include <cmath>

namespace undex {

void GaussLegendre(int n_points, double* abscissae, double* weights) {
  if (n_points == 1) {
    abscissae[0] = 0.0;
    weights[0] = 2.0;
    return;
  }
  // Newton iteration on the Legendre polynomial P_n from the usual cosine initial guesses.
  const double pi = 3.14159265358979323846;
  for (int i = 0; i < n_points; ++i) {
    double x = std::cos(pi * (i + 0.75) / (n_points + 0.5));
    double derivative = 1.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double previous = 1.0, current = x;  // P_{k-1}, P_k
      for (int k = 2; k <= n_points; ++k) {
        const double next = ((2.0 * k - 1.0) * x * current - (k - 1.0) * previous) / k;
        previous = current;
        current = next;
      }
      // P_n' = n (x P_n - P_{n-1}) / (x^2 - 1).
      derivative = n_points * (x * current - previous) / (x * x - 1.0);
      const double step = current / derivative;
      x -= step;
      if (std::fabs(step) < 1e-16) break;
    }
    abscissae[n_points - 1 - i] = x;
    weights[n_points - 1 - i] = 2.0 / ((1.0 - x * x) * derivative * derivative);
  }
}

}  // namespace undex
