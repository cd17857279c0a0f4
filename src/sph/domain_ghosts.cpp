// Ghost particles: one mechanism for MPI halos, periodic images and wall/symmetry mirrors. Every
// owned particle is offered to every rank (itself included) under every boundary transform; it is
// sent where the transformed position lies within the ghost width of the rank's region.
#include <cmath>
#include <cstring>

#include "sph/domain.hpp"
#include "sph/domain_pack.hpp"
#include "sph/domain_rcb.hpp"

namespace undex::sph {

namespace {

const char* const kAxisNames[3] = {"x", "y", "z"};
constexpr int kGhostTag = 4242;
constexpr int kReverseTag = 4243;

}  // namespace

// What the last BuildGhosts sent and received, so RefreshGhosts re-sends without searching.
struct Domain::GhostPlan {
  bool valid = false;
  std::size_t n_owned = 0, n_total = 0;
  std::vector<std::vector<std::size_t>> send_index;       // per destination: owned indices
  std::vector<std::vector<std::int32_t>> send_transform;  // per destination: transform codes
  // per destination: the entries m whose transform is a translation (AddGhostsToSources)
  std::vector<std::vector<std::size_t>> translated;
  std::vector<int> send_count, recv_count;            // per rank
  std::vector<std::size_t> recv_first;                // per source: first ghost (from n_owned)
  std::vector<std::int32_t> ghost_transform;          // per ghost
  std::vector<std::size_t> send_offset, recv_offset;  // byte offsets, per rank
  std::vector<char> send_buffer, recv_buffer;
  std::vector<double> reverse_send, reverse_recv;  // AddGhostsToSources
  std::vector<MPI_Request> requests;
  std::vector<std::array<double, 3>> region_lower, region_upper;  // per rank, open sides unbounded
};

void Domain::InvalidateGhosts() {
  if (ghost_plan_.use_count() > 1) {
    ghost_plan_.reset();  // shared with a copy of this Domain: leave the copy's plan alone
  } else if (ghost_plan_) {
    ghost_plan_->valid = false;
  }
}

int Domain::ghost_transform(std::size_t k) const {
  return ghost_plan_->ghost_transform[k];
}

std::vector<GhostKind> Domain::ghost_kinds() const {
  const std::vector<std::int32_t>& transforms = ghost_plan_->ghost_transform;
  std::vector<GhostKind> kinds(transforms.size());
  for (std::size_t k = 0; k < kinds.size(); ++k) {
    const int transform = transforms[k];
    kinds[k] = !IsTranslation(transform)                   ? GhostKind::kMirror
               : transform < InverseTranslation(transform) ? GhostKind::kTranslatedKeepsSelf
                                                           : GhostKind::kTranslated;
  }
  return kinds;
}

PetscErrorCode Domain::BuildGhosts(Particles* particles, double width) {
  PetscFunctionBeginUser;
  PetscCheck(comm_ != MPI_COMM_NULL, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "Domain::Setup must come before Domain::BuildGhosts");
  PetscCheck(std::isfinite(width) && width >= 0.0, comm_, PETSC_ERR_ARG_OUTOFRANGE,
             "ghost width %g is not allowed: must be finite and >= 0", width);
  for (int axis = 0; axis < spec_.dim; ++axis) {
    const double length = spec_.upper[axis] - spec_.lower[axis];
    const bool closed = spec_.boundary[axis][0] != BoundaryKind::kOpen ||
                        spec_.boundary[axis][1] != BoundaryKind::kOpen;
    PetscCheck(!closed || width < length, comm_, PETSC_ERR_USER_INPUT,
               "ghost width (kernel support, -sph_h_factor) %g is not allowed: must be below the "
               "box length %g along %s (%s/%s boundaries%s%s): fewer particles across than the "
               "kernel spans",
               width, length, kAxisNames[axis], BoundaryKindName(spec_.boundary[axis][0]),
               BoundaryKindName(spec_.boundary[axis][1]),
               spec_.box_options.empty() ? "" : "; the box from ", spec_.box_options.c_str());
  }
  // A copied Domain shares the plan until one of them builds: then it gets its own.
  if (!ghost_plan_ || ghost_plan_.use_count() > 1) ghost_plan_ = std::make_shared<GhostPlan>();
  GhostPlan& plan = *ghost_plan_;
  particles->ClearGhosts();
  const std::size_t n_owned = particles->n_owned;

  // Transform options per axis (an inactive axis has the identity only).
  int n_options[3] = {1, 1, 1};
  int option_code[3][5] = {{0}, {0}, {0}};
  for (int axis = 0; axis < spec_.dim; ++axis) {
    if (spec_.boundary[axis][0] == BoundaryKind::kPeriodic) {
      option_code[axis][n_options[axis]++] = 1;
      option_code[axis][n_options[axis]++] = 2;
      continue;
    }
    for (int side = 0; side < 2; ++side) {
      const BoundaryKind kind = spec_.boundary[axis][side];
      if (kind == BoundaryKind::kWall || kind == BoundaryKind::kSymmetry) {
        option_code[axis][n_options[axis]++] = 3 + side;
      }
    }
  }
  plan.region_lower.resize(n_ranks_);
  plan.region_upper.resize(n_ranks_);
  for (int r = 0; r < n_ranks_; ++r) {
    RankRegion(r, true, &plan.region_lower[r], &plan.region_upper[r]);
  }
  plan.send_index.resize(n_ranks_);
  plan.send_transform.resize(n_ranks_);
  for (int r = 0; r < n_ranks_; ++r) {
    plan.send_index[r].clear();
    plan.send_transform[r].clear();
  }

  const double width_squared = width * width;
  const double* position[3] = {particles->x.data(), particles->y.data(), particles->z.data()};
  struct Candidate {
    int code;
    double distance_squared;
  };
  // A particle farther than `width` from every periodic or wall face has no image within
  // `width` of any region (each image lies beyond such a face by the particle's distance to it):
  // only its identity, to other ranks, needs testing.
  double inner_lower[3], inner_upper[3];
  for (int axis = 0; axis < 3; ++axis) {
    inner_lower[axis] = -HUGE_VAL, inner_upper[axis] = HUGE_VAL;
    if (axis >= spec_.dim) continue;
    if (spec_.boundary[axis][0] != BoundaryKind::kOpen) {
      inner_lower[axis] = spec_.lower[axis] + width;
    }
    if (spec_.boundary[axis][1] != BoundaryKind::kOpen) {
      inner_upper[axis] = spec_.upper[axis] - width;
    }
  }
  for (std::size_t i = 0; i < n_owned; ++i) {
    bool interior = true;
    for (int axis = 0; axis < spec_.dim; ++axis) {
      interior = interior && position[axis][i] > inner_lower[axis] &&
                 position[axis][i] < inner_upper[axis];
    }
    if (interior) {
      for (int destination = 0; destination < n_ranks_; ++destination) {
        if (destination == rank_) continue;
        const std::array<double, 3>& lower = plan.region_lower[destination];
        const std::array<double, 3>& upper = plan.region_upper[destination];
        double distance_squared = 0.0;
        for (int axis = 0; axis < spec_.dim; ++axis) {
          const double gap = std::max(
              0.0, std::max(lower[axis] - position[axis][i], position[axis][i] - upper[axis]));
          distance_squared += gap * gap;
        }
        if (distance_squared <= width_squared) {
          plan.send_index[destination].push_back(i);
          plan.send_transform[destination].push_back(0);
        }
      }
      continue;
    }
    for (int destination = 0; destination < n_ranks_; ++destination) {
      const std::array<double, 3>& lower = plan.region_lower[destination];
      const std::array<double, 3>& upper = plan.region_upper[destination];
      Candidate candidates[3][5];
      int n_candidates[3] = {1, 1, 1};
      candidates[1][0] = candidates[2][0] = Candidate{0, 0.0};
      bool reachable = true;
      for (int axis = 0; axis < spec_.dim && reachable; ++axis) {
        const double coordinate = position[axis][i];
        const double length = spec_.upper[axis] - spec_.lower[axis];
        n_candidates[axis] = 0;
        for (int option = 0; option < n_options[axis]; ++option) {
          const int code = option_code[axis][option];
          const double moved = code == 0   ? coordinate
                               : code == 1 ? coordinate + length
                               : code == 2 ? coordinate - length
                               : code == 3 ? 2.0 * spec_.lower[axis] - coordinate
                                           : 2.0 * spec_.upper[axis] - coordinate;
          const double distance = std::max(0.0, std::max(lower[axis] - moved, moved - upper[axis]));
          if (distance * distance <= width_squared) {
            candidates[axis][n_candidates[axis]++] = Candidate{code, distance * distance};
          }
        }
        reachable = n_candidates[axis] > 0;
      }
      if (!reachable) continue;
      for (int a = 0; a < n_candidates[0]; ++a) {
        for (int b = 0; b < n_candidates[1]; ++b) {
          for (int c = 0; c < n_candidates[2]; ++c) {
            const double distance_squared = candidates[0][a].distance_squared +
                                            candidates[1][b].distance_squared +
                                            candidates[2][c].distance_squared;
            if (distance_squared > width_squared) continue;
            const int transform =
                candidates[0][a].code + 5 * candidates[1][b].code + 25 * candidates[2][c].code;
            if (transform == 0 && destination == rank_) continue;
            plan.send_index[destination].push_back(i);
            plan.send_transform[destination].push_back(transform);
          }
        }
      }
    }
  }
  plan.translated.assign(n_ranks_, {});
  for (int r = 0; r < n_ranks_; ++r) {
    for (std::size_t m = 0; m < plan.send_transform[r].size(); ++m) {
      if (IsTranslation(plan.send_transform[r][m])) plan.translated[r].push_back(m);
    }
  }
  PetscCall(ExchangeGhosts(particles, true, kAllFields, 0xFFFu));
  PetscFunctionReturn(0);
}

PetscErrorCode Domain::RefreshGhosts(Particles* particles) {
  PetscFunctionBeginUser;
  PetscCheck(ghost_plan_ && ghost_plan_->valid, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "Domain::RefreshGhosts needs a BuildGhosts after the last Redistribute");
  PetscCheck(
      particles->n_owned == ghost_plan_->n_owned && particles->size() == ghost_plan_->n_total,
      PETSC_COMM_SELF, PETSC_ERR_ARG_WRONGSTATE,
      "Domain::RefreshGhosts: the particles changed since BuildGhosts (%zu owned, %zu in "
      "all; the plan has %zu and %zu)",
      particles->n_owned, particles->size(), ghost_plan_->n_owned, ghost_plan_->n_total);
  PetscCall(ExchangeGhosts(particles, false, kAllFields, 0xFFFu));
  PetscFunctionReturn(0);
}

PetscErrorCode Domain::RefreshGhostFields(Particles* particles,
                                          const std::vector<std::string>& fields) {
  PetscFunctionBeginUser;
  PetscCheck(ghost_plan_ && ghost_plan_->valid, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "Domain::RefreshGhostFields needs a BuildGhosts after the last Redistribute");
  PetscCheck(
      particles->n_owned == ghost_plan_->n_owned && particles->size() == ghost_plan_->n_total,
      PETSC_COMM_SELF, PETSC_ERR_ARG_WRONGSTATE,
      "Domain::RefreshGhostFields: the particles changed since BuildGhosts");
  FieldMask mask = 0;
  for (const std::string& name : fields) {
    const FieldMask bit = FieldBit(*particles, name.c_str());
    PetscCheck(bit != 0, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONG,
               "Domain::RefreshGhostFields: there is no particle field \"%s\"", name.c_str());
    mask |= bit;
  }
  static const char* const kComponents[12] = {"x",  "y",  "z",  "vx",       "vy",       "vz",
                                              "ax", "ay", "az", "normal_x", "normal_y", "normal_z"};
  unsigned components = 0;
  for (int k = 0; k < 12; ++k) {
    if (mask & FieldBit(*particles, kComponents[k])) components |= 1u << k;
  }
  PetscCall(ExchangeGhosts(particles, false, mask, components));
  PetscFunctionReturn(0);
}

PetscErrorCode Domain::ExchangeGhosts(Particles* particles, bool build, std::uint64_t fields,
                                      unsigned components) {
  PetscFunctionBeginUser;
  GhostPlan& plan = *ghost_plan_;
  const std::size_t n_owned = particles->n_owned;
  const bool parallel = n_ranks_ > 1;
  if (build) {
    plan.send_count.assign(n_ranks_, 0);
    plan.recv_count.assign(n_ranks_, 0);
    for (int r = 0; r < n_ranks_; ++r) {
      plan.send_count[r] = static_cast<int>(plan.send_index[r].size());
    }
    if (parallel) {
      PetscCallMPI(MPI_Alltoall(plan.send_count.data(), 1, MPI_INT, plan.recv_count.data(), 1,
                                MPI_INT, *private_comm_));
    } else {
      plan.recv_count[0] = plan.send_count[0];
    }
    plan.recv_first.assign(n_ranks_ + 1, 0);
    for (int r = 0; r < n_ranks_; ++r) {
      plan.recv_first[r + 1] = plan.recv_first[r] + plan.recv_count[r];
    }
    const std::size_t n_ghost = plan.recv_first[n_ranks_];
    particles->Resize(n_owned + n_ghost);
    plan.ghost_transform.resize(n_ghost);
    plan.n_owned = n_owned;
    plan.n_total = n_owned + n_ghost;
    plan.valid = true;
  }

  // Remote messages: particles packed field-major, then (when building) the transform codes.
  if (parallel) {
    auto message_bytes = [&](int count) {
      return PackedBytes(*particles, count, fields) +
             (build ? PaddedBlockBytes(count * sizeof(std::int32_t)) : 0);
    };
    plan.send_offset.assign(n_ranks_ + 1, 0);
    plan.recv_offset.assign(n_ranks_ + 1, 0);
    for (int r = 0; r < n_ranks_; ++r) {
      const bool remote = r != rank_;
      plan.send_offset[r + 1] =
          plan.send_offset[r] + (remote ? message_bytes(plan.send_count[r]) : 0);
      plan.recv_offset[r + 1] =
          plan.recv_offset[r] + (remote ? message_bytes(plan.recv_count[r]) : 0);
    }
    plan.send_buffer.resize(plan.send_offset[n_ranks_]);
    plan.recv_buffer.resize(plan.recv_offset[n_ranks_]);
    plan.requests.clear();
    for (int r = 0; r < n_ranks_; ++r) {
      if (r == rank_ || plan.recv_count[r] == 0) continue;
      plan.requests.emplace_back();
      PetscCallMPI(MPI_Irecv(plan.recv_buffer.data() + plan.recv_offset[r],
                             static_cast<int>(plan.recv_offset[r + 1] - plan.recv_offset[r]),
                             MPI_BYTE, r, kGhostTag, *private_comm_, &plan.requests.back()));
    }
    for (int r = 0; r < n_ranks_; ++r) {
      if (r == rank_ || plan.send_count[r] == 0) continue;
      char* message = plan.send_buffer.data() + plan.send_offset[r];
      PackParticles(*particles, plan.send_index[r].data(), plan.send_count[r], message, fields);
      if (build) {
        std::memcpy(message + PackedBytes(*particles, plan.send_count[r], fields),
                    plan.send_transform[r].data(), plan.send_count[r] * sizeof(std::int32_t));
      }
      plan.requests.emplace_back();
      PetscCallMPI(MPI_Isend(message,
                             static_cast<int>(plan.send_offset[r + 1] - plan.send_offset[r]),
                             MPI_BYTE, r, kGhostTag, *private_comm_, &plan.requests.back()));
    }
  }
  // Own images (periodic, mirrors) are copied directly, while messages are in flight.
  GatherParticles(particles, plan.send_index[rank_].data(), plan.send_index[rank_].size(),
                  n_owned + plan.recv_first[rank_], fields);
  if (build && !plan.send_transform[rank_].empty()) {
    std::memcpy(plan.ghost_transform.data() + plan.recv_first[rank_],
                plan.send_transform[rank_].data(),
                plan.send_transform[rank_].size() * sizeof(std::int32_t));
  }
  if (parallel) {
    PetscCallMPI(MPI_Waitall(static_cast<int>(plan.requests.size()), plan.requests.data(),
                             MPI_STATUSES_IGNORE));
    for (int r = 0; r < n_ranks_; ++r) {
      if (r == rank_ || plan.recv_count[r] == 0) continue;
      const char* message = plan.recv_buffer.data() + plan.recv_offset[r];
      UnpackParticles(message, plan.recv_count[r], particles, n_owned + plan.recv_first[r], fields);
      if (build) {
        std::memcpy(plan.ghost_transform.data() + plan.recv_first[r],
                    message + PackedBytes(*particles, plan.recv_count[r], fields),
                    plan.recv_count[r] * sizeof(std::int32_t));
      }
    }
  }
  const std::size_t n_ghost = plan.ghost_transform.size();
  if (components != 0) {
    for (std::size_t k = 0; k < n_ghost; ++k) {
      if (plan.ghost_transform[k] != 0) {
        TransformGhost(plan.ghost_transform[k], particles, n_owned + k, components);
      }
    }
  }
  PetscFunctionReturn(0);
}

PetscErrorCode Domain::AddGhostsToSources(const std::vector<std::vector<double>*>& sums,
                                          const std::vector<std::vector<double>*>& maxima) {
  PetscFunctionBeginUser;
  PetscCheck(ghost_plan_ && ghost_plan_->valid, PETSC_COMM_SELF, PETSC_ERR_ORDER,
             "Domain::AddGhostsToSources needs a BuildGhosts after the last Redistribute");
  GhostPlan& plan = *ghost_plan_;
  std::vector<std::vector<double>*> fields(sums);
  fields.insert(fields.end(), maxima.begin(), maxima.end());
  const std::size_t n_fields = fields.size(), n_sums = sums.size();
  for (const std::vector<double>* field : fields) {
    PetscCheck(field->size() >= plan.n_total, PETSC_COMM_SELF, PETSC_ERR_ARG_SIZ,
               "Domain::AddGhostsToSources: an array of %zu entries for %zu particles",
               field->size(), plan.n_total);
  }
  const std::size_t n_owned = plan.n_owned;
  // Remote ghosts go back to their ranks: the entries of the ghosts from rank r, in ghost order.
  std::vector<std::size_t> recv_first(n_ranks_ + 1, 0);  // per rank, in reverse_recv
  if (n_ranks_ > 1) {
    std::vector<std::size_t> send_first(n_ranks_ + 1, 0);
    for (int r = 0; r < n_ranks_; ++r) {
      const bool remote = r != rank_;
      send_first[r + 1] = send_first[r] + (remote ? plan.recv_count[r] * n_fields : 0);
      recv_first[r + 1] = recv_first[r] + (remote ? plan.send_count[r] * n_fields : 0);
    }
    plan.reverse_send.resize(send_first[n_ranks_]);
    plan.reverse_recv.resize(recv_first[n_ranks_]);
    plan.requests.clear();
    for (int r = 0; r < n_ranks_; ++r) {
      if (r == rank_ || plan.send_count[r] == 0) continue;
      plan.requests.emplace_back();
      PetscCallMPI(MPI_Irecv(plan.reverse_recv.data() + recv_first[r],
                             static_cast<int>(recv_first[r + 1] - recv_first[r]), MPI_DOUBLE, r,
                             kReverseTag, *private_comm_, &plan.requests.back()));
    }
    for (int r = 0; r < n_ranks_; ++r) {
      if (r == rank_ || plan.recv_count[r] == 0) continue;
      double* message = plan.reverse_send.data() + send_first[r];
      for (int m = 0; m < plan.recv_count[r]; ++m) {
        const std::size_t ghost = n_owned + plan.recv_first[r] + static_cast<std::size_t>(m);
        for (std::size_t f = 0; f < n_fields; ++f) message[m * n_fields + f] = (*fields[f])[ghost];
      }
      plan.requests.emplace_back();
      PetscCallMPI(MPI_Isend(message, static_cast<int>(send_first[r + 1] - send_first[r]),
                             MPI_DOUBLE, r, kReverseTag, *private_comm_, &plan.requests.back()));
    }
    PetscCallMPI(MPI_Waitall(static_cast<int>(plan.requests.size()), plan.requests.data(),
                             MPI_STATUSES_IGNORE));
  }
  // Every source adds its ghosts' entries destination by destination, own images in their place.
  std::vector<double> values(n_fields);
  for (int d = 0; d < n_ranks_; ++d) {
    const std::vector<std::size_t>& sources = plan.send_index[d];
    for (const std::size_t m : plan.translated[d]) {
      if (d == rank_) {
        const std::size_t ghost = n_owned + plan.recv_first[rank_] + m;
        for (std::size_t f = 0; f < n_fields; ++f) values[f] = (*fields[f])[ghost];
      } else {
        const double* message = plan.reverse_recv.data() + recv_first[d];
        for (std::size_t f = 0; f < n_fields; ++f) values[f] = message[m * n_fields + f];
      }
      const std::size_t source = sources[m];
      for (std::size_t f = 0; f < n_sums; ++f) (*fields[f])[source] += values[f];
      for (std::size_t f = n_sums; f < n_fields; ++f) {
        double& target = (*fields[f])[source];
        target = values[f] > target ? values[f] : target;
      }
    }
  }
  PetscFunctionReturn(0);
}

}  // namespace undex::sph
