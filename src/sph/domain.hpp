// Where particles live: the global box and its boundary conditions, the recursive-coordinate-
// bisection decomposition over MPI ranks, migration of particles between ranks, and the ghost
// particles (halo copies, periodic images, wall mirrors) every rank needs within the kernel
// support. In serial the same code runs with one rank, so periodic and wall ghosts are made by
// the same mechanism as halos.
#pragma once
#include <petscsys.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sph/budget.hpp"
#include "sph/particles.hpp"

namespace undex::sph {

enum class BoundaryKind : int {
  kOpen = 0,  // particles that leave are removed and counted in the lost budget
  kPeriodic,  // both sides of the axis must be periodic
  kWall,      // reflecting (free-slip) wall: mirror ghosts with the normal velocity reversed
  kSymmetry,  // symmetry plane: the same mirror ghosts as a wall
};

const char* BoundaryKindName(BoundaryKind kind);

struct DomainSpec {
  int dim = 3;
  // Axisymmetric needs dim 2 and spherical dim 1, each with x >= 0, a wall or symmetry
  // boundary at x = 0 (the axis or the centre: the mirror ghosts there close the pair sums) and
  // an open boundary at the outer radius.
  Geometry geometry = Geometry::kPlanar;
  std::array<double, 3> lower{0, 0, 0}, upper{1, 1, 1};
  // boundary[axis][0] at lower[axis], boundary[axis][1] at upper[axis]
  std::array<std::array<BoundaryKind, 2>, 3> boundary{};
  // The axes the recursive bisection may cut (the longest allowed one at each level): a scene
  // whose structure lies across an axis keeps that axis uncut, so the structure's wall work
  // is shared by the ranks (plate_charge: x and y).
  std::array<bool, 3> cut_axes{true, true, true};
  // The scene's options that set the box and its particle count, for messages (e.g. "-box_n,
  // -box_length"); empty: none named.
  std::string box_options;
};

// What a ghost is to ListTranslatedPairsOnce (neighbour_list.hpp): a mirror image (wall,
// symmetry), or a translated copy of its source (a halo copy from another rank, or a periodic
// image) by a translation T, kTranslatedKeepsSelf where T sorts before its inverse.
enum class GhostKind : std::int8_t { kMirror = 0, kTranslated = 1, kTranslatedKeepsSelf = 2 };

class RcbTree;

class Domain {
 public:
  // Collective on comm. Checks the spec (dim 1..3; on each active axis lower < upper and periodic
  // on both sides or neither); an error is one line naming the axis and what is wrong. Unused
  // axes of a lower-dimensional scene are ignored.
  PetscErrorCode Setup(MPI_Comm comm, const DomainSpec& spec);

  // Collective. Drops ghosts, wraps periodic coordinates, reflects particles that crossed a wall,
  // removes particles outside open boundaries (adding them to *lost), recomputes the RCB cuts
  // when `rebalance` (or when the load imbalance exceeds the tolerance), and migrates every
  // particle to the rank owning its position. Afterwards n_owned == size(). Deterministic for a
  // given state and number of ranks (checkpoint/restart relies on it): particles that stay keep
  // their order, arrivals are appended by source rank. A non-finite position is an error on
  // every rank. `lost` may be null; it receives this rank's share only.
  PetscErrorCode Redistribute(Particles* particles, Budget* lost, bool rebalance);

  // Collective. Appends ghosts: every particle (owned by any rank, or a periodic/mirror image of
  // one) within `width` of this rank's region that is not owned here. Remembers the ghost list
  // (source rank, source index, transform) for RefreshGhosts.
  PetscErrorCode BuildGhosts(Particles* particles, double width);

  // Collective. Re-copies all fields of the existing ghosts from their sources (same list as the
  // last BuildGhosts), applying the same transform. Used between rebuilds (Verlet skin): owned
  // particles may change values and positions, not their number or order.
  PetscErrorCode RefreshGhosts(Particles* particles);

  // Collective. RefreshGhosts for the named fields only (e.g. {"density", "pressure",
  // "sound_speed"} after a summation-density pass): less to pack and send. Position, velocity and
  // acceleration components among them get the ghost's transform. An unknown name is an error.
  PetscErrorCode RefreshGhostFields(Particles* particles, const std::vector<std::string>& fields);

  // Collective. The reverse of RefreshGhosts for the pair sums of a list that holds a pair with a
  // translated ghost on one side only (FluidSolver, ListTranslatedPairsOnce): the entries of every
  // translated ghost (a halo copy or a periodic image; mirror ghosts are left out) in `sums` are
  // added to its source's, and in `maxima` the source takes the larger. A source receives its
  // ghosts' entries in a fixed order (by destination rank, then as sent), so the result does not
  // depend on message timing. Every array must hold the owned particles and the ghosts.
  PetscErrorCode AddGhostsToSources(const std::vector<std::vector<double>*>& sums,
                                    const std::vector<std::vector<double>*>& maxima);
  // The kind of every ghost of the last BuildGhosts (entry k: ghost n_owned + k).
  std::vector<GhostKind> ghost_kinds() const;
  // Whether a transform is a translation (periodic shifts only, or the identity of a halo copy),
  // and the code of its inverse (each shift reversed).
  static bool IsTranslation(int transform);
  static int InverseTranslation(int transform);

  // This rank's region (RCB leaf box, inside the global box; the outermost leaves reach the
  // global box's faces) and the global box.
  const std::array<double, 3>& region_lower() const { return region_lower_; }
  const std::array<double, 3>& region_upper() const { return region_upper_; }
  const DomainSpec& spec() const { return spec_; }
  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int n_ranks() const { return n_ranks_; }

  // Not collective. The region of any rank. With `unbounded_open_sides`, faces on an open side of
  // the global box are moved to -/+infinity: that is the region used for ownership and ghosts
  // (particles may sit outside an open side between redistributions).
  void RankRegion(int rank, bool unbounded_open_sides, std::array<double, 3>* lower,
                  std::array<double, 3>* upper) const;
  // Not collective. The rank that owns a position (after wrapping/reflection into the box).
  int OwnerOf(double x, double y, double z) const;
  // Ghosts made by the last BuildGhosts: the transform that made ghost g = n_owned + k is
  // ghost_transform(k); see AxisTransform for its meaning.
  int ghost_transform(std::size_t k) const;
  // Transforms are encoded per active axis as code[axis] in {0 identity, 1 shift +L, 2 shift -L,
  // 3 mirror at lower, 4 mirror at upper}, combined as code[0] + 5 code[1] + 25 code[2].
  static int AxisTransform(int transform, int axis);

  // Applies transform `transform` to one particle in place: positions shift/mirror; under a
  // mirror the normal components of velocity, acceleration and the wall normal change sign. Not
  // collective.
  void ApplyTransform(int transform, Particles* particles, std::size_t index) const;

  // Tolerance on max/mean owned count above which Redistribute recomputes the cuts.
  static constexpr double kImbalanceTolerance = 1.1;

  // RCB state, for checkpoints (restart reproduces the same decomposition). LoadState with a
  // state from another rank count is ignored (the next Redistribute recomputes the cuts).
  std::vector<double> SaveState() const;
  PetscErrorCode LoadState(const std::vector<double>& state);

 private:
  void UpdateRegion();
  // Sets *first_bad_id to the id of a particle with a non-finite position (-1: none).
  PetscErrorCode ApplyBoundaries(Particles* particles, Budget* lost, long long* first_bad_id) const;
  PetscErrorCode Migrate(Particles* particles);
  // fields: a FieldMask (domain_pack.hpp); components: bits of x,y,z (0-2), vx,vy,vz (3-5),
  // ax,ay,az (6-8) and normal_x,y,z (9-11) that the transforms touch.
  PetscErrorCode ExchangeGhosts(Particles* particles, bool build, std::uint64_t fields,
                                unsigned components);
  void TransformGhost(int transform, Particles* particles, std::size_t index,
                      unsigned components) const;
  void InvalidateGhosts();

  MPI_Comm comm_ = MPI_COMM_NULL;
  int rank_ = 0, n_ranks_ = 1;
  DomainSpec spec_;
  std::array<double, 3> region_lower_{}, region_upper_{};
  // Implementation state (RCB tree, ghost send/receive lists) is the domain module's own.
  struct GhostPlan;
  std::shared_ptr<GhostPlan> ghost_plan_;
  std::shared_ptr<RcbTree> rcb_;
  struct MigrationBuffers;
  std::shared_ptr<MigrationBuffers> migration_;
  std::shared_ptr<MPI_Comm> private_comm_;  // duplicate of comm_ for the domain's own messages
  bool cuts_balanced_ = false;              // false until the first Build or LoadState
};

}  // namespace undex::sph
