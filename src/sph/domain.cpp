// The domain module's driver: checks of the box and its boundaries, boundary conditions on owned
// particles (periodic wrap, wall reflection, open-side removal), RCB rebalancing and migration.
#include "sph/domain.hpp"

#include <climits>
#include <cmath>

#include "sph/domain_pack.hpp"
#include "sph/domain_rcb.hpp"

namespace undex::sph {

namespace {

const char* const kAxisNames[3] = {"x", "y", "z"};
const char* const kSideNames[2] = {"lower", "upper"};
constexpr int kAxisTransformBase[3] = {1, 5, 25};

// Frees the domain's duplicated communicator (unless MPI is already finalised).
struct CommFree {
  void operator()(MPI_Comm* comm) const {
    int finalized = 0;
    MPI_Finalized(&finalized);
    if (!finalized && *comm != MPI_COMM_NULL) MPI_Comm_free(comm);
    delete comm;
  }
};

}  // namespace

const char* BoundaryKindName(BoundaryKind kind) {
  switch (kind) {
    case BoundaryKind::kOpen:
      return "open";
    case BoundaryKind::kPeriodic:
      return "periodic";
    case BoundaryKind::kWall:
      return "wall";
    case BoundaryKind::kSymmetry:
      return "symmetry";
  }
  return "unknown";
}

PetscErrorCode Domain::Setup(MPI_Comm comm, const DomainSpec& spec) {
  PetscFunctionBeginUser;
  PetscCheck(spec.dim >= 1 && spec.dim <= 3, comm, PETSC_ERR_USER_INPUT,
             "domain dimension %d is not allowed: must be 1, 2 or 3", spec.dim);
  for (int axis = 0; axis < spec.dim; ++axis) {
    const double lower = spec.lower[axis], upper = spec.upper[axis];
    PetscCheck(std::isfinite(lower) && std::isfinite(upper) && lower < upper, comm,
               PETSC_ERR_USER_INPUT,
               "domain box along %s is [%g, %g]: the lower end must be below the upper end",
               kAxisNames[axis], lower, upper);
    for (int side = 0; side < 2; ++side) {
      const int kind = static_cast<int>(spec.boundary[axis][side]);
      PetscCheck(kind >= 0 && kind <= static_cast<int>(BoundaryKind::kSymmetry), comm,
                 PETSC_ERR_USER_INPUT,
                 "domain boundary at the %s %s side has unknown kind %d: must be open, periodic, "
                 "wall or symmetry",
                 kSideNames[side], kAxisNames[axis], kind);
    }
    const bool lower_periodic = spec.boundary[axis][0] == BoundaryKind::kPeriodic;
    const bool upper_periodic = spec.boundary[axis][1] == BoundaryKind::kPeriodic;
    PetscCheck(lower_periodic == upper_periodic, comm, PETSC_ERR_USER_INPUT,
               "domain boundary along %s is periodic at the %s side only (%s at the %s side): "
               "periodic must be on both sides",
               kAxisNames[axis], kSideNames[lower_periodic ? 0 : 1],
               BoundaryKindName(spec.boundary[axis][lower_periodic ? 1 : 0]),
               kSideNames[lower_periodic ? 1 : 0]);
  }
  if (spec.geometry != Geometry::kPlanar) {
    const bool axisymmetric = spec.geometry == Geometry::kAxisymmetric;
    const int needed_dim = axisymmetric ? 2 : 1;
    const char* name = axisymmetric ? "axisymmetric" : "spherical";
    PetscCheck(spec.dim == needed_dim, comm, PETSC_ERR_USER_INPUT,
               "the %s geometry needs a %dD domain, not %dD", name, needed_dim, spec.dim);
    const BoundaryKind axis_kind = spec.boundary[0][0];
    PetscCheck(spec.lower[0] == 0.0 &&
                   (axis_kind == BoundaryKind::kWall || axis_kind == BoundaryKind::kSymmetry),
               comm, PETSC_ERR_USER_INPUT,
               "the %s geometry needs the domain to start at x = r = 0 with a wall or symmetry "
               "boundary there (got x from %g, %s)",
               name, spec.lower[0], BoundaryKindName(axis_kind));
    // A mirror at r = R would need its images to keep their sources' area masses m / (c r^k),
    // which differ from the images' own: not supported.
    PetscCheck(spec.boundary[0][1] == BoundaryKind::kOpen, comm, PETSC_ERR_USER_INPUT,
               "the %s geometry needs an open boundary at the outer radius x = %g (got %s)", name,
               spec.upper[0], BoundaryKindName(spec.boundary[0][1]));
  }
  comm_ = comm;
  PetscCallMPI(MPI_Comm_rank(comm, &rank_));
  PetscCallMPI(MPI_Comm_size(comm, &n_ranks_));
  spec_ = spec;
  private_comm_.reset();
  if (n_ranks_ > 1) {
    auto* duplicate = new MPI_Comm(MPI_COMM_NULL);
    private_comm_ = std::shared_ptr<MPI_Comm>(duplicate, CommFree{});
    PetscCallMPI(MPI_Comm_dup(comm, duplicate));
  }
  RcbBox box;
  box.lower = spec.lower;
  box.upper = spec.upper;
  rcb_ = std::make_shared<RcbTree>();
  rcb_->Reset(n_ranks_, spec.dim, box, spec.cut_axes);
  cuts_balanced_ = n_ranks_ == 1;
  ghost_plan_.reset();
  UpdateRegion();
  PetscFunctionReturn(0);
}

void Domain::UpdateRegion() {
  region_lower_ = rcb_->LeafBox(rank_).lower;
  region_upper_ = rcb_->LeafBox(rank_).upper;
}

void Domain::RankRegion(int rank, bool unbounded_open_sides, std::array<double, 3>* lower,
                        std::array<double, 3>* upper) const {
  const RcbBox& box = rcb_->LeafBox(rank);
  *lower = box.lower;
  *upper = box.upper;
  if (!unbounded_open_sides) return;
  for (int axis = 0; axis < spec_.dim; ++axis) {
    if (box.outer[axis][0] && spec_.boundary[axis][0] == BoundaryKind::kOpen) {
      (*lower)[axis] = -HUGE_VAL;
    }
    if (box.outer[axis][1] && spec_.boundary[axis][1] == BoundaryKind::kOpen) {
      (*upper)[axis] = HUGE_VAL;
    }
  }
}

int Domain::OwnerOf(double x, double y, double z) const {
  return rcb_->Owner(x, y, z);
}

int Domain::AxisTransform(int transform, int axis) {
  return transform / kAxisTransformBase[axis] % 5;
}

bool Domain::IsTranslation(int transform) {
  for (int axis = 0; axis < 3; ++axis) {
    if (AxisTransform(transform, axis) > 2) return false;
  }
  return true;
}

int Domain::InverseTranslation(int transform) {
  int inverse = 0;
  for (int axis = 0; axis < 3; ++axis) {
    const int code = AxisTransform(transform, axis);
    inverse += kAxisTransformBase[axis] * (code == 1 ? 2 : code == 2 ? 1 : code);
  }
  return inverse;
}

void Domain::ApplyTransform(int transform, Particles* particles, std::size_t index) const {
  TransformGhost(transform, particles, index, 0xFFFu);
}

void Domain::TransformGhost(int transform, Particles* particles, std::size_t index,
                            unsigned components) const {
  std::vector<double>* position[3] = {&particles->x, &particles->y, &particles->z};
  std::vector<double>* velocity[3] = {&particles->vx, &particles->vy, &particles->vz};
  std::vector<double>* acceleration[3] = {&particles->ax, &particles->ay, &particles->az};
  std::vector<double>* normal[3] = {&particles->normal_x, &particles->normal_y,
                                    &particles->normal_z};
  for (int axis = 0; axis < spec_.dim; ++axis) {
    const int code = AxisTransform(transform, axis);
    if (code == 0) continue;
    const bool move_position = (components >> axis) & 1u;
    if (code == 1 || code == 2) {
      const double length = spec_.upper[axis] - spec_.lower[axis];
      if (move_position) (*position[axis])[index] += code == 1 ? length : -length;
      continue;
    }
    const double wall = code == 3 ? spec_.lower[axis] : spec_.upper[axis];
    if (move_position) (*position[axis])[index] = 2.0 * wall - (*position[axis])[index];
    if ((components >> (3 + axis)) & 1u) (*velocity[axis])[index] = -(*velocity[axis])[index];
    if ((components >> (6 + axis)) & 1u) {
      (*acceleration[axis])[index] = -(*acceleration[axis])[index];
    }
    if ((components >> (9 + axis)) & 1u) (*normal[axis])[index] = -(*normal[axis])[index];
  }
}

PetscErrorCode Domain::ApplyBoundaries(Particles* particles, Budget* lost,
                                       long long* first_bad_id) const {
  PetscFunctionBeginUser;
  *first_bad_id = -1;
  std::vector<double>* position[3] = {&particles->x, &particles->y, &particles->z};
  std::vector<double>* velocity[3] = {&particles->vx, &particles->vy, &particles->vz};
  std::vector<double>* acceleration[3] = {&particles->ax, &particles->ay, &particles->az};
  const std::size_t n = particles->n_owned;
  std::vector<std::size_t> kept;
  bool any_removed = false;
  for (std::size_t i = 0; i < n; ++i) {
    bool removed = false;
    for (int axis = 0; axis < spec_.dim && !removed; ++axis) {
      double& coordinate = (*position[axis])[i];
      const double lower = spec_.lower[axis], upper = spec_.upper[axis];
      if (coordinate >= lower && coordinate <= upper &&
          !(coordinate == upper && spec_.boundary[axis][1] == BoundaryKind::kPeriodic)) {
        continue;
      }
      if (!std::isfinite(coordinate)) {
        // Kept as it is; Redistribute reports it on every rank (no rank may leave alone).
        if (*first_bad_id < 0) *first_bad_id = particles->id[i];
        break;
      }
      const double length = upper - lower;
      if (spec_.boundary[axis][0] == BoundaryKind::kPeriodic) {
        coordinate =
            lower + (coordinate - lower) - length * std::floor((coordinate - lower) / length);
        if (coordinate >= upper || coordinate < lower) coordinate = lower;
        continue;
      }
      // Reflect at walls until inside (a fast particle may cross the box more than once).
      for (int bounce = 0; bounce < 64 && !removed; ++bounce) {
        const int side = coordinate < lower ? 0 : coordinate > upper ? 1 : -1;
        if (side < 0) break;
        if (spec_.boundary[axis][side] == BoundaryKind::kOpen) {
          removed = true;
          break;
        }
        coordinate = 2.0 * (side == 0 ? lower : upper) - coordinate;
        (*velocity[axis])[i] = -(*velocity[axis])[i];
        (*acceleration[axis])[i] = -(*acceleration[axis])[i];
      }
      if (!removed) coordinate = std::min(std::max(coordinate, lower), upper);
    }
    if (removed) {
      if (!any_removed) {
        any_removed = true;
        kept.reserve(n);
        for (std::size_t k = 0; k < i; ++k) kept.push_back(k);
      }
      // (an interface particle belongs to its structure, which keeps its mass, momentum and
      // energy: the fluid's budgets never held its own, so its leaving loses nothing)
      if (lost && !particles->is_interface(i)) {
        const double mass = particles->mass[i];
        const double velocity_vector[3] = {particles->vx[i], particles->vy[i], particles->vz[i]};
        double speed_squared = 0.0;
        for (int k = 0; k < 3; ++k) {
          lost->momentum[k] += mass * velocity_vector[k];
          speed_squared += velocity_vector[k] * velocity_vector[k];
        }
        lost->mass += mass;
        lost->kinetic_energy += 0.5 * mass * speed_squared;
        lost->internal_energy += mass * particles->energy[i];
      }
    } else if (any_removed) {
      kept.push_back(i);
    }
  }
  if (any_removed) {
    // In place: kept[k] >= k and increasing, so no value is overwritten before it is read.
    GatherParticles(particles, kept.data(), kept.size(), 0);
    particles->n_owned = kept.size();
    particles->Resize(kept.size());
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Domain::Redistribute(Particles* particles, Budget* lost, bool rebalance) {
  PetscFunctionBeginUser;
  PetscCheck(comm_ != MPI_COMM_NULL, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "Domain::Setup must come before Domain::Redistribute");
  PetscCheck(particles->n_owned <= particles->size(), comm_, PETSC_ERR_ARG_CORRUPT,
             "particles: n_owned = %zu exceeds the particle count %zu", particles->n_owned,
             particles->size());
  particles->ClearGhosts();
  InvalidateGhosts();
  long long bad_id = -1;
  PetscCall(ApplyBoundaries(particles, lost, &bad_id));
  PetscCheck(n_ranks_ > 1 || bad_id < 0, comm_, PETSC_ERR_FP,
             "particle %lld has a non-finite position", bad_id);
  if (n_ranks_ > 1) {
    // Load of each rank under the current cuts, the rebalance flag and the number of ranks with
    // a non-finite position (one allreduce).
    std::vector<long long> local(n_ranks_ + 2, 0), global(n_ranks_ + 2, 0);
    if (cuts_balanced_ && bad_id < 0) {
      for (std::size_t i = 0; i < particles->n_owned; ++i) {
        ++local[rcb_->Owner(particles->x[i], particles->y[i], particles->z[i])];
      }
    }
    local[n_ranks_] = rebalance || !cuts_balanced_;
    local[n_ranks_ + 1] = bad_id >= 0;
    PetscCallMPI(MPI_Allreduce(local.data(), global.data(), n_ranks_ + 2, MPI_LONG_LONG, MPI_SUM,
                               *private_comm_));
    if (global[n_ranks_ + 1] > 0) {
      long long any_bad_id = -1;
      PetscCallMPI(MPI_Allreduce(&bad_id, &any_bad_id, 1, MPI_LONG_LONG, MPI_MAX, *private_comm_));
      SETERRQ(comm_, PETSC_ERR_FP, "particle %lld has a non-finite position", any_bad_id);
    }
    bool recompute = global[n_ranks_] > 0;
    if (!recompute) {
      long long total = 0, largest = 0;
      for (int r = 0; r < n_ranks_; ++r) total += global[r], largest = std::max(largest, global[r]);
      recompute = total > 0 && static_cast<double>(largest) * n_ranks_ >
                                   kImbalanceTolerance * static_cast<double>(total);
    }
    if (recompute) {
      if (rcb_.use_count() > 1) rcb_ = std::make_shared<RcbTree>(*rcb_);  // copies stay intact
      PetscCall(rcb_->Build(*private_comm_, *particles, particles->n_owned));
      cuts_balanced_ = true;
      UpdateRegion();
    }
    PetscCall(Migrate(particles));
  }
  particles->n_owned = particles->size();
  PetscFunctionReturn(0);
}

// Per-call arrays of Migrate, kept between calls so a redistribution allocates nothing new once
// the sizes have settled.
struct Domain::MigrationBuffers {
  std::vector<int> owner, send_count, recv_count, send_bytes, send_displ, recv_bytes, recv_displ;
  std::vector<std::size_t> first, next, leaving, kept;
  std::vector<char> send_buffer, recv_buffer;
};

PetscErrorCode Domain::Migrate(Particles* particles) {
  PetscFunctionBeginUser;
  if (!migration_ || migration_.use_count() > 1) {
    migration_ = std::make_shared<MigrationBuffers>();
  }
  MigrationBuffers& buffers = *migration_;
  const std::size_t n = particles->n_owned;
  std::vector<int>& owner = buffers.owner;
  std::vector<int>& send_count = buffers.send_count;
  std::vector<int>& recv_count = buffers.recv_count;
  owner.resize(n);
  send_count.assign(n_ranks_, 0);
  recv_count.assign(n_ranks_, 0);
  for (std::size_t i = 0; i < n; ++i) {
    owner[i] = rcb_->Owner(particles->x[i], particles->y[i], particles->z[i]);
    ++send_count[owner[i]];
  }
  const std::size_t n_kept = send_count[rank_];
  send_count[rank_] = 0;
  // Leaving particles grouped by destination, each group in the original order.
  std::vector<std::size_t>& first = buffers.first;
  first.assign(n_ranks_ + 1, 0);
  for (int r = 0; r < n_ranks_; ++r) first[r + 1] = first[r] + send_count[r];
  std::vector<std::size_t>& leaving = buffers.leaving;
  std::vector<std::size_t>& kept = buffers.kept;
  leaving.resize(first[n_ranks_]);
  kept.clear();
  buffers.next.assign(first.begin(), first.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    if (owner[i] == rank_) {
      kept.push_back(i);
    } else {
      leaving[buffers.next[owner[i]]++] = i;
    }
  }
  std::vector<int>& send_bytes = buffers.send_bytes;
  std::vector<int>& send_displ = buffers.send_displ;
  std::vector<int>& recv_bytes = buffers.recv_bytes;
  std::vector<int>& recv_displ = buffers.recv_displ;
  send_bytes.resize(n_ranks_), send_displ.resize(n_ranks_);
  recv_bytes.resize(n_ranks_), recv_displ.resize(n_ranks_);
  std::size_t total_send = 0;
  for (int r = 0; r < n_ranks_; ++r) {
    const std::size_t bytes = PackedBytes(*particles, send_count[r]);
    PetscCheck(total_send + bytes < static_cast<std::size_t>(INT_MAX), PETSC_COMM_SELF,
               PETSC_ERR_SUP, "particle migration message exceeds 2 GiB");
    send_bytes[r] = static_cast<int>(bytes);
    send_displ[r] = static_cast<int>(total_send);
    total_send += bytes;
  }
  buffers.send_buffer.resize(total_send);
  for (int r = 0; r < n_ranks_; ++r) {
    PackParticles(*particles, leaving.data() + first[r], send_count[r],
                  buffers.send_buffer.data() + send_displ[r]);
  }
  if (n_kept < n) GatherParticles(particles, kept.data(), kept.size(), 0);
  PetscCallMPI(
      MPI_Alltoall(send_count.data(), 1, MPI_INT, recv_count.data(), 1, MPI_INT, *private_comm_));
  std::size_t total_recv = 0, n_received = 0;
  for (int r = 0; r < n_ranks_; ++r) {
    const std::size_t bytes = PackedBytes(*particles, recv_count[r]);
    PetscCheck(total_recv + bytes < static_cast<std::size_t>(INT_MAX), PETSC_COMM_SELF,
               PETSC_ERR_SUP, "particle migration message exceeds 2 GiB");
    recv_bytes[r] = static_cast<int>(bytes);
    recv_displ[r] = static_cast<int>(total_recv);
    total_recv += bytes;
    n_received += recv_count[r];
  }
  buffers.recv_buffer.resize(total_recv);
  PetscCallMPI(MPI_Alltoallv(buffers.send_buffer.data(), send_bytes.data(), send_displ.data(),
                             MPI_BYTE, buffers.recv_buffer.data(), recv_bytes.data(),
                             recv_displ.data(), MPI_BYTE, *private_comm_));
  particles->Resize(n_kept + n_received);
  std::size_t slot = n_kept;
  for (int r = 0; r < n_ranks_; ++r) {
    UnpackParticles(buffers.recv_buffer.data() + recv_displ[r], recv_count[r], particles, slot);
    slot += recv_count[r];
  }
  particles->n_owned = particles->size();
  PetscFunctionReturn(0);
}

std::vector<double> Domain::SaveState() const {
  std::vector<double> state{1.0, static_cast<double>(n_ranks_), cuts_balanced_ ? 1.0 : 0.0};
  if (rcb_) {
    const std::vector<double> cuts = rcb_->Cuts();
    state.insert(state.end(), cuts.begin(), cuts.end());
  }
  return state;
}

PetscErrorCode Domain::LoadState(const std::vector<double>& state) {
  PetscFunctionBeginUser;
  PetscCheck(rcb_, PETSC_COMM_SELF, PETSC_ERR_ORDER, "Domain::Setup must come before LoadState");
  PetscCheck(state.size() >= 3 && state[0] == 1.0, comm_, PETSC_ERR_FILE_UNEXPECTED,
             "the domain state in the checkpoint is malformed (%zu values)", state.size());
  if (state[1] != n_ranks_) PetscFunctionReturn(0);  // other rank count: recompute the cuts
  const std::vector<double> cuts(state.begin() + 3, state.end());
  if (rcb_.use_count() > 1) rcb_ = std::make_shared<RcbTree>(*rcb_);
  PetscCheck(rcb_->SetCuts(cuts), comm_, PETSC_ERR_FILE_UNEXPECTED,
             "the domain state in the checkpoint does not fit %d ranks", n_ranks_);
  cuts_balanced_ = state[2] != 0.0 || n_ranks_ == 1;
  InvalidateGhosts();
  UpdateRegion();
  PetscFunctionReturn(0);
}

}  // namespace undex::sph
