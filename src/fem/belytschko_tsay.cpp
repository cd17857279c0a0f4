// The Belytschko–Tsay shell element kernel; see belytschko_tsay.hpp and docs/theory/shell.md.
#include "fem/belytschko_tsay.hpp"

#include <algorithm>
#include <cmath>

#include "fem/vector3.hpp"

namespace undex::fem {

namespace {

// The co-rotational frame of Belytschko–Tsay: e3 normal to both diagonals, e1 along side 1-2
// projected onto the tangent plane, e2 = e3 x e1.
void LocalFrame(const double coordinates[4][3], double frame[3][3]) {
  double diagonal31[3], diagonal42[3], side21[3];
  for (int d = 0; d < 3; ++d) {
    diagonal31[d] = coordinates[2][d] - coordinates[0][d];
    diagonal42[d] = coordinates[3][d] - coordinates[1][d];
    side21[d] = coordinates[1][d] - coordinates[0][d];
  }
  Cross(diagonal31, diagonal42, frame[2]);
  Normalize(frame[2]);
  const double along_normal = Dot(side21, frame[2]);
  for (int d = 0; d < 3; ++d) frame[0][d] = side21[d] - along_normal * frame[2][d];
  Normalize(frame[0]);
  Cross(frame[2], frame[0], frame[1]);
}

}  // namespace

void ShellElementGeometry(const double coordinates[4][3], double* area,
                          double* characteristic_length, double normal[3]) {
  double diagonal31[3], diagonal42[3];
  for (int d = 0; d < 3; ++d) {
    diagonal31[d] = coordinates[2][d] - coordinates[0][d];
    diagonal42[d] = coordinates[3][d] - coordinates[1][d];
  }
  Cross(diagonal31, diagonal42, normal);
  *area = 0.5 * std::sqrt(Dot(normal, normal));
  Normalize(normal);
  double longest_side = 0.0;
  for (int i = 0; i < 4; ++i) {
    const int j = (i + 1) % 4;
    double side[3];
    for (int d = 0; d < 3; ++d) side[d] = coordinates[j][d] - coordinates[i][d];
    longest_side = std::max(longest_side, std::sqrt(Dot(side, side)));
  }
  *characteristic_length = longest_side > 0.0 ? *area / longest_side : 0.0;
}

double ShellElementWarpage(const double coordinates[4][3]) {
  double area, length, normal[3];
  ShellElementGeometry(coordinates, &area, &length, normal);
  if (!(area > 0.0)) return 0.0;
  double alternating[3];
  for (int d = 0; d < 3; ++d)
    alternating[d] = coordinates[0][d] - coordinates[1][d] + coordinates[2][d] - coordinates[3][d];
  return 0.25 * std::fabs(Dot(alternating, normal)) / std::sqrt(area);
}

bool ShellElementIsValid(const double coordinates[4][3]) {
  double area, length, normal[3];
  ShellElementGeometry(coordinates, &area, &length, normal);
  if (!(area > 0.0) || !(length > 0.0)) return false;
  for (int i = 0; i < 4; ++i) {
    const double* previous = coordinates[(i + 3) % 4];
    const double* corner = coordinates[i];
    const double* next = coordinates[(i + 1) % 4];
    double to_next[3], to_previous[3], corner_normal[3];
    for (int d = 0; d < 3; ++d) {
      to_next[d] = next[d] - corner[d];
      to_previous[d] = previous[d] - corner[d];
    }
    Cross(to_next, to_previous, corner_normal);
    if (Dot(corner_normal, normal) <= 1e-12 * area) return false;
  }
  return true;
}

void DrillingForces(int n_corners, const double* strain_b1, const double* strain_b2,
                    const double* b1, const double* b2, const double (*du)[3],
                    const double (*dtheta)[3], double stiffness, double alive,
                    const double* previous, double* moments, double (*local_force)[6]) {
  double omega = 0.0;
  for (int j = 0; j < n_corners; ++j)
    omega += 0.5 * (strain_b1[j] * du[j][1] - strain_b2[j] * du[j][0]);
  const double corner_stiffness = stiffness / n_corners;
  double total = 0.0;
  for (int i = 0; i < n_corners; ++i) {
    moments[i] = alive * (previous[i] + corner_stiffness * (dtheta[i][2] - omega));
    total += moments[i];
  }
  for (int i = 0; i < n_corners; ++i) {
    local_force[i][5] += moments[i];
    local_force[i][0] += 0.5 * b2[i] * total;
    local_force[i][1] -= 0.5 * b1[i] * total;
  }
}

SectionResultants IntegrateThroughThickness(const ShellElementParameters& parameters,
                                            const materials::SolidMaterialParameters& material,
                                            const double membrane[3], const double curvature[3],
                                            const double shear[2], double dt,
                                            const materials::SolidPointState* points,
                                            materials::SolidPointState* points_new) {
  SectionResultants section;
  const double thickness = parameters.thickness;
  for (int k = 0; k < parameters.n_thickness_points; ++k) {
    const double z = 0.5 * thickness * parameters.thickness_abscissae[k];
    const double weight = 0.5 * thickness * parameters.thickness_weights[k];
    double strain_increment[5] = {membrane[0] + z * curvature[0], membrane[1] + z * curvature[1],
                                  membrane[2] + z * curvature[2], shear[0], shear[1]};
    if (&points_new[k] != &points[k]) points_new[k] = points[k];
    materials::UpdateSolidPoint(material, strain_increment, dt, &points_new[k]);
    const double* stress = points_new[k].stress;
    for (int c = 0; c < 3; ++c) {
      section.force[c] += weight * stress[c];
      section.moment[c] += weight * z * stress[c];
    }
    section.shear[0] += weight * stress[3];
    section.shear[1] += weight * stress[4];
    if (points_new[k].damage >= 1.0) ++section.failed_points;
  }
  return section;
}

namespace {

// The quad in its co-rotational frame: local corner coordinates about the centroid, the
// increments in that frame, the area and the one-point gradients B1 = dN/dx, B2 = dN/dy.
struct QuadLocalKinematics {
  double frame[3][3];
  double local_x[4], local_y[4], du[4][3], dtheta[4][3];
  double area, b1[4], b2[4];
};

void QuadKinematics(const double coordinates[4][3], const double increments[4][6],
                    QuadLocalKinematics* k) {
  LocalFrame(coordinates, k->frame);
  double centroid[3] = {0.0, 0.0, 0.0};
  for (int i = 0; i < 4; ++i)
    for (int d = 0; d < 3; ++d) centroid[d] += 0.25 * coordinates[i][d];
  for (int i = 0; i < 4; ++i) {
    double relative[3];
    for (int d = 0; d < 3; ++d) relative[d] = coordinates[i][d] - centroid[d];
    k->local_x[i] = Dot(k->frame[0], relative);
    k->local_y[i] = Dot(k->frame[1], relative);
    for (int a = 0; a < 3; ++a) {
      k->du[i][a] = Dot(k->frame[a], increments[i]);
      k->dtheta[i][a] = Dot(k->frame[a], increments[i] + 3);
    }
  }
  const double* x = k->local_x;
  const double* y = k->local_y;
  k->area = 0.5 * ((x[2] - x[0]) * (y[3] - y[1]) - (x[3] - x[1]) * (y[2] - y[0]));
  const double inverse_2area = 0.5 / k->area;
  const double b1[4] = {(y[1] - y[3]), (y[2] - y[0]), (y[3] - y[1]), (y[0] - y[2])};
  const double b2[4] = {(x[3] - x[1]), (x[0] - x[2]), (x[1] - x[3]), (x[2] - x[0])};
  for (int i = 0; i < 4; ++i) {
    k->b1[i] = b1[i] * inverse_2area;
    k->b2[i] = b2[i] * inverse_2area;
  }
}

// gamma_I = (h_I - (h.x) B1_I - (h.y) B2_I) / 4 of Flanagan & Belytschko, and B.B.
void HourglassVector(const QuadLocalKinematics& k, double gamma[4], double* b_dot_b) {
  const double hourglass_sign[4] = {1.0, -1.0, 1.0, -1.0};
  double h_dot_x = 0.0, h_dot_y = 0.0;
  *b_dot_b = 0.0;
  for (int i = 0; i < 4; ++i) {
    h_dot_x += hourglass_sign[i] * k.local_x[i];
    h_dot_y += hourglass_sign[i] * k.local_y[i];
    *b_dot_b += k.b1[i] * k.b1[i] + k.b2[i] * k.b2[i];
  }
  for (int i = 0; i < 4; ++i)
    gamma[i] = 0.25 * (hourglass_sign[i] - h_dot_x * k.b1[i] - h_dot_y * k.b2[i]);
}

}  // namespace

void ShellElementForces(const ShellElementParameters& parameters, const double coordinates[4][3],
                        const double increments[4][6], double dt, const double hourglass_mass[2],
                        const materials::SolidPointState* points, const ShellElementState& element,
                        materials::SolidPointState* points_new, ShellElementState* element_new,
                        ShellElementResult* result, const double (*strain_coordinates)[3]) {
  const materials::SolidMaterialParameters& material = *parameters.material;
  // Forces in the current configuration; strain increments in `strain_coordinates` when given.
  QuadLocalKinematics current, midpoint;
  QuadKinematics(coordinates, increments, &current);
  if (strain_coordinates) QuadKinematics(strain_coordinates, increments, &midpoint);
  const QuadLocalKinematics& strained = strain_coordinates ? midpoint : current;
  const double(&frame)[3][3] = current.frame;
  const double area = current.area;
  const double* b1 = current.b1;
  const double* b2 = current.b2;
  const double(*du)[3] = strained.du;
  const double(*dtheta)[3] = strained.dtheta;
  const double* strain_b1 = strained.b1;
  const double* strain_b2 = strained.b2;

  // Mid-surface (membrane) and curvature increments, transverse shear increments.
  double membrane[3] = {0.0, 0.0, 0.0}, curvature[3] = {0.0, 0.0, 0.0};
  double shear[2] = {0.0, 0.0};
  for (int i = 0; i < 4; ++i) {
    const double b1_i = strain_b1[i], b2_i = strain_b2[i];
    membrane[0] += b1_i * du[i][0];
    membrane[1] += b2_i * du[i][1];
    membrane[2] += b2_i * du[i][0] + b1_i * du[i][1];
    curvature[0] += b1_i * dtheta[i][1];
    curvature[1] -= b2_i * dtheta[i][0];
    curvature[2] += b2_i * dtheta[i][1] - b1_i * dtheta[i][0];
    shear[0] += b1_i * du[i][2] + 0.25 * dtheta[i][1];
    shear[1] += b2_i * du[i][2] - 0.25 * dtheta[i][0];
  }

  // Through-thickness integration: resultants N (membrane), M (moments), Q (transverse shear).
  const double thickness = parameters.thickness;
  const double kappa = parameters.shear_correction;
  const double scaled_shear[2] = {kappa * shear[0], kappa * shear[1]};
  const SectionResultants section = IntegrateThroughThickness(
      parameters, material, membrane, curvature, scaled_shear, dt, points, points_new);
  const double* force_resultant = section.force;
  const double* moment_resultant = section.moment;
  const double* shear_resultant = section.shear;
  const int failed_points = section.failed_points;

  // Nodal forces (local frame) from the virtual power of the resultants.
  double local_force[4][6];
  for (int i = 0; i < 4; ++i) {
    local_force[i][0] = area * (b1[i] * force_resultant[0] + b2[i] * force_resultant[2]);
    local_force[i][1] = area * (b2[i] * force_resultant[1] + b1[i] * force_resultant[2]);
    local_force[i][2] = area * (b1[i] * shear_resultant[0] + b2[i] * shear_resultant[1]);
    local_force[i][3] = area * (-b2[i] * moment_resultant[1] - b1[i] * moment_resultant[2] -
                                0.25 * shear_resultant[1]);
    local_force[i][4] = area * (b1[i] * moment_resultant[0] + b2[i] * moment_resultant[2] +
                                0.25 * shear_resultant[0]);
    local_force[i][5] = 0.0;
  }

  // A failed element (every point failed) carries no hourglass or drilling force either.
  const double alive = failed_points == parameters.n_thickness_points ? 0.0 : 1.0;
  const double shear_modulus = 0.5 * material.youngs_modulus / (1.0 + material.poisson_ratio);
  DrillingForces(4, strain_b1, strain_b2, b1, b2, du, dtheta,
                 parameters.drilling_stiffness * shear_modulus * thickness * area, alive,
                 element.drilling_moment, element_new->drilling_moment, local_force);

  // Hourglass control. Stiffness scales of the five modes: membrane E t/(1-nu^2) A (B.B),
  // transverse D A (B.B)^2, rotations D A (B.B), with D = E t^3 / (12 (1 - nu^2)).
  // Modes measured with the strained configuration's gamma, forces with the current one's.
  double gamma[4], strain_gamma[4], b_dot_b, strain_b_dot_b;
  HourglassVector(current, gamma, &b_dot_b);
  HourglassVector(strained, strain_gamma, &strain_b_dot_b);
  const double plate_modulus =
      material.youngs_modulus / (1.0 - material.poisson_ratio * material.poisson_ratio);
  const double bending_stiffness = plate_modulus * thickness * thickness * thickness / 12.0;
  const double mode_stiffness[kHourglassModes] = {
      plate_modulus * thickness * area * b_dot_b, plate_modulus * thickness * area * b_dot_b,
      bending_stiffness * area * b_dot_b * b_dot_b, bending_stiffness * area * b_dot_b,
      bending_stiffness * area * b_dot_b};
  double hourglass_increment[kHourglassModes] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < 4; ++i) {
    hourglass_increment[0] += strain_gamma[i] * du[i][0];
    hourglass_increment[1] += strain_gamma[i] * du[i][1];
    hourglass_increment[2] += strain_gamma[i] * du[i][2];
    hourglass_increment[3] += strain_gamma[i] * dtheta[i][0];
    hourglass_increment[4] += strain_gamma[i] * dtheta[i][1];
  }
  double hourglass_force[kHourglassModes];
  for (int a = 0; a < kHourglassModes; ++a) {
    const double coefficient = parameters.hourglass_coefficient * mode_stiffness[a];
    if (parameters.hourglass_form == HourglassForm::kStiffness) {
      hourglass_force[a] =
          alive * (element.hourglass_force[a] + coefficient * hourglass_increment[a]);
    } else {
      // Viscous: a fraction epsilon_hg of critical damping of the mode, c = 4 eps sqrt(K m).
      const double mass = a < 3 ? hourglass_mass[0] : hourglass_mass[1];
      const double damping =
          4.0 * parameters.hourglass_coefficient * std::sqrt(mode_stiffness[a] * mass);
      hourglass_force[a] = dt > 0.0 ? alive * damping * hourglass_increment[a] / dt : 0.0;
    }
    element_new->hourglass_force[a] = hourglass_force[a];
  }
  double local_hourglass[4][6];
  for (int i = 0; i < 4; ++i) {
    for (int a = 0; a < kHourglassModes; ++a) local_hourglass[i][a] = gamma[i] * hourglass_force[a];
    local_hourglass[i][5] = 0.0;
  }

  // Back to the global frame; work of each part over the increment (trapezoidal in the forces).
  double internal_work = 0.0, hourglass_work = 0.0;
  for (int i = 0; i < 4; ++i) {
    for (int d = 0; d < 3; ++d) {
      double stress_force[2], hourglass_part[2];
      for (int half = 0; half < 2; ++half) {
        const int o = 3 * half;
        stress_force[half] = local_force[i][o] * frame[0][d] + local_force[i][o + 1] * frame[1][d] +
                             local_force[i][o + 2] * frame[2][d];
        hourglass_part[half] = local_hourglass[i][o] * frame[0][d] +
                               local_hourglass[i][o + 1] * frame[1][d] +
                               local_hourglass[i][o + 2] * frame[2][d];
      }
      for (int half = 0; half < 2; ++half) {
        const int c = d + 3 * half;
        internal_work +=
            0.5 * (element.stress_nodal_force[i][c] + stress_force[half]) * increments[i][c];
        hourglass_work +=
            0.5 * (element.hourglass_nodal_force[i][c] + hourglass_part[half]) * increments[i][c];
        result->nodal_force[i][c] = stress_force[half] + hourglass_part[half];
        element_new->stress_nodal_force[i][c] = stress_force[half];
        element_new->hourglass_nodal_force[i][c] = hourglass_part[half];
      }
    }
  }
  result->internal_work = internal_work;
  result->hourglass_work = hourglass_work;
  result->area = area;
  double geometric_area, characteristic_length, normal[3];
  ShellElementGeometry(coordinates, &geometric_area, &characteristic_length, normal);
  result->characteristic_length = characteristic_length;
  for (int d = 0; d < 3; ++d) result->normal[d] = frame[2][d];
  result->failed_points = failed_points;
}

}  // namespace undex::fem
