// The SPH shell's pure kernels; see shell_kernels.hpp.
#include "sph_shell/shell_kernels.hpp"

#include <algorithm>
#include <cmath>

namespace undex::sph_shell {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double ShellKernel(double r, double h) {
  const double q = r / h;
  const double t = q < 2.0 ? 1.0 - 0.5 * q : 0.0;
  return 7.0 / (4.0 * kPi * h * h) * t * t * t * t * (2.0 * q + 1.0);
}

double ShellKernelGradientFactor(double r, double h) {
  const double q = r / h;
  const double t = q < 2.0 ? 1.0 - 0.5 * q : 0.0;
  return -5.0 * 7.0 / (4.0 * kPi * h * h * h * h) * t * t * t;
}

bool CorrectedGradients(const Vector3& e1, const Vector3& e2, int n, const Vector3* offsets,
                        const double* areas, const double* gradient_factors, Vector3* g) {
  Eigen::Matrix2d moment = Eigen::Matrix2d::Zero();
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector2d offset(offsets[j].dot(e1), offsets[j].dot(e2));
    const Eigen::Vector2d gradient = -gradient_factors[j] * offset;
    moment += areas[j] * gradient * offset.transpose();
  }
  const double scale = moment.cwiseAbs().maxCoeff();
  if (!(scale > 0.0) || std::fabs(moment.determinant()) < 1e-8 * scale * scale) return false;
  const Eigen::Matrix2d inverse = moment.inverse();
  for (int j = 0; j < n; ++j) {
    const Eigen::Vector2d offset(offsets[j].dot(e1), offsets[j].dot(e2));
    const Eigen::Vector2d corrected = areas[j] * (inverse * (-gradient_factors[j] * offset));
    g[j] = corrected[0] * e1 + corrected[1] * e2;
  }
  return true;
}

bool QuadraticFitGradients(const Vector3& e1, const Vector3& e2, int n, const Vector3* offsets,
                           const double* weights, Vector3* q) {
  // Plain loops, not Eigen's 5 x 5 types: Eigen sums such unaligned fixed-size objects in an
  // order set by their addresses at run time, and a restart must reproduce every rounding.
  constexpr int kBasis = 5;
  // The basis (x, y, x^2/2, x y, y^2/2) in coordinates scaled by the farthest neighbour, so
  // that the moment matrix is of order one.
  double reach = 0.0;
  for (int j = 0; j < n; ++j) reach = std::max(reach, offsets[j].norm());
  if (!(reach > 0.0)) return false;
  auto basis = [&](const Vector3& offset, double* p) {
    const double x = offset.dot(e1) / reach, y = offset.dot(e2) / reach;
    p[0] = x;
    p[1] = y;
    p[2] = 0.5 * x * x;
    p[3] = x * y;
    p[4] = 0.5 * y * y;
  };
  double moment[kBasis][kBasis] = {};
  double p[kBasis];
  for (int j = 0; j < n; ++j) {
    basis(offsets[j], p);
    for (int a = 0; a < kBasis; ++a)
      for (int b = 0; b < kBasis; ++b) moment[a][b] += weights[j] * p[a] * p[b];
  }
  // Cholesky M = L L^T; determined where every pivot stays above 1e-8 of the largest diagonal
  // (a single column of neighbours makes x and x^2/2 proportional: a zero pivot up to
  // round-off).
  double largest = 0.0;
  for (int a = 0; a < kBasis; ++a) largest = std::max(largest, moment[a][a]);
  if (!(largest > 0.0)) return false;
  double lower[kBasis][kBasis] = {};
  for (int a = 0; a < kBasis; ++a) {
    for (int b = 0; b <= a; ++b) {
      double sum = moment[a][b];
      for (int c = 0; c < b; ++c) sum -= lower[a][c] * lower[b][c];
      if (a == b) {
        if (!(sum > 1e-8 * largest)) return false;
        lower[a][a] = std::sqrt(sum);
      } else {
        lower[a][b] = sum / lower[b][b];
      }
    }
  }
  // The gradient coefficients of the fit: c = M^-1 w_J p_J, its first two components.
  for (int j = 0; j < n; ++j) {
    basis(offsets[j], p);
    double c[kBasis];
    for (int a = 0; a < kBasis; ++a) {
      double sum = weights[j] * p[a];
      for (int b = 0; b < a; ++b) sum -= lower[a][b] * c[b];
      c[a] = sum / lower[a][a];
    }
    for (int a = kBasis - 1; a >= 0; --a) {
      double sum = c[a];
      for (int b = a + 1; b < kBasis; ++b) sum -= lower[b][a] * c[b];
      c[a] = sum / lower[a][a];
    }
    q[j] = (c[0] * e1 + c[1] * e2) / reach;
  }
  return true;
}

Matrix3 CorotationalFrame(const Matrix3& midsurface_gradient, const Vector3& e1, const Vector3& e2,
                          const Vector3& director) {
  Vector3 a1 = midsurface_gradient * e1;
  Vector3 a2 = midsurface_gradient * e2;
  a1 -= a1.dot(director) * director;
  a2 -= a2.dot(director) * director;
  const Vector3 g1 = a1.normalized();
  const Vector3 g2 = director.cross(g1);
  // In-plane gradient in the bases (e1, e2) -> (g1, g2): C = [[g1.a1, g1.a2], [g2.a1, g2.a2]];
  // its polar rotation angle.
  const double angle = std::atan2(g2.dot(a1) - g1.dot(a2), g1.dot(a1) + g2.dot(a2));
  const Vector3 t1 = std::cos(angle) * g1 + std::sin(angle) * g2;
  Matrix3 frame;
  frame.col(0) = t1;
  frame.col(1) = director.cross(t1);
  frame.col(2) = director;
  return frame;
}

Matrix3 UpdateStressPoint(const materials::SolidMaterialParameters& material,
                          double shear_correction, const Matrix3& gradient_increment,
                          const Matrix3& midpoint_gradient, const Matrix3& midpoint_frame,
                          const Matrix3& new_gradient, const Matrix3& new_frame, double dt,
                          materials::SolidPointState* state, materials::SolidPointUpdate* update) {
  const Matrix3 velocity_gradient = gradient_increment * midpoint_gradient.inverse();
  const Matrix3 local = midpoint_frame.transpose() * velocity_gradient * midpoint_frame;
  const Matrix3 rate = 0.5 * (local + local.transpose());
  const double increment[5] = {rate(0, 0), rate(1, 1), 2.0 * rate(0, 1),
                               shear_correction * 2.0 * rate(0, 2),
                               shear_correction * 2.0 * rate(1, 2)};
  materials::UpdateSolidPoint(material, increment, dt, state, update);
  const double* s = state->stress;
  Matrix3 stress;
  stress << s[0], s[2], s[3], s[2], s[1], s[4], s[3], s[4], 0.0;
  const Matrix3 cauchy = new_frame * stress * new_frame.transpose();
  return new_gradient.determinant() * cauchy * new_gradient.inverse().transpose();
}

Vector3 Rotate(const Vector3& vector, const Vector3& rotation) {
  const double angle = rotation.norm();
  if (angle == 0.0) return vector;
  const Vector3 axis = rotation / angle;
  return vector * std::cos(angle) + axis.cross(vector) * std::sin(angle) +
         axis * axis.dot(vector) * (1.0 - std::cos(angle));
}

}  // namespace undex::sph_shell
