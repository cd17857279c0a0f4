// The SPH shell solver's set-up and time step; see sph_shell_solver.hpp and
// docs/theory/sph_shell.md.
#include "sph_shell/sph_shell_solver.hpp"

#include <petscsys.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <unordered_map>

#include "core/gauss_legendre.hpp"

namespace undex::sph_shell {

namespace {

// Per-particle doubles of the two ghost exchanges.
constexpr int kKinematicBlock = 12;  // position, director, their increments
constexpr int kResultantBlock = 37;  // N, M, F, G (column-major 3x3 each), failed flag
// A bond table row per particle: max_bonds_ entries of (neighbour's global index or -1, g (3),
// intact flag).
constexpr int kBondDoubles = 5;

Eigen::Map<Matrix3> MatrixAt(std::vector<double>& data, std::size_t offset) {
  return Eigen::Map<Matrix3>(&data[offset]);
}
Eigen::Map<Vector3> VectorAt(std::vector<double>& data, std::size_t particle) {
  return Eigen::Map<Vector3>(&data[3 * particle]);
}
Eigen::Map<const Vector3> VectorAt(const std::vector<double>& data, std::size_t particle) {
  return Eigen::Map<const Vector3>(&data[3 * particle]);
}

// Recursive coordinate bisection of `indices` (reference positions `position`) over the ranks
// [first_rank, first_rank + n_ranks): each half gets particles in proportion to its ranks, cut
// normal to the longest extent, ties broken by the particle index, so every rank computes the
// same owners.
void Bisect(const std::vector<double>& position, std::vector<long>::iterator begin,
            std::vector<long>::iterator end, int first_rank, int n_ranks, std::vector<int>* owner) {
  if (n_ranks == 1) {
    for (auto it = begin; it != end; ++it) (*owner)[*it] = first_rank;
    return;
  }
  double low[3], high[3];
  for (int d = 0; d < 3; ++d) {
    low[d] = std::numeric_limits<double>::infinity();
    high[d] = -low[d];
  }
  for (auto it = begin; it != end; ++it)
    for (int d = 0; d < 3; ++d) {
      low[d] = std::min(low[d], position[3 * *it + d]);
      high[d] = std::max(high[d], position[3 * *it + d]);
    }
  int axis = 0;
  for (int d = 1; d < 3; ++d)
    if (high[d] - low[d] > high[axis] - low[axis]) axis = d;
  const int left_ranks = n_ranks / 2;
  const long count = static_cast<long>(end - begin);
  const auto middle = begin + count * left_ranks / n_ranks;
  std::nth_element(begin, middle, end, [&](long a, long b) {
    const double xa = position[3 * a + axis], xb = position[3 * b + axis];
    return xa < xb || (xa == xb && a < b);
  });
  Bisect(position, begin, middle, first_rank, left_ranks, owner);
  Bisect(position, middle, end, first_rank + left_ranks, n_ranks - left_ranks, owner);
}

// Plate (plane-stress) modulus E / (1 - nu^2).
double PlateModulus(const materials::SolidMaterialParameters& material) {
  return material.youngs_modulus / (1.0 - material.poisson_ratio * material.poisson_ratio);
}

}  // namespace

SphShellSolver::~SphShellSolver() {
  PetscSFDestroy(&ghost_sf_);
  for (auto& [block, type] : block_types_) MPI_Type_free(&type);
}

PetscErrorCode SphShellSolver::Setup(MPI_Comm comm, const ShellModel& model,
                                     const ShellNumerics& numerics) {
  PetscFunctionBeginUser;
  comm_ = comm;
  numerics_ = numerics;
  parts_ = model.parts;
  pressure_ = model.pressure;
  for (int d = 0; d < 3; ++d) area_load_[d] = model.area_load[d];
  damping_ = model.damping;
  global_particles_ = model.n_particles();
  PetscCheck(global_particles_ > 0, comm, PETSC_ERR_USER_INPUT,
             "SPH shell: the structure has no particles");
  // Each part's membrane stiffness E' t and E' t^3 (the mode control's scales).
  part_membrane_.clear();
  part_bending_.clear();
  for (const ShellPart& part : parts_) {
    part_membrane_.push_back(PlateModulus(part.material) * part.thickness);
    part_bending_.push_back(part_membrane_.back() * part.thickness * part.thickness);
  }
  abscissae_.resize(numerics.n_thickness_points);
  weights_.resize(numerics.n_thickness_points);
  GaussLegendre(numerics.n_thickness_points, abscissae_.data(), weights_.data());
  PetscCall(Partition(model));
  PetscCall(BuildNeighbours(model));
  PetscCall(BuildGhostExchange());
  detached_.assign(n_owned_, 0);
  broken_bonds_ = 0;
  first_break_time_ = -1.0;
  PetscCall(UpdateBondGradients(true));

  // Masses, rotational inertia (scaled as the FEM shell's: m max(t^2/12, A/8)) and loads.
  mass_.assign(n_owned_, 0.0);
  inertia_.assign(n_owned_, 0.0);
  fixed_.assign(n_owned_, 0);
  prescribed_.assign(n_owned_, 0);
  prescribed_velocity_.assign(3 * n_owned_, 0.0);
  point_force_.assign(3 * n_owned_, 0.0);
  point_moment_.assign(3 * n_owned_, 0.0);
  velocity_.assign(3 * n_local_, 0.0);
  spin_.assign(3 * n_local_, 0.0);
  double local_mass = 0.0, min_time = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n_owned_; ++i) {
    const long g = global_index_[i];
    const ShellPart& part = parts_[part_[i]];
    mass_[i] = part.material.density * part.thickness * area_[i];
    inertia_[i] = mass_[i] * std::max(part.thickness * part.thickness / 12.0, area_[i] / 8.0);
    local_mass += mass_[i];
    fixed_[i] = model.fixed.empty() ? 0 : model.fixed[g];
    if (!model.prescribed.empty() && model.prescribed[g]) {
      prescribed_[i] = 1;
      for (int d = 0; d < 3; ++d)
        prescribed_velocity_[3 * i + d] = model.prescribed_velocity[3 * g + d];
    }
    for (int d = 0; d < 3; ++d) {
      if (!model.point_force.empty()) point_force_[3 * i + d] = model.point_force[3 * g + d];
      if (!model.point_moment.empty()) point_moment_[3 * i + d] = model.point_moment[3 * g + d];
      if (!model.velocity.empty()) velocity_[3 * i + d] = model.velocity[3 * g + d];
    }
    // The stable step: the plate wave crossing the distance to the nearest neighbour and, with
    // quadratic gradients, the membrane operator's largest frequency bounded from the particle's
    // gradient vectors (the fit's vectors at an edge are larger than the corrected ones; fully
    // held particles do not move).
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k = neighbour_offsets_[i]; k < neighbour_offsets_[i + 1]; ++k)
      nearest = std::min(nearest, offsets_[k].norm());
    min_time = std::min(min_time, nearest / materials::ElasticWaveSpeed(part.material));
    if (numerics.quadratic_gradients && (fixed_[i] & 7u) != 7u)
      min_time = std::min(
          min_time, 2.0 / (materials::ElasticWaveSpeed(part.material) * MembraneFrequencyBound(i)));
  }
  PetscCallMPI(MPI_Allreduce(&local_mass, &total_mass_, 1, MPI_DOUBLE, MPI_SUM, comm_));
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &min_time, 1, MPI_DOUBLE, MPI_MIN, comm_));
  stable_dt_ = numerics.dt_safety * min_time;
  PetscCheck(numerics.fixed_dt <= stable_dt_, comm_, PETSC_ERR_USER_INPUT,
             "-sph_shell_dt = %g is not allowed: above the stable limit %g s", numerics.fixed_dt,
             stable_dt_);
  PetscCheck(numerics.fixed_dt == 0.0 || numerics.fixed_dt >= 1e-6 * stable_dt_, comm_,
             PETSC_ERR_USER_INPUT,
             "-sph_shell_dt = %g is not allowed: below 1e-6 of the stable step %g s (a run would "
             "take millions of steps per stable step)",
             numerics.fixed_dt, stable_dt_);
  dt_ = numerics.fixed_dt > 0.0 ? numerics.fixed_dt : stable_dt_;

  // State: the reference configuration; stresses zero; the initial velocity (held by the
  // prescribed and fixed dofs).
  position_ = reference_;
  director_ = normal0_;
  position_increment_.assign(3 * n_local_, 0.0);
  director_increment_.assign(3 * n_local_, 0.0);
  points_.assign(n_owned_ * numerics.n_thickness_points, materials::SolidPointState());
  resultants_.assign(kResultantBlock * n_local_, 0.0);
  internal_force_.assign(6 * n_owned_, 0.0);
  mode_force_.assign(6 * n_owned_, 0.0);
  external_force_.assign(6 * n_owned_, 0.0);
  for (std::size_t i = 0; i < n_owned_; ++i)
    for (int d = 0; d < 3; ++d) {
      if (fixed_[i] & (1u << d)) velocity_[3 * i + d] = 0.0;
      if (prescribed_[i]) velocity_[3 * i + d] = prescribed_velocity_[3 * i + d];
    }
  PetscCall(UpdateStresses(0.0));
  // The defects of the reference configuration (zero on a flat plate, not on a curved shell):
  // the mode control acts on their change.
  reference_defect_.assign(neighbours_.size(), Vector3::Zero());
  reference_director_defect_.assign(neighbours_.size(), Vector3::Zero());
  for (std::size_t i = 0; i < n_owned_; ++i)
    for (std::size_t k = neighbour_offsets_[i]; k < neighbour_offsets_[i + 1]; ++k) {
      const std::size_t j = neighbours_[k];
      reference_defect_[k] =
          ModeControlDefect(MatrixAt(resultants_, kResultantBlock * i + 18),
                            MatrixAt(resultants_, kResultantBlock * j + 18), offsets_[k],
                            VectorAt(position_, j) - VectorAt(position_, i));
      reference_director_defect_[k] =
          ModeControlDefect(MatrixAt(resultants_, kResultantBlock * i + 27),
                            MatrixAt(resultants_, kResultantBlock * j + 27), offsets_[k],
                            VectorAt(director_, j) - VectorAt(director_, i));
    }
  PetscCall(ComputeForces(0.0));
  double kinetic = KineticEnergyAtStepEnd(0.0);
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &kinetic, 1, MPI_DOUBLE, MPI_SUM, comm_));
  energies_ = ShellEnergies();
  energies_.kinetic = energies_.initial_kinetic = kinetic;

  // The monitor particle: the nearest to the monitor point (ties: the lowest global index).
  struct {
    double distance;
    int rank;
  } nearest = {std::numeric_limits<double>::infinity(), 0}, best;
  long nearest_local = -1;
  PetscMPIInt rank;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  const Vector3 monitor(model.monitor_point[0], model.monitor_point[1], model.monitor_point[2]);
  for (std::size_t i = 0; i < n_owned_; ++i) {
    const double distance = (reference_position(i) - monitor).norm();
    if (distance < nearest.distance) {
      nearest.distance = distance;
      nearest_local = static_cast<long>(i);
    }
  }
  nearest.rank = rank;
  PetscCallMPI(MPI_Allreduce(&nearest, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm_));
  monitor_rank_ = best.rank;
  monitor_local_ = rank == monitor_rank_ ? nearest_local : -1;
  time_ = 0.0;
  steps_ = 0;
  last_dt_ = 0.0;
  monitor_times_.clear();
  monitor_displacements_.clear();
  RecordMonitor();
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::Partition(const ShellModel& model) {
  PetscMPIInt rank, n_ranks;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  PetscCallMPI(MPI_Comm_size(comm_, &n_ranks));
  std::vector<long> order(global_particles_);
  std::iota(order.begin(), order.end(), 0L);
  owner_.assign(global_particles_, 0);
  Bisect(model.position, order.begin(), order.end(), 0, n_ranks, &owner_);
  global_index_.clear();
  for (long g = 0; g < global_particles_; ++g)
    if (owner_[g] == rank) global_index_.push_back(g);
  n_owned_ = global_index_.size();
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::BuildNeighbours(const ShellModel& model) {
  PetscFunctionBeginUser;
  const long n = global_particles_;
  // Smoothing lengths h = factor * spacing; pairs within 2 (h_I + h_J) / 2.
  std::vector<double> smoothing(n);
  double largest = 0.0;
  for (long g = 0; g < n; ++g) {
    PetscCheck(model.area[g] > 0.0, comm_, PETSC_ERR_USER_INPUT,
               "SPH shell: particle %ld has area %g (must be > 0)", g, model.area[g]);
    const double spacing = model.spacing.empty() ? std::sqrt(model.area[g]) : model.spacing[g];
    smoothing[g] = numerics_.smoothing_factor * spacing;
    largest = std::max(largest, smoothing[g]);
  }
  // Bucket grid of cell size 2 h_max over the reference positions.
  const double cell = 2.0 * largest;
  double low[3] = {std::numeric_limits<double>::infinity(), 0.0, 0.0};
  for (int d = 0; d < 3; ++d) low[d] = std::numeric_limits<double>::infinity();
  for (long g = 0; g < n; ++g)
    for (int d = 0; d < 3; ++d) low[d] = std::min(low[d], model.position[3 * g + d]);
  auto key_of = [&](const double* x, int offset[3]) {
    long long key = 0;
    for (int d = 0; d < 3; ++d) {
      const long long c = static_cast<long long>(std::floor((x[d] - low[d]) / cell)) + offset[d];
      key = key * 2097152LL + c;
    }
    return key;
  };
  std::unordered_map<long long, std::vector<long>> buckets;
  int zero[3] = {0, 0, 0};
  for (long g = 0; g < n; ++g) buckets[key_of(&model.position[3 * g], zero)].push_back(g);
  auto neighbours_of = [&](long g, std::vector<long>* list) {
    list->clear();
    const double* x = &model.position[3 * g];
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c) {
          int offset[3] = {a, b, c};
          auto it = buckets.find(key_of(x, offset));
          if (it == buckets.end()) continue;
          for (long other : it->second) {
            if (other == g) continue;
            double r2 = 0.0;
            for (int d = 0; d < 3; ++d) {
              const double dx = model.position[3 * other + d] - x[d];
              r2 += dx * dx;
            }
            const double support = smoothing[g] + smoothing[other];  // 2 (h_I + h_J) / 2
            if (r2 < support * support) list->push_back(other);
          }
        }
    std::sort(list->begin(), list->end());
  };
  // The owned particles' lists; the ghosts are their neighbours owned elsewhere.
  std::vector<std::vector<long>> lists(n_owned_);
  std::vector<long> ghosts;
  for (std::size_t i = 0; i < n_owned_; ++i) {
    neighbours_of(global_index_[i], &lists[i]);
    for (long other : lists[i])
      if (owner_[other] != owner_[global_index_[i]]) ghosts.push_back(other);
  }
  std::sort(ghosts.begin(), ghosts.end());
  ghosts.erase(std::unique(ghosts.begin(), ghosts.end()), ghosts.end());
  n_local_ = n_owned_ + ghosts.size();
  std::unordered_map<long, std::size_t> local_of;
  for (std::size_t i = 0; i < n_owned_; ++i) local_of[global_index_[i]] = i;
  for (std::size_t k = 0; k < ghosts.size(); ++k) {
    global_index_.push_back(ghosts[k]);
    local_of[ghosts[k]] = n_owned_ + k;
  }
  // Local copies of the geometry.
  reference_.resize(3 * n_local_);
  normal0_.resize(3 * n_local_);
  tangent1_.resize(3 * n_local_);
  tangent2_.resize(3 * n_local_);
  area_.resize(n_local_);
  thickness_.resize(n_local_);
  part_.resize(n_local_);
  for (std::size_t i = 0; i < n_local_; ++i) {
    const long g = global_index_[i];
    PetscCheck(model.part[g] >= 0 && model.part[g] < static_cast<int>(parts_.size()), comm_,
               PETSC_ERR_ARG_OUTOFRANGE, "SPH shell: particle %ld has no part", g);
    part_[i] = model.part[g];
    area_[i] = model.area[g];
    thickness_[i] = parts_[part_[i]].thickness;
    const Vector3 normal(&model.normal[3 * g]), e1(&model.tangent[3 * g]);
    VectorAt(normal0_, i) = normal;
    VectorAt(tangent1_, i) = e1;
    VectorAt(tangent2_, i) = normal.cross(e1);
    VectorAt(reference_, i) = Vector3(&model.position[3 * g]);
  }
  // The owned particles' pairs (reference offsets, kernel factors, mode weights) and their rows
  // of the bond table; the ghosts' rows come from their owners (BuildGhostExchange, then
  // UpdateBondGradients).
  long largest_list = 0;
  for (const auto& list : lists) largest_list = std::max<long>(largest_list, list.size());
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &largest_list, 1, MPI_LONG, MPI_MAX, comm_));
  max_bonds_ = static_cast<int>(largest_list);
  PetscCheck(max_bonds_ * kBondDoubles <= 4000, comm_, PETSC_ERR_USER_INPUT,
             "SPH shell: %d neighbours for one particle, more than the 800 allowed (is "
             "-sph_shell_h_factor too large?)",
             max_bonds_);
  bond_table_.assign(static_cast<std::size_t>(kBondDoubles) * max_bonds_ * n_local_, 0.0);
  neighbour_offsets_.assign(1, 0);
  neighbours_.clear();
  offsets_.clear();
  mode_weight_.clear();
  fit_weight_.clear();
  kernel_factor_.clear();
  pair_intact_.clear();
  for (std::size_t i = 0; i < n_owned_; ++i) {
    const long gi = global_index_[i];
    const Vector3 x(&model.position[3 * gi]);
    for (int k = 0; k < max_bonds_; ++k) BondRow(i)[kBondDoubles * k] = -1.0;
    for (std::size_t k = 0; k < lists[i].size(); ++k) {
      const long gj = lists[i][k];
      const Vector3 offset = Vector3(&model.position[3 * gj]) - x;
      const double r = offset.norm();
      const double h = 0.5 * (smoothing[gi] + smoothing[gj]);
      neighbours_.push_back(local_of.at(gj));
      offsets_.push_back(offset);
      kernel_factor_.push_back(ShellKernelGradientFactor(r, h));
      mode_weight_.push_back(model.area[gi] * model.area[gj] * ShellKernel(r, h) / (r * r));
      fit_weight_.push_back(model.area[gj] * ShellKernel(r, h));
      pair_intact_.push_back(1);
      BondRow(i)[kBondDoubles * k] = static_cast<double>(gj);
      BondRow(i)[kBondDoubles * k + 4] = 1.0;
    }
    neighbour_offsets_.push_back(neighbours_.size());
  }
  g_ij_.assign(neighbours_.size(), Vector3::Zero());
  g_ji_.assign(neighbours_.size(), Vector3::Zero());
  pair_reverse_.assign(neighbours_.size(), 0);
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::UpdateBondGradients(bool setup) {
  PetscFunctionBeginUser;
  // Owned rows: g over the intact bonds, the corrected gradient or, with quadratic gradients, the
  // gradient of the quadratic fit where the neighbours determine it (a particle whose intact bonds
  // do not span its plane is detached: no gradients, no stress).
  std::vector<Vector3> offsets, g, fit;
  std::vector<double> areas, factors, fit_weights;
  double row_limit = 0.0;
  for (std::size_t i = 0; i < n_owned_; ++i) {
    const Vector3 e1 = VectorAt(tangent1_, i), e2 = VectorAt(tangent2_, i);
    offsets.clear();
    areas.clear();
    factors.clear();
    fit_weights.clear();
    for (std::size_t k = neighbour_offsets_[i]; k < neighbour_offsets_[i + 1]; ++k) {
      if (!pair_intact_[k]) continue;
      offsets.push_back(offsets_[k]);
      areas.push_back(area_[neighbours_[k]]);
      factors.push_back(kernel_factor_[k]);
      fit_weights.push_back(fit_weight_[k]);
    }
    g.assign(offsets.size(), Vector3::Zero());
    const bool spans = !offsets.empty() &&
                       CorrectedGradients(e1, e2, static_cast<int>(offsets.size()), offsets.data(),
                                          areas.data(), factors.data(), g.data());
    if (spans && numerics_.quadratic_gradients) {
      // After the set-up (bonds broken: a crack's edge) the fit is taken only where its vectors
      // stay within the set-up's largest row bound, which the stable step was built for (with a
      // margin, so that a support shaped like the one that set the bound, a corner, is not
      // refused by a rounding).
      fit.assign(offsets.size(), Vector3::Zero());
      if (QuadraticFitGradients(e1, e2, static_cast<int>(offsets.size()), offsets.data(),
                                fit_weights.data(), fit.data()) &&
          (setup || GradientRowBound(fit, areas, area_[i]) <= (1.0 + 1e-9) * fit_row_limit_))
        g.swap(fit);
    }
    PetscCheck(spans || !setup, comm_, PETSC_ERR_USER_INPUT,
               "SPH shell: particle %ld at (%g, %g, %g) has %d neighbours that do not span its "
               "tangent plane (fewer than 3 particles across a part? refine the spacing)",
               global_index_[i], reference_[3 * i], reference_[3 * i + 1], reference_[3 * i + 2],
               static_cast<int>(offsets.size()));
    detached_[i] = spans ? 0 : 1;
    if (setup && spans && numerics_.quadratic_gradients)
      row_limit = std::max(row_limit, GradientRowBound(g, areas, area_[i]));
    double* row = BondRow(i);
    std::size_t intact = 0;
    for (std::size_t k = neighbour_offsets_[i], slot = 0; k < neighbour_offsets_[i + 1];
         ++k, ++slot) {
      const Vector3 value = pair_intact_[k] && spans ? g[intact] : Vector3::Zero();
      if (pair_intact_[k]) ++intact;
      for (int d = 0; d < 3; ++d) row[kBondDoubles * slot + 1 + d] = value[d];
      row[kBondDoubles * slot + 4] = pair_intact_[k] ? 1.0 : 0.0;
    }
  }
  if (setup) {
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &row_limit, 1, MPI_DOUBLE, MPI_MAX, comm_));
    fit_row_limit_ = row_limit;
  }
  PetscCall(ExchangeGhosts(&bond_table_, kBondDoubles * max_bonds_));
  // Each pair's g_IJ from I's row and g_JI from J's (found by I's global index).
  for (std::size_t i = 0; i < n_owned_; ++i) {
    const double* row_i = BondRow(i);
    for (std::size_t k = neighbour_offsets_[i], slot = 0; k < neighbour_offsets_[i + 1];
         ++k, ++slot) {
      g_ij_[k] = Vector3(row_i[kBondDoubles * slot + 1], row_i[kBondDoubles * slot + 2],
                         row_i[kBondDoubles * slot + 3]);
      const double* row_j = BondRow(neighbours_[k]);
      if (setup) {
        int found = -1;
        for (int r = 0; r < max_bonds_ && found < 0; ++r)
          if (row_j[kBondDoubles * r] == static_cast<double>(global_index_[i])) found = r;
        PetscCheck(found >= 0, PETSC_COMM_SELF, PETSC_ERR_PLIB,
                   "SPH shell: the neighbour lists of particles %ld and %ld disagree",
                   global_index_[i], global_index_[neighbours_[k]]);
        pair_reverse_[k] = found;
      }
      const int r = pair_reverse_[k];
      g_ji_[k] = Vector3(row_j[kBondDoubles * r + 1], row_j[kBondDoubles * r + 2],
                         row_j[kBondDoubles * r + 3]);
    }
  }
  PetscFunctionReturn(0);
}

double SphShellSolver::GradientRowBound(const std::vector<Vector3>& g,
                                        const std::vector<double>& areas, double area) {
  Vector3 sum = Vector3::Zero();
  double row = 0.0;
  for (std::size_t j = 0; j < g.size(); ++j) {
    sum += g[j];
    row += std::sqrt(area / areas[j]) * g[j].norm();
  }
  return sum.norm() + row;
}

double SphShellSolver::MembraneFrequencyBound(std::size_t i) const {
  // The membrane operator maps the displacements to the gradients F_K = sum_J (u_J - u_K) g_KJ;
  // scaled by the areas (B = A^1/2 G A^-1/2) its norm bounds omega / c (the stiffness is at most
  // E' t G^T A G, the mass rho t A), and |B|^2 <= |B|_1 |B|_inf. Particle I's row and column:
  // |sum_J g_IJ| + sum_J (A_I / A_J)^1/2 |g_IJ| and |sum_J g_IJ| + sum_J (A_J / A_I)^1/2 |g_JI|.
  Vector3 sum = Vector3::Zero();
  double row = 0.0, column = 0.0;
  for (std::size_t k = neighbour_offsets_[i]; k < neighbour_offsets_[i + 1]; ++k) {
    const double ratio = std::sqrt(area_[i] / area_[neighbours_[k]]);
    sum += g_ij_[k];
    row += ratio * g_ij_[k].norm();
    column += g_ji_[k].norm() / ratio;
  }
  return std::sqrt((sum.norm() + row) * (sum.norm() + column));
}

PetscErrorCode SphShellSolver::BreakBonds() {
  PetscFunctionBeginUser;
  // A bond breaks where the damage has reached 1 at either of its particles (a failed particle:
  // damage >= 1 at the failure fraction of its stress points); the flags are those of the last
  // stress update, exchanged, so both owners of a bond decide alike.
  long broken_now = 0;
  for (std::size_t i = 0; i < n_owned_; ++i)
    for (std::size_t k = neighbour_offsets_[i]; k < neighbour_offsets_[i + 1]; ++k)
      if (pair_intact_[k] && (Failed(i) || Failed(neighbours_[k]))) {
        pair_intact_[k] = 0;
        ++broken_now;
        if (global_index_[i] < global_index_[neighbours_[k]]) ++broken_bonds_;
      }
  long any = broken_now;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_LONG, MPI_SUM, comm_));
  if (any > 0) {
    if (!(first_break_time_ >= 0.0)) {
      // Where the first bonds broke: the failed particle of the lowest global index.
      double record[4] = {std::numeric_limits<double>::infinity(), 0.0, 0.0, 0.0};
      for (std::size_t i = 0; i < n_owned_; ++i)
        if (Failed(i) && global_index_[i] < record[0]) {
          record[0] = static_cast<double>(global_index_[i]);
          for (int d = 0; d < 3; ++d) record[1 + d] = reference_[3 * i + d];
        }
      struct {
        double index;
        int rank;
      } mine = {record[0], 0}, best;
      PetscCallMPI(MPI_Comm_rank(comm_, &mine.rank));
      PetscCallMPI(MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, comm_));
      PetscCallMPI(MPI_Bcast(record, 4, MPI_DOUBLE, best.rank, comm_));
      first_break_time_ = time_;
      for (int d = 0; d < 3; ++d) first_break_position_[d] = record[1 + d];
    }
    PetscCall(UpdateBondGradients(false));
  }
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::BuildGhostExchange() {
  PetscMPIInt rank;
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Comm_rank(comm_, &rank));
  // The owner's local index of every particle: its position among the owner's particles in
  // global order.
  std::vector<long> owner_local(global_particles_);
  {
    std::vector<long> count(*std::max_element(owner_.begin(), owner_.end()) + 1, 0);
    for (long g = 0; g < global_particles_; ++g) owner_local[g] = count[owner_[g]]++;
  }
  const PetscInt n_ghosts = static_cast<PetscInt>(n_local_ - n_owned_);
  PetscInt* leaves;
  PetscSFNode* remotes;
  PetscCall(PetscMalloc1(n_ghosts, &leaves));
  PetscCall(PetscMalloc1(n_ghosts, &remotes));
  for (PetscInt k = 0; k < n_ghosts; ++k) {
    const long g = global_index_[n_owned_ + k];
    leaves[k] = static_cast<PetscInt>(n_owned_ + k);
    remotes[k].rank = owner_[g];
    remotes[k].index = static_cast<PetscInt>(owner_local[g]);
  }
  PetscCall(PetscSFCreate(comm_, &ghost_sf_));
  PetscCall(PetscSFSetGraph(ghost_sf_, static_cast<PetscInt>(n_owned_), n_ghosts, leaves,
                            PETSC_OWN_POINTER, remotes, PETSC_OWN_POINTER));
  PetscCall(PetscSFSetUp(ghost_sf_));
  (void)rank;
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::ExchangeGhosts(std::vector<double>* data, int block) const {
  PetscFunctionBeginUser;
  auto found = block_types_.find(block);
  if (found == block_types_.end()) {
    MPI_Datatype type;
    PetscCallMPI(MPI_Type_contiguous(block, MPI_DOUBLE, &type));
    PetscCallMPI(MPI_Type_commit(&type));
    found = block_types_.emplace(block, type).first;
  }
  const MPI_Datatype type = found->second;
  const std::vector<double> roots(data->begin(), data->begin() + block * n_owned_);
  PetscCall(PetscSFBcastBegin(ghost_sf_, type, roots.data(), data->data(), MPI_REPLACE));
  PetscCall(PetscSFBcastEnd(ghost_sf_, type, roots.data(), data->data(), MPI_REPLACE));
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::ExchangeKinematics() {
  PetscFunctionBeginUser;

  std::vector<double> kinematics(kKinematicBlock * n_local_);
  for (std::size_t i = 0; i < n_owned_; ++i)
    for (int d = 0; d < 3; ++d) {
      kinematics[kKinematicBlock * i + d] = position_[3 * i + d];
      kinematics[kKinematicBlock * i + 3 + d] = director_[3 * i + d];
      kinematics[kKinematicBlock * i + 6 + d] = position_increment_[3 * i + d];
      kinematics[kKinematicBlock * i + 9 + d] = director_increment_[3 * i + d];
    }
  PetscCall(ExchangeGhosts(&kinematics, kKinematicBlock));
  for (std::size_t i = n_owned_; i < n_local_; ++i)
    for (int d = 0; d < 3; ++d) {
      position_[3 * i + d] = kinematics[kKinematicBlock * i + d];
      director_[3 * i + d] = kinematics[kKinematicBlock * i + 3 + d];
      position_increment_[3 * i + d] = kinematics[kKinematicBlock * i + 6 + d];
      director_increment_[3 * i + d] = kinematics[kKinematicBlock * i + 9 + d];
    }
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::UpdateStresses(double dt) {
  PetscFunctionBeginUser;
  const int n_points = numerics_.n_thickness_points;
  for (std::size_t i = 0; i < n_owned_; ++i) {
    const Vector3 x = VectorAt(position_, i), n = VectorAt(director_, i);
    const Vector3 dx = VectorAt(position_increment_, i), dn = VectorAt(director_increment_, i);
    Matrix3 position_gradient = Matrix3::Zero(), director_gradient = Matrix3::Zero();
    Matrix3 position_step = Matrix3::Zero(), director_step = Matrix3::Zero();
    for (std::size_t k = neighbour_offsets_[i]; k < neighbour_offsets_[i + 1]; ++k) {
      if (!pair_intact_[k]) continue;
      const std::size_t j = neighbours_[k];
      const Vector3& g = g_ij_[k];
      position_gradient += (VectorAt(position_, j) - x) * g.transpose();
      director_gradient += (VectorAt(director_, j) - n) * g.transpose();
      position_step += (VectorAt(position_increment_, j) - dx) * g.transpose();
      director_step += (VectorAt(director_increment_, j) - dn) * g.transpose();
    }
    const Vector3 normal0 = VectorAt(normal0_, i);
    const Vector3 e1 = VectorAt(tangent1_, i), e2 = VectorAt(tangent2_, i);
    const Matrix3 new_frame = CorotationalFrame(position_gradient, e1, e2, n);
    Matrix3 resultant = Matrix3::Zero(), moment = Matrix3::Zero();
    int failed_points = 0;
    for (int p = 0; p < n_points; ++p) failed_points += points_[i * n_points + p].damage >= 1.0;
    if (dt > 0.0 && !detached_[i]) {
      const Matrix3 mid_position = position_gradient - 0.5 * position_step;
      const Matrix3 mid_director_gradient = director_gradient - 0.5 * director_step;
      const Vector3 mid_director = n - 0.5 * dn;
      const Matrix3 mid_frame = CorotationalFrame(mid_position, e1, e2, mid_director.normalized());
      const ShellPart& part = parts_[part_[i]];
      const double half_thickness = 0.5 * part.thickness;
      // Transverse shear stabilised against locking (Lyly, Stenberg & Vihinen 1993):
      // kappa t^2 / (t^2 + alpha A), A the particle's area.
      const double t2 = part.thickness * part.thickness;
      const double shear_correction =
          numerics_.shear_correction * t2 / (t2 + numerics_.shear_alpha * area_[i]);
      for (int p = 0; p < n_points; ++p) {
        const double z = abscissae_[p] * half_thickness;
        const double weight = weights_[p] * half_thickness;
        const Matrix3 increment = position_step + z * director_step + dn * normal0.transpose();
        const Matrix3 midpoint =
            GradientAt(mid_position, mid_director_gradient, mid_director, normal0, z);
        const Matrix3 updated = GradientAt(position_gradient, director_gradient, n, normal0, z);
        const Matrix3 stress =
            UpdateStressPoint(part.material, shear_correction, increment, midpoint, mid_frame,
                              updated, new_frame, dt, &points_[i * n_points + p]);
        resultant += weight * stress;
        moment += weight * z * stress;
      }
    }
    const std::size_t base = kResultantBlock * i;
    MatrixAt(resultants_, base) = resultant;
    MatrixAt(resultants_, base + 9) = moment;
    MatrixAt(resultants_, base + 18) = position_gradient + n * normal0.transpose();
    MatrixAt(resultants_, base + 27) = director_gradient;
    resultants_[base + 36] =
        numerics_.failure_fraction > 0.0 && failed_points >= numerics_.failure_fraction * n_points
            ? 1.0
            : 0.0;
  }
  PetscCall(ExchangeGhosts(&resultants_, kResultantBlock));
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::ComputeForces(double time) {
  PetscFunctionBeginUser;
  for (std::size_t i = 0; i < n_owned_; ++i) {
    const std::size_t base_i = kResultantBlock * i;
    const Matrix3 resultant_i = MatrixAt(resultants_, base_i);
    const Matrix3 moment_i = MatrixAt(resultants_, base_i + 9);
    const Matrix3 gradient_i = MatrixAt(resultants_, base_i + 18);
    const Matrix3 director_gradient_i = MatrixAt(resultants_, base_i + 27);
    const Vector3 x = VectorAt(position_, i), n = VectorAt(director_, i);
    const double stiffness_i = part_membrane_[part_[i]];
    const double bending_i = part_bending_[part_[i]];
    Vector3 force = Vector3::Zero(), director_force = Vector3::Zero();
    Vector3 mode_force = Vector3::Zero(), mode_director_force = Vector3::Zero();
    for (std::size_t k = neighbour_offsets_[i]; k < neighbour_offsets_[i + 1]; ++k) {
      if (!pair_intact_[k]) continue;
      const std::size_t j = neighbours_[k];
      const std::size_t base_j = kResultantBlock * j;
      AddPairForce(area_[i], resultant_i, moment_i, g_ij_[k], area_[j],
                   MatrixAt(resultants_, base_j), MatrixAt(resultants_, base_j + 9), g_ji_[k],
                   &force, &director_force);
      // Zero-energy-mode control, the pair's mean membrane and bending stiffness.
      const double membrane = 0.5 * (stiffness_i + part_membrane_[part_[j]]);
      const double bending = 0.5 * (bending_i + part_bending_[part_[j]]) / 12.0;
      const double weight = mode_weight_[k];
      // The defect's part along the director is a bending mode: its stiffness is the bending
      // stiffness over the spacing squared, not the membrane stiffness. (With quadratic
      // gradients, along the pair's mean director, so that J's force from the pair is the
      // opposite of I's.)
      const Vector3 defect = ModeControlDefect(gradient_i, MatrixAt(resultants_, base_j + 18),
                                               offsets_[k], VectorAt(position_, j) - x) -
                             reference_defect_[k];
      const Vector3 mean_director =
          numerics_.quadratic_gradients ? Vector3((n + VectorAt(director_, j)).normalized()) : n;
      const double normal_part = defect.dot(mean_director);
      const double spacing_squared = 0.5 * (area_[i] + area_[j]);
      mode_force -=
          weight * (numerics_.mode_control * membrane * (defect - normal_part * mean_director) +
                    numerics_.bending_mode_control * bending / spacing_squared * normal_part *
                        mean_director);
      mode_director_force -=
          weight * numerics_.bending_mode_control * bending *
          (ModeControlDefect(director_gradient_i, MatrixAt(resultants_, base_j + 27), offsets_[k],
                             VectorAt(director_, j) - n) -
           reference_director_defect_[k]);
    }
    director_force -= area_[i] * (resultant_i * VectorAt(normal0_, i));
    for (int d = 0; d < 3; ++d) {
      internal_force_[6 * i + d] = force[d];
      internal_force_[6 * i + 3 + d] = director_force[d];
      mode_force_[6 * i + d] = mode_force[d];
      mode_force_[6 * i + 3 + d] = mode_director_force[d];
    }
    // External: pressure along the director on the particle's reference area, area load, point
    // forces.
    const double pressure = pressure_ ? pressure_(&reference_[3 * i], time) : 0.0;
    for (int d = 0; d < 3; ++d) {
      external_force_[6 * i + d] =
          area_[i] * (pressure * n[d] + area_load_[d]) + point_force_[3 * i + d];
      external_force_[6 * i + 3 + d] = 0.0;
    }
  }
  PetscFunctionReturn(0);
}

void SphShellSolver::Acceleration(std::size_t i, Vector3* acceleration,
                                  Vector3* angular_acceleration) const {
  Vector3 force, director_force;
  for (int d = 0; d < 3; ++d) {
    force[d] = internal_force_[6 * i + d] + mode_force_[6 * i + d] + external_force_[6 * i + d];
    director_force[d] = internal_force_[6 * i + 3 + d] + mode_force_[6 * i + 3 + d] +
                        external_force_[6 * i + 3 + d];
  }
  const Vector3 n = VectorAt(director_, i);
  Vector3 moment = n.cross(director_force) + VectorAt(point_moment_, i);
  if (!coupling_load_.empty()) {
    force += VectorAt(coupling_load_, 2 * i);
    moment += VectorAt(coupling_load_, 2 * i + 1);
  }
  // Mass-proportional damping on the lagged velocity v^(n-1/2).
  *acceleration = force / mass_[i] - damping_ * VectorAt(velocity_, i);
  *angular_acceleration = moment / inertia_[i] - damping_ * VectorAt(spin_, i);
}

void SphShellSolver::ApplyVelocityConditions(std::size_t i, Eigen::Ref<Vector3> velocity,
                                             Eigen::Ref<Vector3> spin) const {
  const Vector3 n = VectorAt(director_, i);
  spin -= spin.dot(n) * n;  // the director has no drilling rotation
  for (int d = 0; d < 3; ++d) {
    if (fixed_[i] & (1u << d)) velocity[d] = 0.0;
    if (prescribed_[i]) velocity[d] = prescribed_velocity_[3 * i + d];
    if (fixed_[i] & (1u << (3 + d))) spin[d] = 0.0;
  }
}

double SphShellSolver::KineticEnergyAtStepEnd(double dt) const {
  // v^(n+1) = v^(n+1/2) + dt/2 a^(n+1): the velocity the next kick passes through.
  double kinetic = 0.0;
  for (std::size_t i = 0; i < n_owned_; ++i) {
    Vector3 acceleration, angular_acceleration;
    Acceleration(i, &acceleration, &angular_acceleration);
    Vector3 v = VectorAt(velocity_, i) + 0.5 * dt * acceleration;
    Vector3 spin = VectorAt(spin_, i) + 0.5 * dt * angular_acceleration;
    ApplyVelocityConditions(i, v, spin);
    kinetic += 0.5 * mass_[i] * v.squaredNorm() + 0.5 * inertia_[i] * spin.squaredNorm();
  }
  return kinetic;
}

PetscErrorCode SphShellSolver::Step(double dt) {
  PetscFunctionBeginUser;
  // Kick: v^(n+1/2) = v^(n-1/2) + (dt_old + dt)/2 a^n (a half kick at the start).
  const double kick = 0.5 * (last_dt_ + dt);
  double damped = 0.0;
  for (std::size_t i = 0; i < n_owned_; ++i) {
    Vector3 acceleration, angular_acceleration;
    Acceleration(i, &acceleration, &angular_acceleration);
    Eigen::Map<Vector3> v = VectorAt(velocity_, i), spin = VectorAt(spin_, i);
    v += kick * acceleration;
    spin += kick * angular_acceleration;
    ApplyVelocityConditions(i, v, spin);
    damped += damping_ * dt * (mass_[i] * v.squaredNorm() + inertia_[i] * spin.squaredNorm());
  }
  // Drift, and the increments the stress update and the neighbours read.
  for (std::size_t i = 0; i < n_owned_; ++i) {
    const Vector3 step = dt * VectorAt(velocity_, i);
    const Vector3 n = VectorAt(director_, i);
    const Vector3 n_new = Rotate(n, dt * VectorAt(spin_, i));
    VectorAt(position_increment_, i) = step;
    VectorAt(position_, i) += step;
    VectorAt(director_increment_, i) = n_new - n;
    VectorAt(director_, i) = n_new;
  }
  PetscCall(ExchangeKinematics());
  PetscCall(BreakBonds());
  // Stresses and forces at the new configuration; the step's work by the midpoint rule.
  const std::vector<double> internal_old = internal_force_, mode_old = mode_force_,
                            external_old = external_force_;
  PetscCall(UpdateStresses(dt));
  PetscCall(ComputeForces(time_ + dt));
  double work[6] = {0.0, 0.0, 0.0, KineticEnergyAtStepEnd(dt), damped, 0.0};
  const double last_dt_step = dt;
  for (std::size_t i = 0; i < n_owned_; ++i) {
    for (int d = 0; d < 3; ++d) {
      const double dx = position_increment_[3 * i + d], dn = director_increment_[3 * i + d];
      work[0] -= 0.5 * ((internal_old[6 * i + d] + internal_force_[6 * i + d]) * dx +
                        (internal_old[6 * i + 3 + d] + internal_force_[6 * i + 3 + d]) * dn);
      work[1] -= 0.5 * ((mode_old[6 * i + d] + mode_force_[6 * i + d]) * dx +
                        (mode_old[6 * i + 3 + d] + mode_force_[6 * i + 3 + d]) * dn);
      work[2] += point_moment_[3 * i + d] * last_dt_step * spin_[3 * i + d];
      if (!coupling_load_.empty()) {
        // (held over the step: its work is the load times the step's increment)
        work[2] += coupling_load_[6 * i + d] * position_increment_[3 * i + d] +
                   coupling_load_[6 * i + 3 + d] * last_dt_step * spin_[3 * i + d];
      }
      work[2] += 0.5 * ((external_old[6 * i + d] + external_force_[6 * i + d]) * dx +
                        (external_old[6 * i + 3 + d] + external_force_[6 * i + 3 + d]) * dn);
    }
    for (int d = 0; d < 6; ++d)
      if (!std::isfinite(internal_force_[6 * i + d]) || !std::isfinite(mode_force_[6 * i + d]))
        work[5] = std::max(work[5], static_cast<double>(global_index_[i]) + 1.0);
  }
  double bad_local = work[5];
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, work, 5, MPI_DOUBLE, MPI_SUM, comm_));
  double bad = 0.0;
  PetscCallMPI(MPI_Allreduce(&bad_local, &bad, 1, MPI_DOUBLE, MPI_MAX, comm_));
  PetscCheck(bad == 0.0, comm_, PETSC_ERR_NOT_CONVERGED,
             "SPH shell: non-finite force at particle %ld at step %ld, t = %g s (unstable; try a "
             "smaller -sph_shell_dt_safety)",
             static_cast<long>(bad) - 1, steps_ + 1, time_ + dt);
  energies_.internal += work[0];
  energies_.mode_control += work[1];
  energies_.external_work += work[2];
  energies_.kinetic = work[3];
  energies_.damped += work[4];
  time_ += dt;
  last_dt_ = dt;
  ++steps_;
  RecordMonitor();
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::BookCouplingLoadChange() {
  PetscFunctionBeginUser;
  double kinetic = KineticEnergyAtStepEnd(last_dt_);
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &kinetic, 1, MPI_DOUBLE, MPI_SUM, comm_));
  energies_.external_work += kinetic - energies_.kinetic;
  energies_.kinetic = kinetic;
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::Run(double target, long max_steps, bool land_exactly) {
  PetscFunctionBeginUser;
  long taken = 0;
  while (time_ < target && (max_steps < 0 || taken < max_steps)) {
    double dt = dt_;
    if (land_exactly && time_ + dt > target) dt = target - time_;
    if (dt <= 0.0) break;
    PetscCall(Step(dt));
    ++taken;
  }
  PetscFunctionReturn(0);
}

void SphShellSolver::RecordMonitor() {
  double displacement[3] = {0.0, 0.0, 0.0};
  if (monitor_local_ >= 0)
    for (int d = 0; d < 3; ++d)
      displacement[d] = position_[3 * monitor_local_ + d] - reference_[3 * monitor_local_ + d];
  MPI_Bcast(displacement, 3, MPI_DOUBLE, monitor_rank_, comm_);
  monitor_times_.push_back(time_);
  monitor_displacements_.push_back({displacement[0], displacement[1], displacement[2]});
}

PetscErrorCode SphShellSolver::MaxPlasticStrainAndDamage(double* plastic_strain,
                                                         double* damage) const {
  PetscFunctionBeginUser;
  double values[2] = {0.0, 0.0};
  for (const materials::SolidPointState& point : points_) {
    values[0] = std::max(values[0], point.plastic_strain);
    values[1] = std::max(values[1], point.damage);
  }
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, values, 2, MPI_DOUBLE, MPI_MAX, comm_));
  *plastic_strain = values[0];
  *damage = values[1];
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::BrokenBonds(long* count, double* crack_length) const {
  PetscFunctionBeginUser;
  PetscCallMPI(MPI_Allreduce(&broken_bonds_, count, 1, MPI_LONG, MPI_SUM, comm_));
  double length = 0.0;
  for (std::size_t i = 0; i < n_owned_; ++i) {
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t k = neighbour_offsets_[i]; k < neighbour_offsets_[i + 1]; ++k)
      nearest = std::min(nearest, offsets_[k].norm());
    for (std::size_t k = neighbour_offsets_[i]; k < neighbour_offsets_[i + 1]; ++k) {
      const double r = offsets_[k].norm();
      if (!pair_intact_[k] && global_index_[i] < global_index_[neighbours_[k]] && r < 1.2 * nearest)
        length += r;
    }
  }
  PetscCallMPI(MPI_Allreduce(&length, crack_length, 1, MPI_DOUBLE, MPI_SUM, comm_));
  PetscFunctionReturn(0);
}

PetscErrorCode SphShellSolver::Momentum(std::array<double, 3>* momentum) const {
  PetscFunctionBeginUser;
  double sum[3] = {0.0, 0.0, 0.0};
  for (std::size_t i = 0; i < n_owned_; ++i)
    for (int d = 0; d < 3; ++d) sum[d] += mass_[i] * velocity_[3 * i + d];
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, sum, 3, MPI_DOUBLE, MPI_SUM, comm_));
  for (int d = 0; d < 3; ++d) (*momentum)[d] = sum[d];
  PetscFunctionReturn(0);
}

void SphShellSolver::OutputFields(std::vector<double>* position, std::vector<double>* displacement,
                                  std::vector<double>* velocity, std::vector<double>* director,
                                  std::vector<double>* plastic_strain, std::vector<double>* damage,
                                  std::vector<double>* resultants,
                                  std::vector<double>* broken_bonds) const {
  const int n_points = numerics_.n_thickness_points;
  position->assign(position_.begin(), position_.begin() + 3 * n_owned_);
  velocity->assign(velocity_.begin(), velocity_.begin() + 3 * n_owned_);
  director->assign(director_.begin(), director_.begin() + 3 * n_owned_);
  displacement->resize(3 * n_owned_);
  for (std::size_t k = 0; k < 3 * n_owned_; ++k) (*displacement)[k] = position_[k] - reference_[k];
  plastic_strain->assign(n_owned_, 0.0);
  damage->assign(n_owned_, 0.0);
  resultants->assign(6 * n_owned_, 0.0);
  if (broken_bonds) {
    broken_bonds->assign(n_owned_, 0.0);
    for (std::size_t i = 0; i < n_owned_; ++i)
      for (std::size_t k = neighbour_offsets_[i]; k < neighbour_offsets_[i + 1]; ++k)
        (*broken_bonds)[i] += pair_intact_[k] ? 0.0 : 1.0;
  }
  for (std::size_t i = 0; i < n_owned_; ++i) {
    for (int p = 0; p < n_points; ++p) {
      const materials::SolidPointState& point = points_[i * n_points + p];
      (*plastic_strain)[i] = std::max((*plastic_strain)[i], point.plastic_strain);
      (*damage)[i] = std::max((*damage)[i], point.damage);
      const double z = abscissae_[p] * 0.5 * thickness_[i];
      const double w = weights_[p] * 0.5 * thickness_[i];
      for (int c = 0; c < 3; ++c) {
        (*resultants)[6 * i + c] += w * point.stress[c];
        (*resultants)[6 * i + 3 + c] += w * z * point.stress[c];
      }
    }
  }
}

}  // namespace undex::sph_shell
