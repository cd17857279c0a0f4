// Gauss–Legendre quadrature on [-1, 1] (the shells' through-thickness integration).
#pragma once

namespace undex {

// The n_points abscissae (increasing) and weights of Gauss–Legendre quadrature on [-1, 1]; exact
// for polynomials of degree 2 n_points - 1.
void GaussLegendre(int n_points, double* abscissae, double* weights);

}  // namespace undex
