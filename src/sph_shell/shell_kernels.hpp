// Pointwise and pairwise kernels of the SPH shell (docs/theory/sph_shell.md): the corrected
// reference gradients, the deformation gradient through the thickness, the co-rotational frame,
// one stress point's update and its first Piola–Kirchhoff stress, and the pair forces. Pure
// functions: no MPI, PETSc or I/O.
#pragma once
#include <Eigen/Dense>

#include "materials/solid_model.hpp"

namespace undex::sph_shell {

using Vector3 = Eigen::Vector3d;
using Matrix3 = Eigen::Matrix3d;

// Wendland C2 kernel in 2D on the reference distance r with smoothing length h (support 2h):
// W = 7/(4 pi h^2) (1 - q/2)^4 (2q + 1), q = r/h, and the factor F of its gradient,
// grad_I W(X_I - X_J) = F (X_I - X_J), F = -5 * 7/(4 pi h^4) (1 - q/2)^3.
double ShellKernel(double r, double h);
double ShellKernelGradientFactor(double r, double h);

// The corrected gradient vectors of particle I (total Lagrangian, reference configuration):
// with I's tangent frame (e1, e2), its n neighbours' reference offsets X_IJ = X_J - X_I, their
// areas A_J and the kernel gradient factors F_IJ, the tangent-plane vectors
//   g_IJ = A_J [e1 e2] L^-1 grad~W_IJ,   L = sum_J A_J grad~W_IJ (X~_IJ)^T,
// where ~ denotes components in (e1, e2) and grad~W_IJ = -F_IJ X~_IJ, so that
// grad f(X_I) = sum_J (f_J - f_I) g_IJ is exact for every field linear in the tangent plane
// (Randles & Libersky 1996; Bonet & Lok 1999). Returns false (g untouched) where L is singular
// (the neighbours do not span the plane: fewer than two directions).
bool CorrectedGradients(const Vector3& e1, const Vector3& e2, int n, const Vector3* offsets,
                        const double* areas, const double* gradient_factors, Vector3* g);

// Second-order gradient vectors of particle I: the gradient part of the weighted least-squares
// fit, through I, of a quadratic in the tangent coordinates (moving least squares with a
// quadratic basis; Liu, Jun & Zhang 1995, IJNMF 20; Belytschko et al. 1996, CMAME 139),
//   min sum_J w_J |f_J - f_I - B X~_IJ - 1/2 X~_IJ^T H X~_IJ|^2,
// written as B = sum_J (f_J - f_I) (x) q_IJ; exact for every field quadratic in the tangent
// plane, at a one-sided support (an edge, a corner) too, where the corrected gradient is exact
// for linear fields only. Returns false (q untouched) where the five coefficients are not
// determined by the neighbours (a single column of them along a direction: a slope and a
// curvature look alike).
bool QuadraticFitGradients(const Vector3& e1, const Vector3& e2, int n, const Vector3* offsets,
                           const double* weights, Vector3* q);

// The co-rotational frame of a particle: columns (e^1, e^2, n) with n the director and e^1, e^2
// the reference tangents e1, e2 carried by the in-plane polar rotation of the mid-surface
// gradient (a_a = F e_a projected on the plane normal to n; the 2D polar decomposition's angle).
Matrix3 CorotationalFrame(const Matrix3& midsurface_gradient, const Vector3& e1, const Vector3& e2,
                          const Vector3& director);

// The deformation gradient at height z of a particle: F(z) = Fx + z Fn + n (x) n0, with
// Fx = sum_J (x_J - x_I) (x) g_IJ, Fn = sum_J (n_J - n_I) (x) g_IJ, n the director, n0 the
// reference normal.
inline Matrix3 GradientAt(const Matrix3& position_gradient, const Matrix3& director_gradient,
                          const Vector3& director, const Vector3& reference_normal, double z) {
  return position_gradient + z * director_gradient + director * reference_normal.transpose();
}

// One stress point over a step: the strain increment in the co-rotational frame Q of the
// midpoint configuration, sym(Q^T dF F_mid^-1 Q) (engineering shear, the transverse shears times
// the shear correction), updates `state` by the material (materials::UpdateSolidPoint); returns
// the first Piola–Kirchhoff stress P = J sigma F^-T of the new configuration, sigma the new
// co-rotational stress (sigma_zz = 0) turned to the global frame by the new frame Q_new.
Matrix3 UpdateStressPoint(const materials::SolidMaterialParameters& material,
                          double shear_correction, const Matrix3& gradient_increment,
                          const Matrix3& midpoint_gradient, const Matrix3& midpoint_frame,
                          const Matrix3& new_gradient, const Matrix3& new_frame, double dt,
                          materials::SolidPointState* state,
                          materials::SolidPointUpdate* update = nullptr);

// The internal force and director force that pair (I, J) adds to I, from the stress resultants
// N = int P dz, M = int P z dz of both particles (the variation of the strain energy
// sum_K A_K int psi(F_K) dz):
//   f_I += A_I N_I g_IJ - A_J N_J g_JI,   h_I += A_I M_I g_IJ - A_J M_J g_JI.
// J gets the opposite of I's terms of the same pair: each pair's force is equal and opposite.
// (Matrix arguments by Eigen::Ref: the solver passes maps of its packed arrays without copies.)
using MatrixView = Eigen::Ref<const Matrix3>;
inline void AddPairForce(double area_i, const MatrixView& resultant_i, const MatrixView& moment_i,
                         const Vector3& g_ij, double area_j, const MatrixView& resultant_j,
                         const MatrixView& moment_j, const Vector3& g_ji, Vector3* force,
                         Vector3* director_force) {
  *force += area_i * (resultant_i * g_ij) - area_j * (resultant_j * g_ji);
  *director_force += area_i * (moment_i * g_ij) - area_j * (moment_j * g_ji);
}

// The zero-energy-mode control of a pair (after Ganzenmueller 2015, CMAME 286): the separation
// that the two particles' mean gradient predicts, (F_I + F_J)/2 X_IJ, against the actual one
// x_J - x_I; zero for every field quadratic in X where both gradients are exact for it (the
// particles' gradients of QuadraticFitGradients: at edges too). I gets -stiffness * (predicted -
// actual) (the director likewise with Fn and n_J - n_I), J the opposite.
inline Vector3 ModeControlDefect(const MatrixView& gradient_i, const MatrixView& gradient_j,
                                 const Vector3& reference_offset, const Vector3& actual_offset) {
  return 0.5 * (gradient_i + gradient_j) * reference_offset - actual_offset;
}

// Rotates a unit vector about the rotation vector `rotation` (Rodrigues' formula).
Vector3 Rotate(const Vector3& vector, const Vector3& rotation);

}  // namespace undex::sph_shell
