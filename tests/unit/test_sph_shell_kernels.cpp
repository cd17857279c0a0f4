// The SPH shell's gradient kernels alone: the corrected gradient is exact for linear fields at
// any support, the mode control's quadratic-fit gradient for quadratic fields at a one-sided
// support (an edge, a corner) too, so that the control's pair defect vanishes for smooth bending
// there.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "sph_shell/shell_kernels.hpp"

namespace undex::sph_shell {
namespace {

// The neighbours of a particle on a square lattice of spacing s within the Wendland support
// 2 h = 2.6 s, cut to the half-plane y >= 0 and, for a corner, x <= 0 (or whole); the fit's
// weights as the solver's, A_J W_IJ, and as the corrected gradient's, A_J |F_IJ|.
struct Support {
  std::vector<Vector3> offsets;
  std::vector<double> areas, factors, weights, corrected_weights;
};

enum class Cut { kNone, kEdge, kCorner };

Support LatticeSupport(Cut cut) {
  const double s = 0.1, h = 1.3 * s;
  Support support;
  for (int a = -3; a <= 3; ++a)
    for (int b = cut == Cut::kNone ? -3 : 0; b <= 3; ++b) {
      if ((a == 0 && b == 0) || (cut == Cut::kCorner && a > 0)) continue;
      const Vector3 offset(a * s, b * s, 0.0);
      const double r = offset.norm();
      if (r >= 2.0 * h) continue;
      support.offsets.push_back(offset);
      support.areas.push_back(s * s);
      support.factors.push_back(ShellKernelGradientFactor(r, h));
      support.weights.push_back(s * s * ShellKernel(r, h));
      support.corrected_weights.push_back(-s * s * support.factors.back());
    }
  return support;
}

// A quadratic field f(X) = c + b.X + X^T H X / 2 (a bent plate's deflection) and its gradient.
double Quadratic(const Vector3& x) {
  return 0.3 + 1.1 * x[0] - 0.7 * x[1] + 0.5 * (2.0 * x[0] * x[0] + 0.8 * x[0] * x[1]) +
         0.5 * (0.8 * x[0] * x[1] - 1.5 * x[1] * x[1]);
}
Vector3 QuadraticGradient(const Vector3& x) {
  return Vector3(1.1 + 2.0 * x[0] + 0.8 * x[1], -0.7 + 0.8 * x[0] - 1.5 * x[1], 0.0);
}

Vector3 GradientOf(const Support& support, const std::vector<Vector3>& vectors,
                   const Vector3& centre) {
  Vector3 gradient = Vector3::Zero();
  for (std::size_t j = 0; j < vectors.size(); ++j)
    gradient += (Quadratic(centre + support.offsets[j]) - Quadratic(centre)) * vectors[j];
  return gradient;
}

TEST(SphShellKernels, QuadraticFitGradientIsExactForQuadraticsAtEdgesAndCorners) {
  const Vector3 e1(1.0, 0.0, 0.0), e2(0.0, 1.0, 0.0), centre(0.2, -0.1, 0.0);
  for (Cut cut : {Cut::kEdge, Cut::kCorner}) {
    const Support support = LatticeSupport(cut);
    const int n = static_cast<int>(support.offsets.size());
    std::vector<Vector3> g(n), q(n);
    ASSERT_TRUE(CorrectedGradients(e1, e2, n, support.offsets.data(), support.areas.data(),
                                   support.factors.data(), g.data()));
    ASSERT_TRUE(
        QuadraticFitGradients(e1, e2, n, support.offsets.data(), support.weights.data(), q.data()));
    const Vector3 exact = QuadraticGradient(centre);
    // The corrected gradient errs by O(h |H|) at a one-sided support; the fit is exact.
    EXPECT_GT((GradientOf(support, g, centre) - exact).norm(), 1e-2);
    EXPECT_LT((GradientOf(support, q, centre) - exact).norm(), 1e-12);
    // Both are exact for linear fields: the sum of the vectors is zero against a constant and
    // reproduces the identity against X.
    Eigen::Matrix3d identity = Eigen::Matrix3d::Zero();
    for (int j = 0; j < n; ++j) identity += q[j] * support.offsets[j].transpose();
    EXPECT_LT((identity - e1 * e1.transpose() - e2 * e2.transpose()).norm(), 1e-12);
  }
}

// Hence the mode control's pair defect, (F_I + F_J)/2 X_IJ - (x_J - x_I), vanishes for a
// quadratic field at an edge pair when both gradients come from the fit.
TEST(SphShellKernels, ModeControlDefectVanishesForQuadraticsWithFitGradients) {
  const Vector3 e1(1.0, 0.0, 0.0), e2(0.0, 1.0, 0.0);
  const Support support = LatticeSupport(Cut::kEdge);
  const int n = static_cast<int>(support.offsets.size());
  std::vector<Vector3> q(n);
  ASSERT_TRUE(
      QuadraticFitGradients(e1, e2, n, support.offsets.data(), support.weights.data(), q.data()));
  // Two particles on the edge y = 0 one spacing apart; the deflection field as the position's
  // third component.
  const Vector3 x_i(0.0, 0.0, 0.0), x_j(0.1, 0.0, 0.0);
  auto position_gradient = [&](const Vector3& centre) {
    Matrix3 gradient = Matrix3::Zero();
    gradient.row(2) = GradientOf(support, q, centre).transpose();
    return gradient;
  };
  const Vector3 actual(0.0, 0.0, Quadratic(x_j) - Quadratic(x_i));
  const Vector3 defect =
      ModeControlDefect(position_gradient(x_i), position_gradient(x_j), x_j - x_i, actual);
  EXPECT_LT(defect.norm(), 1e-12);
}

// The corrected gradient is the weighted linear fit with the weights A_J |F_IJ|; where the
// support is symmetric (X -> -X) the quadratic fit's odd moments vanish, and with those weights
// its gradient is the corrected gradient (docs/theory/sph_shell.md, "Quadratic gradients").
TEST(SphShellKernels, QuadraticFitIsTheCorrectedGradientOnASymmetricSupport) {
  const Vector3 e1(1.0, 0.0, 0.0), e2(0.0, 1.0, 0.0);
  const Support support = LatticeSupport(Cut::kNone);
  const int n = static_cast<int>(support.offsets.size());
  std::vector<Vector3> g(n), q(n);
  ASSERT_TRUE(CorrectedGradients(e1, e2, n, support.offsets.data(), support.areas.data(),
                                 support.factors.data(), g.data()));
  ASSERT_TRUE(QuadraticFitGradients(e1, e2, n, support.offsets.data(),
                                    support.corrected_weights.data(), q.data()));
  double largest = 0.0, difference = 0.0;
  for (int j = 0; j < n; ++j) {
    largest = std::max(largest, g[j].norm());
    difference = std::max(difference, (q[j] - g[j]).norm());
  }
  EXPECT_LT(difference, 1e-12 * largest);
}

// A single column of neighbours (x = 0 and one side only) cannot tell a slope from a curvature
// along x: the fit refuses.
TEST(SphShellKernels, QuadraticFitRefusesASingleColumn) {
  const Vector3 e1(1.0, 0.0, 0.0), e2(0.0, 1.0, 0.0);
  std::vector<Vector3> offsets;
  std::vector<double> weights;
  for (int b = -2; b <= 2; ++b)
    for (int a = 0; a <= 1; ++a) {
      if (a == 0 && b == 0) continue;
      offsets.emplace_back(0.1 * a, 0.05 * b, 0.0);
      weights.push_back(1.0);
    }
  std::vector<Vector3> q(offsets.size(), Vector3::Constant(7.0));
  EXPECT_FALSE(QuadraticFitGradients(e1, e2, static_cast<int>(offsets.size()), offsets.data(),
                                     weights.data(), q.data()));
  EXPECT_EQ(q[0], Vector3::Constant(7.0));
}

}  // namespace
}  // namespace undex::sph_shell
