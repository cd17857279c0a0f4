// Cell-grid neighbour search and cell ordering; see neighbour_list.hpp.
#include "sph/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#if defined(__AVX512F__) && defined(__AVX512VL__)
#include <immintrin.h>
#endif

#include "sph/kernels.hpp"

namespace undex::sph {

std::int64_t CellGrid::CellCoordinate(double coordinate, int axis) const {
  const auto cell = static_cast<std::int64_t>(std::floor((coordinate - origin[axis]) / cell_size));
  return std::clamp<std::int64_t>(cell, 0, n_cells[axis] - 1);
}

std::int64_t CellGrid::CellIndex(double x, double y, double z) const {
  std::int64_t index = CellCoordinate(x, 0);
  if (dim > 1) index += n_cells[0] * CellCoordinate(y, 1);
  if (dim > 2) index += n_cells[0] * n_cells[1] * CellCoordinate(z, 2);
  return index;
}

void BuildCellGrid(const Particles& particles, double cell_size, CellGrid* grid) {
  const std::size_t n = particles.size();
  const double* coordinates[3] = {particles.x.data(), particles.y.data(), particles.z.data()};
  grid->dim = particles.dim;
  double lower[3] = {0, 0, 0}, upper[3] = {0, 0, 0};
  for (int axis = 0; axis < grid->dim; ++axis) {
    lower[axis] = n ? coordinates[axis][0] : 0.0;
    upper[axis] = lower[axis];
    for (std::size_t i = 0; i < n; ++i) {
      lower[axis] = std::min(lower[axis], coordinates[axis][i]);
      upper[axis] = std::max(upper[axis], coordinates[axis][i]);
    }
  }
  // Cap the number of cells at a few per particle (particles far apart, e.g. blown off through
  // an open boundary, must not make the grid huge).
  const double max_cells = 4.0 * static_cast<double>(n) + 64.0;
  double size = cell_size > 0.0 ? cell_size : 1.0;
  for (;;) {
    double total = 1.0;
    for (int axis = 0; axis < grid->dim; ++axis) {
      total *= std::floor((upper[axis] - lower[axis]) / size) + 1.0;
    }
    if (total <= max_cells) break;
    size *= 1.5;
  }
  grid->cell_size = size;
  std::int64_t total_cells = 1;
  for (int axis = 0; axis < 3; ++axis) {
    grid->origin[axis] = lower[axis];
    grid->n_cells[axis] =
        axis < grid->dim
            ? static_cast<std::int64_t>(std::floor((upper[axis] - lower[axis]) / size)) + 1
            : 1;
    total_cells *= grid->n_cells[axis];
  }
  std::vector<std::int64_t> cell_of(n);
  grid->cell_start.assign(total_cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of[i] = grid->CellIndex(particles.x[i], particles.y[i], particles.z[i]);
    ++grid->cell_start[cell_of[i] + 1];
  }
  for (std::int64_t c = 0; c < total_cells; ++c) grid->cell_start[c + 1] += grid->cell_start[c];
  grid->order.resize(n);
  std::vector<std::int64_t> fill(grid->cell_start.begin(), grid->cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
    grid->order[fill[cell_of[i]]++] = static_cast<std::int32_t>(i);
}

void BuildNeighbourList(const Particles& particles, double radius_factor, bool half,
                        NeighbourList* list) {
  const std::size_t n_owned = particles.n_owned, n = particles.size();
  const double* x = particles.x.data();
  const double* y = particles.y.data();
  const double* z = particles.z.data();
  const double* h = particles.smoothing_length.data();
  const int dim = particles.dim;
  // Cells of the mean support: a particle with a larger h searches more cells. Each unordered
  // pair is found once, from the side with the larger h (ties: from the lower index), since
  // r < radius_factor * hbar implies r < radius_factor * max(h_i, h_j).
  double h_sum = 0.0;
  for (std::size_t i = 0; i < n; ++i) h_sum += h[i];
  // Cells of half the mean support (a mean-h particle searches +-2 cells: 5^d half-width cells
  // cover less volume than 3^d full-width ones).
  CellGrid grid;
  BuildCellGrid(particles, 0.5 * radius_factor * (n ? h_sum / n : 1.0), &grid);
  // Copies in cell order, so the inner loop reads memory contiguously.
  std::vector<double> cell_x(n), cell_y(n), cell_z(n), cell_h(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::int32_t j = grid.order[k];
    cell_x[k] = x[j], cell_y[k] = y[j], cell_z[k] = z[j], cell_h[k] = h[j];
  }
  const double half_factor = 0.5 * radius_factor;
  std::vector<std::int32_t> first, second;  // found pairs (first < second)
  first.reserve(n * 30);
  second.reserve(n * 30);
  for (std::size_t i = 0; i < n; ++i) {
    const double position[3] = {x[i], y[i], z[i]};
    const double hi = h[i], reach = radius_factor * hi;
    std::int64_t low[3] = {0, 0, 0}, high[3] = {0, 0, 0};
    for (int axis = 0; axis < dim; ++axis) {
      low[axis] = grid.CellCoordinate(position[axis] - reach, axis);
      high[axis] = grid.CellCoordinate(position[axis] + reach, axis);
    }
    const auto self = static_cast<std::int32_t>(i);
    const bool self_is_ghost = i >= n_owned;
    for (std::int64_t cz = low[2]; cz <= high[2]; ++cz) {
      for (std::int64_t cy = low[1]; cy <= high[1]; ++cy) {
        const std::int64_t row = grid.n_cells[0] * (cy + grid.n_cells[1] * cz);
        // Cells cx = low..high of one row are contiguous in the cell order.
        const std::int64_t begin = grid.cell_start[row + low[0]];
        const std::int64_t end = grid.cell_start[row + high[0] + 1];
        for (std::int64_t k = begin; k < end; ++k) {
          const double hj = cell_h[k];
          if (hj > hi) continue;
          const double dx = position[0] - cell_x[k], dy = position[1] - cell_y[k],
                       dz = position[2] - cell_z[k];
          const double radius = half_factor * (hi + hj);
          if (dx * dx + dy * dy + dz * dz >= radius * radius) continue;
          const std::int32_t j = grid.order[k];
          if ((hj == hi && j <= self) ||
              (self_is_ghost && static_cast<std::size_t>(j) >= n_owned)) {
            continue;  // found from the other side, itself, or a ghost-ghost pair
          }
          first.push_back(std::min(self, j));
          second.push_back(std::max(self, j));
        }
      }
    }
  }
  // CSR by counting: the half list holds (first, second) in first's row; the full list also
  // (second, first) in second's row when second is owned.
  list->half = half;
  list->offsets.assign(n_owned + 1, 0);
  const std::size_t n_found = first.size();
  for (std::size_t k = 0; k < n_found; ++k) {
    ++list->offsets[first[k] + 1];
    if (!half && static_cast<std::size_t>(second[k]) < n_owned) ++list->offsets[second[k] + 1];
  }
  for (std::size_t i = 0; i < n_owned; ++i) list->offsets[i + 1] += list->offsets[i];
  list->indices.resize(list->offsets[n_owned]);
  std::vector<std::int64_t> fill(list->offsets.begin(), list->offsets.end() - 1);
  for (std::size_t k = 0; k < n_found; ++k) {
    list->indices[fill[first[k]]++] = second[k];
    if (!half && static_cast<std::size_t>(second[k]) < n_owned) {
      list->indices[fill[second[k]]++] = first[k];
    }
  }
  // Each row in increasing neighbour index: a deterministic order that walks memory forwards.
  for (std::size_t i = 0; i < n_owned; ++i) {
    std::sort(list->indices.begin() + list->offsets[i],
              list->indices.begin() + list->offsets[i + 1]);
  }
}

void ListTranslatedPairsOnce(const Particles& particles, const std::vector<GhostKind>& ghost_kind,
                             NeighbourList* list) {
  const std::size_t n_owned = list->n_owned();
  const std::int64_t* id = particles.id.data();
  std::int64_t n_kept = 0, k = 0;
  for (std::size_t i = 0; i < n_owned; ++i) {
    const std::int64_t end = list->offsets[i + 1];
    for (; k < end; ++k) {
      const std::int32_t j = list->indices[k];
      bool keep = static_cast<std::size_t>(j) < n_owned;
      if (!keep) {
        const GhostKind kind = ghost_kind[static_cast<std::size_t>(j) - n_owned];
        keep = kind == GhostKind::kMirror || id[i] < id[j] ||
               (id[i] == id[j] && kind == GhostKind::kTranslatedKeepsSelf);
      }
      list->indices[n_kept] = j;
      n_kept += keep ? 1 : 0;
    }
    list->offsets[i + 1] = n_kept;
  }
  list->indices.resize(static_cast<std::size_t>(n_kept));
}

void CompactNeighbourList(const Particles& particles, const NeighbourList& list,
                          double radius_factor, NeighbourList* active) {
  const double* __restrict x = particles.x.data();
  const double* __restrict y = particles.y.data();
  const double* __restrict z = particles.z.data();
  const double* __restrict h = particles.smoothing_length.data();
  const std::size_t n_owned = list.n_owned();
  // r^2 < radius^2 hbar^2, evaluated as the pair loops do (pairs at the edge of the support
  // contribute zero there anyway).
  const double support2 = radius_factor * radius_factor;
  active->half = list.half;
  active->offsets.resize(n_owned + 1);
  active->indices.resize(list.indices.size() + 8);  // + 8: full-width stores at the end
  const std::int32_t* __restrict in = list.indices.data();
  std::int32_t* __restrict out = active->indices.data();
  std::int64_t n_kept = 0;
  active->offsets[0] = 0;
  for (std::size_t i = 0; i < n_owned; ++i) {
    const double xi = x[i], yi = y[i], zi = z[i], hi = h[i];
    std::int64_t k = list.offsets[i];
    const std::int64_t end = list.offsets[i + 1];
#if defined(__AVX512F__) && defined(__AVX512VL__)
    // Eight candidates at a time: gather, compare, compress-store the kept indices.
    const __m512d xi_v = _mm512_set1_pd(xi), yi_v = _mm512_set1_pd(yi), zi_v = _mm512_set1_pd(zi);
    const __m512d hi_v = _mm512_set1_pd(hi), support2_v = _mm512_set1_pd(support2);
    const __m512d half = _mm512_set1_pd(0.5);
    for (; k < end; k += 8) {
      const std::int64_t remaining = end - k;
      const __mmask8 lanes = remaining >= 8 ? 0xFF : static_cast<__mmask8>((1u << remaining) - 1u);
      const __m256i j = _mm256_maskz_loadu_epi32(lanes, in + k);
      const __m512d zero = _mm512_setzero_pd();
      const __m512d dx = _mm512_sub_pd(xi_v, _mm512_mask_i32gather_pd(zero, lanes, j, x, 8));
      const __m512d dy = _mm512_sub_pd(yi_v, _mm512_mask_i32gather_pd(zero, lanes, j, y, 8));
      const __m512d dz = _mm512_sub_pd(zi_v, _mm512_mask_i32gather_pd(zero, lanes, j, z, 8));
      const __m512d hbar =
          _mm512_mul_pd(half, _mm512_add_pd(hi_v, _mm512_mask_i32gather_pd(zero, lanes, j, h, 8)));
      const __m512d r2 = _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
      const __m512d limit = _mm512_mul_pd(_mm512_mul_pd(support2_v, hbar), hbar);
      const __mmask8 keep = _mm512_mask_cmp_pd_mask(lanes, r2, limit, _CMP_LT_OQ);
      // Compress in a register and store all eight lanes (the buffer has room): the stores of
      // the next chunk overwrite the unused tail.
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + n_kept),
                          _mm256_maskz_compress_epi32(keep, j));
      n_kept += __builtin_popcount(static_cast<unsigned>(keep));
    }
#else
    for (; k < end; ++k) {
      const std::int32_t j = in[k];
      const double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
      const double hbar = 0.5 * (hi + h[j]);
      out[n_kept] = j;  // written always, kept when inside (no branch)
      n_kept += (dx * dx + dy * dy + dz * dz < support2 * hbar * hbar) ? 1 : 0;
    }
#endif
    active->offsets[i + 1] = n_kept;
  }
  active->indices.resize(n_kept);
}

std::vector<std::int32_t> CellSortedOrder(const Particles& particles, double cell_size) {
  Particles owned_view;  // grid over the owned particles only
  owned_view.dim = particles.dim;
  owned_view.x.assign(particles.x.begin(), particles.x.begin() + particles.n_owned);
  owned_view.y.assign(particles.y.begin(), particles.y.begin() + particles.n_owned);
  owned_view.z.assign(particles.z.begin(), particles.z.begin() + particles.n_owned);
  owned_view.n_owned = particles.n_owned;
  CellGrid grid;
  BuildCellGrid(owned_view, cell_size, &grid);
  std::vector<std::int64_t> cell(particles.n_owned);
  for (std::size_t i = 0; i < particles.n_owned; ++i) {
    cell[i] = grid.CellIndex(particles.x[i], particles.y[i], particles.z[i]);
  }
  std::vector<std::int32_t> order(particles.n_owned);
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
    return cell[a] != cell[b] ? cell[a] < cell[b] : particles.id[a] < particles.id[b];
  });
  return order;
}

void PermuteOwned(Particles* particles, const std::vector<std::int32_t>& order) {
  particles->ClearGhosts();
  particles->ForEachField([&order](const char*, auto& field) {
    auto permuted = field;
    for (std::size_t k = 0; k < order.size(); ++k) permuted[k] = field[order[k]];
    field.swap(permuted);
  });
}

}  // namespace undex::sph
