// Cell-grid neighbour search for SPH with variable smoothing length: a pair (i, j) is listed when
// r_ij < radius_factor * hbar_ij, hbar_ij = (h_i + h_j) / 2 (radius_factor = 2 + Verlet skin).
// Lists are CSR (offsets + indices) over the owned particles; the half list holds each owned-owned
// pair once (j > i) and each owned-ghost pair once.
#pragma once
#include <cstdint>
#include <vector>

#include "sph/domain.hpp"
#include "sph/kernels.hpp"
#include "sph/particles.hpp"

namespace undex::sph {

struct NeighbourList {
  bool half = true;
  std::vector<std::int64_t>
      offsets;  // n_owned + 1 entries; neighbours of i in [offsets[i], offsets[i+1])
  std::vector<std::int32_t> indices;  // neighbour indices into the particle arrays (owned or ghost)
  std::size_t n_owned() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::int64_t n_pairs() const { return offsets.empty() ? 0 : offsets.back(); }
};

// Uniform cell grid over a set of points (the bounding box of all particles, owned and ghost).
struct CellGrid {
  int dim = 3;
  double cell_size = 1.0;
  double origin[3] = {0, 0, 0};
  std::int64_t n_cells[3] = {1, 1, 1};
  std::vector<std::int64_t> cell_start;  // CSR: particles of cell c are order[cell_start[c]..]
  std::vector<std::int32_t> order;       // particle indices sorted by cell (stable in index)

  std::int64_t CellCoordinate(double coordinate, int axis) const;
  std::int64_t CellIndex(double x, double y, double z) const;
};

// Builds the grid over all particles (owned and ghost) with cells at least `cell_size` wide
// (enlarged if the box would need more than a few cells per particle). Not collective.
void BuildCellGrid(const Particles& particles, double cell_size, CellGrid* grid);

// Builds the neighbour list of the owned particles (see the file comment). Not collective.
void BuildNeighbourList(const Particles& particles, double radius_factor, bool half,
                        NeighbourList* list);

// Leaves each pair of a translated ghost in one row of a half list only. A translated copy g of
// particle k pairs i with k, and k's row (on this rank or on k's) then also holds the copy of i
// (the same pair, the same distance up to round-off): of the two, the row of the lower id keeps
// it; a particle paired with its own image keeps the pair with the translation that sorts first
// (T < T^-1). The j-side sums of the pair loops in the ghost entries must then go back to the
// sources (Domain::AddGhostsToSources). Pairs with mirror ghosts stay in every row (a mirror
// image stands for the wall, which returns nothing). ghost_kind[k]: ghost n_owned + k
// (Domain::ghost_kinds). Not collective; the rows keep their order.
void ListTranslatedPairsOnce(const Particles& particles, const std::vector<GhostKind>& ghost_kind,
                             NeighbourList* list);

// The entries of `list` with r_ij < radius_factor * hbar_ij now (radius_factor = kKernelSupport:
// the pairs that interact), in the same order, into `active`: between rebuilds the pair loops
// then skip the Verlet-skin candidates instead of computing and discarding them. Not collective.
void CompactNeighbourList(const Particles& particles, const NeighbourList& list,
                          double radius_factor, NeighbourList* active);
inline void CompactNeighbourList(const Particles& particles, const NeighbourList& list,
                                 NeighbourList* active) {
  CompactNeighbourList(particles, list, kKernelSupport, active);
}

// A permutation of the owned particles that sorts them by cell of a grid with cells of
// `cell_size` (ties by id): deterministic for a given set of particles, whatever their order.
std::vector<std::int32_t> CellSortedOrder(const Particles& particles, double cell_size);

// Reorders the owned particles by `order` (order[k] = old index of new particle k); ghosts are
// dropped.
void PermuteOwned(Particles* particles, const std::vector<std::int32_t>& order);

}  // namespace undex::sph
