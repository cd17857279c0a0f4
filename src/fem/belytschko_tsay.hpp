// The Belytschko–Tsay 4-node shell element (Belytschko, Lin & Tsay 1984, CMAME 42): co-rotational
// frame, one-point in-plane quadrature, through-thickness Gauss points, hourglass control.
#pragma once
#include "core/gauss_legendre.hpp"
#include "materials/solid_model.hpp"

namespace undex::fem {

// Number of generalised hourglass modes: in-plane x, y, transverse z, rotations about x and y.
constexpr int kHourglassModes = 5;

enum class HourglassForm { kViscous, kStiffness };

// (Gauss–Legendre points through the thickness: GaussLegendre, core/gauss_legendre.hpp.)
using undex::GaussLegendre;

struct ShellElementParameters {
  double thickness = 0.0;                       // t [m]
  int n_thickness_points = 5;                   // Gauss points through the thickness
  const double* thickness_abscissae = nullptr;  // on [-1, 1], n_thickness_points of them
  const double* thickness_weights = nullptr;
  double shear_correction = 5.0 / 6.0;  // kappa of the transverse shear
  HourglassForm hourglass_form = HourglassForm::kStiffness;
  double hourglass_coefficient = 0.1;  // epsilon_hg (dimensionless)
  double triangle_shear_alpha = 0.1;   // alpha of the triangle's shear stabilisation
  // alpha_d of the drilling spring alpha_d G t A (DrillingForces).
  double drilling_stiffness = 1e-2;
  const materials::SolidMaterialParameters* material = nullptr;
};

// Per-element history besides the integration points: the hourglass generalised forces of the
// stiffness form (in the co-rotational frame), and the last nodal forces (global frame) of the
// stresses and of the hourglass control, for the work of the next increment.
struct ShellElementState {
  double hourglass_force[kHourglassModes] = {};
  double drilling_moment[4] = {};  // per corner, about the co-rotational e3 (DrillingForces)
  double stress_nodal_force[4][6] = {};
  double hourglass_nodal_force[4][6] = {};
};

// What one force evaluation returns.
struct ShellElementResult {
  double nodal_force[4][6];            // internal force (3) and moment (3) per node, global frame
  double internal_work = 0.0;          // stress power * dt over the element [J] (midpoint rule)
  double hourglass_work = 0.0;         // work of the hourglass forces over the increment [J]
  double area = 0.0;                   // current mid-surface area [m^2]
  double characteristic_length = 0.0;  // area / longest side [m], for the stable time step
  double normal[3] = {};               // co-rotational e3
  int failed_points = 0;               // integration points with damage >= 1
};

// Section resultants of a shell (per unit length, element frame) from its through-thickness
// integration points: N (membrane forces), M (moments), Q (transverse shear forces).
struct SectionResultants {
  double force[3] = {0.0, 0.0, 0.0};   // N_xx, N_yy, N_xy
  double moment[3] = {0.0, 0.0, 0.0};  // M_xx, M_yy, M_xy
  double shear[2] = {0.0, 0.0};        // Q_xz, Q_yz
  int failed_points = 0;               // points whose damage reached 1
};

// Updates every through-thickness point with the strain increment membrane + z curvature and the
// (already scaled) transverse shear, and integrates the stresses over the thickness (the
// parameters' abscissae and weights). Shared by the quad and the triangle. Pure.
SectionResultants IntegrateThroughThickness(const ShellElementParameters& parameters,
                                            const materials::SolidMaterialParameters& material,
                                            const double membrane[3], const double curvature[3],
                                            const double shear[2], double dt,
                                            const materials::SolidPointState* points,
                                            materials::SolidPointState* points_new);

// The drilling spring shared by the quad and the triangle (docs/theory/shell.md, "Drilling
// rotations"): the rotation of each corner about e3 is tied to the element's in-plane rotation at
// its centre, omega = (1/2) sum_J (B1_J du_y,J - B2_J du_x,J), by the energy
//   W = (1/2) sum_I k_I (th_z,I - omega)^2,  k_I = alpha_d G t A / n_corners
// (a penalty of the Hughes & Brezzi 1989 kind, CMAME 72, with a small alpha_d). Rigid rotations
// leave it unstrained. Incremental like the stiffness hourglass form: the moments m_I of `previous`
// grow by k_I (dth_z,I - d omega) (times `alive`, 0 for a failed element) into `moments` (may
// alias `previous`), d omega from the strained configuration's gradients strain_b1, strain_b2;
// adds m_I to local_force[I][5] and their reaction on the translations through the current
// gradients, f_x,J = B2_J M / 2, f_y,J = -B1_J M / 2 with M = sum_I m_I. Pure.
void DrillingForces(int n_corners, const double* strain_b1, const double* strain_b2,
                    const double* b1, const double* b2, const double (*du)[3],
                    const double (*dtheta)[3], double stiffness, double alive,
                    const double* previous, double* moments, double (*local_force)[6]);

// Internal nodal forces of one element. Inputs: the current nodal coordinates x[4][3]; the
// displacement and rotation increments du[4][6] over the last step dt (global frame, translations
// then rotations); the committed history `points` (n_thickness_points of them) and `element`;
// outputs the updated histories in `points_new` / `element_new` (may alias the inputs) and the
// forces. The strain increments are those of Belytschko–Tsay: at height z in the local frame,
//   d eps_xx = B1.(du_x + z dth_y), d eps_yy = B2.(du_y - z dth_x),
//   d gamma_xy = B2.(du_x + z dth_y) + B1.(du_y - z dth_x),
//   d gamma_xz = B1.du_z + mean(dth_y), d gamma_yz = B2.du_z - mean(dth_x).
// Hourglass (Flanagan & Belytschko 1981, IJNME 17): gamma_I = (h_I - (h.x) B1_I - (h.y) B2_I)/4,
// h = (1, -1, 1, -1); generalised rates q_a = sum_I gamma_I u_aI and forces gamma_I Q_a.
// `hourglass_mass[0..1]` are the element's nodal mass and nodal rotational inertia (viscous form).
// Drilling spring: DrillingForces. `strain_coordinates` (optional): the configuration whose frame
// and gradients measure the strain, hourglass and drilling increments (the forces always use
// `coordinates`); the static and implicit analyses pass the midpoint of the increment, which
// makes a finite rigid rotation strain-free (Hughes & Winget 1980, IJNME 15), the explicit scheme
// the current configuration (its increments are one small step). Pure function.
void ShellElementForces(const ShellElementParameters& parameters, const double coordinates[4][3],
                        const double increments[4][6], double dt, const double hourglass_mass[2],
                        const materials::SolidPointState* points, const ShellElementState& element,
                        materials::SolidPointState* points_new, ShellElementState* element_new,
                        ShellElementResult* result,
                        const double (*strain_coordinates)[3] = nullptr);

// Geometry only: area, characteristic length and normal of a quad (e3 = r31 x r42 / |.|).
void ShellElementGeometry(const double coordinates[4][3], double* area,
                          double* characteristic_length, double normal[3]);

// Warpage of a quad: the distance of its corners from their mean plane (normal e3 = r31 x r42,
// every corner is that far off it, alternately above and below), h = |(x1 - x2 + x3 - x4).e3| / 4,
// over sqrt(area). 0 for a flat quad. The element is flat (no warping correction): a warped quad
// is too stiff (docs/theory/shell.md).
double ShellElementWarpage(const double coordinates[4][3]);

// Whether the quad is convex with a consistent orientation: the normals of the four corner
// triangles all point along e3 (false for inverted, bow-tie or degenerate quads).
bool ShellElementIsValid(const double coordinates[4][3]);

}  // namespace undex::fem
