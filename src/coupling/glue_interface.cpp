// The glue interface; see glue_interface.hpp and docs/theory/coupling.md.
#include "coupling/glue_interface.hpp"

#include <algorithm>
#include <cmath>

#include "core/all_gather.hpp"
#include "core/stages.hpp"
#include "io/hdf5_io.hpp"
#include "sph/kernels.hpp"

namespace undex::coupling {
namespace {

using Vector = std::array<double, 3>;

Vector Cross(const Vector& a, const Vector& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

double Norm(const Vector& a) {
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

// R(theta) v for the rotation vector theta (Rodrigues' formula; its series near theta = 0).
Vector Rotate(const Vector& theta, const Vector& v) {
  const double angle = Norm(theta);
  const Vector cross = Cross(theta, v);
  const double dot = theta[0] * v[0] + theta[1] * v[1] + theta[2] * v[2];
  double sine_over = 1.0, cosine_term = 0.5;  // sin(a)/a, (1 - cos a)/a^2
  if (angle > 1e-4) {
    sine_over = std::sin(angle) / angle;
    cosine_term = (1.0 - std::cos(angle)) / (angle * angle);
  } else {
    sine_over = 1.0 - angle * angle / 6.0;
    cosine_term = 0.5 - angle * angle / 24.0;
  }
  const double cosine = 1.0 - cosine_term * angle * angle;
  Vector result;
  for (int d = 0; d < 3; ++d)
    result[d] = cosine * v[d] + sine_over * cross[d] + cosine_term * dot * theta[d];
  return result;
}

// The interface points of one cell: parametric positions and shape-function weights of the
// 4 corners, with the patch area each point stands for. A quad is cut into n_u x n_v patches of
// about spacing^2 (bilinear weights at their centres); a triangle into n^2 sub-triangles
// (barycentric weights at their centroids; the third corner's share split over corners 3 and 4,
// the element's a, b, c, c layout).
struct SurfacePoint {
  std::array<double, 4> weights;
  double area;
};

std::vector<SurfacePoint> CellSurfacePoints(const double corners[4][3], bool triangle,
                                            double spacing) {
  std::vector<SurfacePoint> points;
  auto distance = [&](int a, int b) {
    return Norm({corners[a][0] - corners[b][0], corners[a][1] - corners[b][1],
                 corners[a][2] - corners[b][2]});
  };
  auto edge = [&](int a, int b) {
    return Vector{corners[b][0] - corners[a][0], corners[b][1] - corners[a][1],
                  corners[b][2] - corners[a][2]};
  };
  if (!triangle) {
    const double length_u = 0.5 * (distance(0, 1) + distance(3, 2));
    const double length_v = 0.5 * (distance(0, 3) + distance(1, 2));
    // (at most `spacing` apart, so that no fluid particle passes between them)
    const int n_u = std::max(1, static_cast<int>(std::ceil(length_u / spacing - 1e-9)));
    const int n_v = std::max(1, static_cast<int>(std::ceil(length_v / spacing - 1e-9)));
    const double area = 0.5 * Norm(Cross(edge(0, 2), edge(1, 3)));
    for (int j = 0; j < n_v; ++j) {
      for (int i = 0; i < n_u; ++i) {
        const double xi = (i + 0.5) / n_u, eta = (j + 0.5) / n_v;
        points.push_back(
            {{(1 - xi) * (1 - eta), xi * (1 - eta), xi * eta, (1 - xi) * eta}, area / (n_u * n_v)});
      }
    }
    return points;
  }
  const double area = 0.5 * Norm(Cross(edge(0, 1), edge(0, 2)));
  const int n = std::max(1, static_cast<int>(std::ceil(std::sqrt(2.0 * area) / spacing - 1e-9)));
  auto add = [&](double l1, double l2) {
    const double l0 = 1.0 - l1 - l2;
    points.push_back({{l0, l1, 0.5 * l2, 0.5 * l2}, area / (n * n)});
  };
  for (int i = 0; i < n; ++i) {
    for (int j = 0; i + j < n; ++j) {
      add((i + 1.0 / 3.0) / n, (j + 1.0 / 3.0) / n);                     // upward sub-triangle
      if (i + j < n - 1) add((i + 2.0 / 3.0) / n, (j + 2.0 / 3.0) / n);  // downward
    }
  }
  return points;
}

constexpr int kForceValues = 6;        // force, moment
constexpr int kKinematicsValues = 18;  // displacement, rotation; velocity, spin; accelerations

}  // namespace

GlueInterface::~GlueInterface() {
  if (force_forest_) PetscSFDestroy(&force_forest_);
  if (kinematics_forest_) PetscSFDestroy(&kinematics_forest_);
}

PetscErrorCode GlueInterface::Create(MPI_Comm comm, const CoupledShell& shell,
                                     const GlueSettings& settings, std::int64_t first_id,
                                     sph::Particles* particles) {
  std::vector<PetscInt> vertices;
  std::vector<double> reference, thickness;
  PetscFunctionBeginUser;
  comm_ = comm;
  first_id_ = first_id;
  lagged_ = settings.lagged_wall_acceleration;
  PetscCheck(settings.spacing > 0.0 && settings.n_layers >= 1 && !settings.wetted_sides.empty(),
             comm, PETSC_ERR_ARG_WRONG, "GlueInterface::Create: spacing, layers or sides unset");
  PetscCall(shell.CellCorners(&vertices, &reference, &thickness));
  const std::size_t n_cells = thickness.size();
  PetscCheck(settings.wetted_cells.empty() || settings.wetted_cells.size() == n_cells,
             PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
             "GlueInterface::Create: %zu wetted-cell flags for %zu cells",
             settings.wetted_cells.size(), n_cells);
  PetscInt local_cells = static_cast<PetscInt>(n_cells), cells_before = 0;
  PetscCallMPI(MPI_Exscan(&local_cells, &cells_before, 1, MPIU_INT, MPI_SUM, comm));
  int rank_here = 0;
  PetscCallMPI(MPI_Comm_rank(comm, &rank_here));
  first_cell_ = rank_here == 0 ? 0 : cells_before;
  eroded_seen_.assign(n_cells, 0);
  std::vector<double> packed;  // 18 values per local interface particle
  const double dx = settings.spacing;
  std::size_t n_local = 0;
  for (std::size_t cell = 0; cell < n_cells; ++cell) {
    // (a dry cell keeps its number: the table's cells are global indices of all cells)
    if (!settings.wetted_cells.empty() && !settings.wetted_cells[cell]) continue;
    double corners[4][3];
    for (int i = 0; i < 4; ++i)
      for (int d = 0; d < 3; ++d) corners[i][d] = reference[12 * cell + 3 * i + d];
    const bool triangle = vertices[4 * cell + 3] == vertices[4 * cell + 2];
    const Vector a = {corners[2][0] - corners[0][0], corners[2][1] - corners[0][1],
                      corners[2][2] - corners[0][2]};
    const Vector b = triangle ? Vector{corners[1][0] - corners[0][0], corners[1][1] - corners[0][1],
                                       corners[1][2] - corners[0][2]}
                              : Vector{corners[3][0] - corners[1][0], corners[3][1] - corners[1][1],
                                       corners[3][2] - corners[1][2]};
    // e3 of the element: counter-clockwise corners about it (a triangle: (b - a) x (c - a)).
    Vector e3 = triangle ? Cross(b, a) : Cross(a, b);
    const double length = Norm(e3);
    for (int d = 0; d < 3; ++d) e3[d] /= length;
    for (const SurfacePoint& point : CellSurfacePoints(corners, triangle, dx)) {
      Vector mid = {0.0, 0.0, 0.0};
      for (int i = 0; i < 4; ++i)
        for (int d = 0; d < 3; ++d) mid[d] += point.weights[i] * corners[i][d];
      for (const int side : settings.wetted_sides) {
        for (int layer = 0; layer < settings.n_layers; ++layer) {
          // Layer k lies (k + 1/2) dx behind the wetted face at s t/2 from the mid-surface.
          const double depth = (layer + 0.5) * dx;
          const double along = side * (0.5 * thickness[cell] - depth);
          const std::size_t k = particles->Append();
          particles->x[k] = mid[0] + along * e3[0];
          particles->y[k] = mid[1] + along * e3[1];
          particles->z[k] = mid[2] + along * e3[2];
          const double volume = point.area * dx;
          particles->mass[k] = settings.rest_density * volume;
          particles->density[k] = settings.rest_density;
          particles->energy[k] = settings.rest_energy;
          particles->smoothing_length[k] = settings.smoothing_length_factor * dx;
          particles->material[k] = settings.material;
          particles->kind[k] = static_cast<std::int32_t>(sph::ParticleKind::kInterface);
          particles->normal_x[k] = side * e3[0];
          particles->normal_y[k] = side * e3[1];
          particles->normal_z[k] = side * e3[2];
          particles->wall_distance[k] = depth - 0.5 * thickness[cell];
          ++n_local;
          for (int i = 0; i < 4; ++i) packed.push_back(static_cast<double>(vertices[4 * cell + i]));
          for (int i = 0; i < 4; ++i) packed.push_back(point.weights[i]);
          for (int d = 0; d < 3; ++d) packed.push_back(along * e3[d]);
          for (int d = 0; d < 3; ++d) packed.push_back(side * e3[d]);
          for (int d = 0; d < 3; ++d) packed.push_back(mid[d]);
          packed.push_back(static_cast<double>(first_cell_ + static_cast<PetscInt>(cell)));
        }
      }
    }
  }
  particles->n_owned = particles->size();
  // Ids in rank order, and the table on every rank (the same order).
  long long count = static_cast<long long>(n_local), before = 0;
  PetscCallMPI(MPI_Exscan(&count, &before, 1, MPI_LONG_LONG, MPI_SUM, comm));
  int rank = 0;
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  if (rank == 0) before = 0;
  for (std::size_t k = 0; k < n_local; ++k)
    particles->id[particles->size() - n_local + k] = first_id + before + static_cast<long long>(k);
  constexpr int kPacked = 18;
  std::vector<double> all;
  PetscCall(AllGatherConcatenated(comm, packed, &all));
  const std::size_t n_global = all.size() / kPacked;
  table_.resize(n_global);
  table_mid_.resize(n_global);
  for (std::size_t k = 0; k < n_global; ++k) {
    const double* v = &all[kPacked * k];
    for (int i = 0; i < 4; ++i) table_[k].corners[i] = static_cast<PetscInt>(v[i]);
    for (int i = 0; i < 4; ++i) table_[k].weights[i] = v[4 + i];
    for (int d = 0; d < 3; ++d) table_[k].offset[d] = v[8 + d];
    for (int d = 0; d < 3; ++d) table_[k].normal[d] = v[11 + d];
    for (int d = 0; d < 3; ++d) table_mid_[k][d] = v[14 + d];
    table_[k].cell = static_cast<PetscInt>(v[17]);
  }
  PetscCall(shell.OwnedVertexRange(&first_vertex_, &n_vertices_));
  PetscFunctionReturn(0);
}

PetscErrorCode GlueInterface::BuildStarForest(const sph::FluidSolver& fluid) {
  const double start = MPI_Wtime();
  const sph::Particles& p = fluid.particles();
  PetscFunctionBeginUser;
  leaf_particle_.clear();
  std::vector<PetscInt> corners;
  for (std::size_t i = fluid.n_fluid_owned(); i < p.n_owned; ++i) {
    const std::int64_t entry = p.id[i] - first_id_;
    PetscCheck(entry >= 0 && entry < static_cast<std::int64_t>(table_.size()), PETSC_COMM_SELF,
               PETSC_ERR_PLIB, "interface particle %lld has no attachment",
               static_cast<long long>(p.id[i]));
    leaf_particle_.push_back(i);
    for (int c = 0; c < 4; ++c) corners.push_back(table_[entry].corners[c]);
  }
  // One forest per number of values a vertex sends or receives, its roots and leaves single
  // doubles (vertex v's value q is root values v + q; each corner slot has `values` leaves).
  const auto build = [&](int values, PetscSF* forest) -> PetscErrorCode {
    PetscFunctionBeginUser;
    std::vector<PetscInt> roots;
    roots.reserve(values * corners.size());
    for (const PetscInt vertex : corners)
      for (int q = 0; q < values; ++q) roots.push_back(values * vertex + q);
    if (*forest) PetscCall(PetscSFDestroy(forest));
    PetscLayout layout;
    PetscCall(PetscLayoutCreate(comm_, &layout));
    PetscCall(PetscLayoutSetLocalSize(layout, values * n_vertices_));
    PetscCall(PetscLayoutSetUp(layout));
    PetscCall(PetscSFCreate(comm_, forest));
    PetscCall(PetscSFSetGraphLayout(*forest, layout, static_cast<PetscInt>(roots.size()), nullptr,
                                    PETSC_COPY_VALUES, roots.data()));
    PetscCall(PetscSFSetUp(*forest));
    PetscCall(PetscLayoutDestroy(&layout));
    PetscFunctionReturn(0);
  };
  PetscCall(build(kForceValues, &force_forest_));
  PetscCall(build(kKinematicsValues, &kinematics_forest_));
  slot_of_entry_.assign(table_.size(), -1);
  for (std::size_t k = 0; k < leaf_particle_.size(); ++k)
    slot_of_entry_[p.id[leaf_particle_[k]] - first_id_] = static_cast<std::int32_t>(k);
  fluid_rebuilds_seen_ = fluid.n_rebuilds();
  force_build_ = false;
  ++n_builds_;
  build_seconds_ += MPI_Wtime() - start;
  PetscFunctionReturn(0);
}

PetscErrorCode GlueInterface::UpdateLeaves(const sph::FluidSolver& fluid) {
  const double start = MPI_Wtime();
  const sph::Particles& p = fluid.particles();
  PetscFunctionBeginUser;
  int same = !force_build_ && p.n_owned - fluid.n_fluid_owned() == leaf_particle_.size();
  for (std::size_t i = fluid.n_fluid_owned(); i < p.n_owned && same; ++i) {
    const std::int64_t entry = p.id[i] - first_id_;
    same = entry >= 0 && entry < static_cast<std::int64_t>(slot_of_entry_.size()) &&
           slot_of_entry_[entry] >= 0;
  }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &same, 1, MPI_INT, MPI_MIN, comm_));
  if (!same) {
    PetscCall(BuildStarForest(fluid));
    PetscFunctionReturn(0);
  }
  // (the same particles, each once: every slot is taken again)
  for (std::size_t i = fluid.n_fluid_owned(); i < p.n_owned; ++i)
    leaf_particle_[slot_of_entry_[p.id[i] - first_id_]] = i;
  fluid_rebuilds_seen_ = fluid.n_rebuilds();
  update_seconds_ += MPI_Wtime() - start;
  PetscFunctionReturn(0);
}

PetscErrorCode GlueInterface::SendForces(const sph::FluidSolver& fluid, CoupledShell* shell) {
  // Particles -> vertices, the transpose of the kinematics: a particle at x_w = x_m + r with
  // x_m = sum_a N_a x_a and r rotating with the interpolated rotation gives vertex a the force
  // N_a F and the moment N_a r x F.
  const sph::Particles& p = fluid.particles();
  PetscFunctionBeginUser;
  std::vector<double> leaves(kForceValues * 4 * leaf_particle_.size(), 0.0);
  for (std::size_t k = 0; k < leaf_particle_.size(); ++k) {
    const std::size_t i = leaf_particle_[k];
    const Attachment& attachment = table_[p.id[i] - first_id_];
    const Vector force = {p.ax[i], p.ay[i], p.az[i]};
    const double d = p.wall_distance[i];
    const Vector r = {-d * p.normal_x[i], -d * p.normal_y[i], -d * p.normal_z[i]};
    const Vector moment = Cross(r, force);
    for (int c = 0; c < 4; ++c) {
      double* leaf = &leaves[kForceValues * (4 * k + c)];
      for (int d3 = 0; d3 < 3; ++d3) {
        leaf[d3] = attachment.weights[c] * force[d3];
        leaf[3 + d3] = attachment.weights[c] * moment[d3];
      }
    }
  }
  std::vector<double> roots(kForceValues * static_cast<std::size_t>(n_vertices_), 0.0);
  PetscCall(PetscSFReduceBegin(force_forest_, MPI_DOUBLE, leaves.data(), roots.data(), MPI_SUM));
  PetscCall(PetscSFReduceEnd(force_forest_, MPI_DOUBLE, leaves.data(), roots.data(), MPI_SUM));
  PetscCall(shell->SetOwnedExternalForce(roots));
  PetscFunctionReturn(0);
}

PetscErrorCode GlueInterface::Step(double dt, PetscInt max_substeps, sph::FluidSolver* fluid,
                                   CoupledShell* shell) {
  std::vector<double> displacement, velocity_before, velocity_after;
  PetscFunctionBeginUser;
  PetscCall(StageBegin(Stage::kCoupling));
  double start = MPI_Wtime();
  if (force_build_ || fluid->n_rebuilds() != fluid_rebuilds_seen_) {
    update_seconds_ += MPI_Wtime() - start;
    PetscCall(UpdateLeaves(*fluid));
    start = MPI_Wtime();
  }
  PetscCall(SendForces(*fluid, shell));
  PetscCall(shell->OwnedVertexState(&displacement, &velocity_before));
  update_seconds_ += MPI_Wtime() - start;
  PetscCall(StageEnd(Stage::kCoupling));

  PetscCall(StageBegin(Stage::kStructure));
  const double previous_step = shell->last_step_dt();
  PetscCall(shell->Advance(dt, max_substeps));
  const double last_step = shell->last_step_dt();
  PetscCall(StageEnd(Stage::kStructure));

  PetscCall(StageBegin(Stage::kCoupling));
  start = MPI_Wtime();
  PetscCall(shell->OwnedVertexState(&displacement, &velocity_after));
  // Central difference: v^(n+1/2) - v^(n-1/2) spans the steps' midpoints, dt + (previous - last)
  // / 2 over substeps; the end-of-step velocity is predicted as v^(n+1/2) + (last / 2) a, the
  // fluid's own prediction v* = v^n + dt a^n (docs/theory/coupling.md, "The coupled step").
  // The wall acceleration a^n, centred at t^n (with one shell step per fluid step), is
  // extrapolated linearly to t^(n+1) from the last step's (the wall condition needs it there; a
  // lagged a^n makes the step first order, but stable for twice the added mass: the plates
  // wetted on both sides, GlueSettings::lagged_wall_acceleration).
  const double interval = dt + 0.5 * (previous_step - last_step);
  std::vector<double> roots(kKinematicsValues * static_cast<std::size_t>(n_vertices_));
  const bool extrapolate = acceleration_before_.size() == 6 * static_cast<std::size_t>(n_vertices_);
  acceleration_after_.resize(6 * static_cast<std::size_t>(n_vertices_));
  for (PetscInt v = 0; v < n_vertices_; ++v) {
    for (int d = 0; d < 6; ++d) {
      const double acceleration =
          (velocity_after[6 * v + d] - velocity_before[6 * v + d]) / interval;
      acceleration_after_[6 * v + d] = acceleration;
      const double slope =
          extrapolate ? (acceleration - acceleration_before_[6 * v + d]) / previous_interval_ : 0.0;
      roots[kKinematicsValues * v + d] = displacement[6 * v + d];
      roots[kKinematicsValues * v + 6 + d] =
          velocity_after[6 * v + d] + 0.5 * last_step * acceleration;
      roots[kKinematicsValues * v + 12 + d] = acceleration + (lagged_ ? 0.0 : dt * slope);
    }
  }
  acceleration_before_.swap(acceleration_after_);
  previous_interval_ = dt;
  std::vector<double> leaves(kKinematicsValues * 4 * leaf_particle_.size());
  PetscCall(
      PetscSFBcastBegin(kinematics_forest_, MPI_DOUBLE, roots.data(), leaves.data(), MPI_REPLACE));
  PetscCall(
      PetscSFBcastEnd(kinematics_forest_, MPI_DOUBLE, roots.data(), leaves.data(), MPI_REPLACE));
  sph::Particles& p = fluid->particles();
  for (std::size_t k = 0; k < leaf_particle_.size(); ++k) {
    const std::size_t i = leaf_particle_[k];
    const std::size_t entry = static_cast<std::size_t>(p.id[i] - first_id_);
    const Attachment& attachment = table_[entry];
    double sum[kKinematicsValues] = {};
    for (int c = 0; c < 4; ++c)
      for (int q = 0; q < kKinematicsValues; ++q)
        sum[q] += attachment.weights[c] * leaves[kKinematicsValues * (4 * k + c) + q];
    const Vector theta = {sum[3], sum[4], sum[5]}, spin = {sum[9], sum[10], sum[11]};
    const Vector spin_rate = {sum[15], sum[16], sum[17]};
    const Vector r = Rotate(theta, attachment.offset);
    const Vector normal = Rotate(theta, attachment.normal);
    const Vector spin_r = Cross(spin, r);
    const Vector tangential = Cross(spin_rate, r), centripetal = Cross(spin, spin_r);
    const std::array<double, 3>& mid = table_mid_[entry];
    p.x[i] = mid[0] + sum[0] + r[0];
    p.y[i] = mid[1] + sum[1] + r[1];
    p.z[i] = mid[2] + sum[2] + r[2];
    p.vx[i] = sum[6] + spin_r[0];
    p.vy[i] = sum[7] + spin_r[1];
    p.vz[i] = sum[8] + spin_r[2];
    p.wall_ax[i] = sum[12] + tangential[0] + centripetal[0];
    p.wall_ay[i] = sum[13] + tangential[1] + centripetal[1];
    p.wall_az[i] = sum[14] + tangential[2] + centripetal[2];
    p.normal_x[i] = normal[0];
    p.normal_y[i] = normal[1];
    p.normal_z[i] = normal[2];
  }
  PetscCall(RemoveEroded(fluid, *shell));
  update_seconds_ += MPI_Wtime() - start;
  PetscCall(StageEnd(Stage::kCoupling));
  PetscFunctionReturn(0);
}

bool GlueInterface::WriteState(hid_t file) const {
  long long counts[2] = {n_vertices_, static_cast<long long>(eroded_seen_.size())}, totals[2];
  MPI_Allreduce(counts, totals, 2, MPI_LONG_LONG, MPI_SUM, comm_);
  io::Hdf5Id group(H5Gcreate2(file, "glue", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT));
  bool good = group.valid();
  int extrapolating = acceleration_before_.size() == 6 * static_cast<std::size_t>(n_vertices_);
  MPI_Allreduce(MPI_IN_PLACE, &extrapolating, 1, MPI_INT, MPI_MIN, comm_);
  std::vector<double> acceleration(6 * static_cast<std::size_t>(n_vertices_), 0.0);
  if (extrapolating) acceleration = acceleration_before_;
  std::vector<double> seen(eroded_seen_.begin(), eroded_seen_.end());
  const double removed = static_cast<double>(n_removed_);
  good = good && io::WriteRows(group.get(), "acceleration", H5T_NATIVE_DOUBLE, acceleration.data(),
                               acceleration.size(), 0, 6 * static_cast<hsize_t>(first_vertex_),
                               6 * static_cast<hsize_t>(totals[0])) >= 0;
  good = good &&
         io::WriteRows(group.get(), "eroded_seen", H5T_NATIVE_DOUBLE, seen.data(), seen.size(), 0,
                       static_cast<hsize_t>(first_cell_), static_cast<hsize_t>(totals[1])) >= 0;
  good = good && io::WriteScalarAttribute(group.get(), "extrapolating", H5T_NATIVE_INT,
                                          &extrapolating) >= 0;
  good = good && io::WriteScalarAttribute(group.get(), "previous_interval", H5T_NATIVE_DOUBLE,
                                          &previous_interval_) >= 0;
  good = good && io::WriteScalarAttribute(group.get(), "removed", H5T_NATIVE_DOUBLE, &removed) >= 0;
  good = group.Close() >= 0 && good;
  return good;
}

PetscErrorCode GlueInterface::ReadState(hid_t file, const std::string& path) {
  PetscFunctionBeginUser;
  io::Hdf5Id group(H5Gopen2(file, "glue", H5P_DEFAULT));
  PetscCheck(group.valid(), comm_, PETSC_ERR_FILE_UNEXPECTED,
             "-restart: %s has no glue interface state (written by a run without a structure?)",
             path.c_str());
  int extrapolating = 0;
  double removed = 0.0;
  std::vector<double> acceleration(6 * static_cast<std::size_t>(n_vertices_));
  std::vector<double> seen(eroded_seen_.size());
  bool good =
      io::ReadScalarAttribute(group.get(), "extrapolating", H5T_NATIVE_INT, &extrapolating) >= 0 &&
      io::ReadScalarAttribute(group.get(), "previous_interval", H5T_NATIVE_DOUBLE,
                              &previous_interval_) >= 0 &&
      io::ReadScalarAttribute(group.get(), "removed", H5T_NATIVE_DOUBLE, &removed) >= 0;
  good = io::ReadRows(group.get(), "acceleration", H5T_NATIVE_DOUBLE, acceleration.data(),
                      acceleration.size(), 0, 6 * static_cast<hsize_t>(first_vertex_)) >= 0 &&
         good;
  good = io::ReadRows(group.get(), "eroded_seen", H5T_NATIVE_DOUBLE, seen.data(), seen.size(), 0,
                      static_cast<hsize_t>(first_cell_)) >= 0 &&
         good;
  int all_good = good ? 1 : 0;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &all_good, 1, MPI_INT, MPI_MIN, comm_));
  PetscCheck(all_good, comm_, PETSC_ERR_FILE_READ,
             "-restart: cannot read the glue interface state of %s", path.c_str());
  if (extrapolating) acceleration_before_ = acceleration;
  for (std::size_t cell = 0; cell < seen.size(); ++cell) eroded_seen_[cell] = seen[cell] > 0.5;
  n_removed_ = static_cast<long>(removed);
  PetscFunctionReturn(0);
}

PetscErrorCode GlueInterface::RemoveEroded(sph::FluidSolver* fluid, const CoupledShell& shell) {
  PetscFunctionBeginUser;
  const std::vector<char>& eroded = shell.eroded_cells();
  std::vector<PetscInt> newly;
  for (std::size_t cell = 0; cell < eroded.size() && cell < eroded_seen_.size(); ++cell) {
    if (eroded[cell] && !eroded_seen_[cell]) {
      eroded_seen_[cell] = 1;
      newly.push_back(first_cell_ + static_cast<PetscInt>(cell));
    }
  }
  std::vector<PetscInt> cells;
  PetscCall(AllGatherConcatenated(comm_, newly, &cells));
  if (cells.empty()) PetscFunctionReturn(0);
  std::sort(cells.begin(), cells.end());
  const sph::Particles& p = fluid->particles();
  long removed_here = 0;
  PetscCall(fluid->RemoveInterfaceParticles([&](std::size_t i) {
    const bool gone =
        std::binary_search(cells.begin(), cells.end(), table_[p.id[i] - first_id_].cell);
    removed_here += gone ? 1 : 0;
    return gone;
  }));
  long removed = 0;
  PetscCallMPI(MPI_Allreduce(&removed_here, &removed, 1, MPI_LONG, MPI_SUM, comm_));
  n_removed_ += removed;
  PetscFunctionReturn(0);
}

}  // namespace undex::coupling
