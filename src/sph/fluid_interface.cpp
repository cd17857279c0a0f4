// The fluid solver's interface particles (docs/theory/coupling.md): their place in the owned
// order, their pairs with the fluid, the generalised wall condition that gives them the fluid's
// pressure, and the fluid-interface pair terms (the fluid's own, each force with its opposite).
#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

#include "core/stages.hpp"
#include "materials/density_at_pressure.hpp"
#include "sph/fluid_solver.hpp"

namespace undex::sph {
namespace {

// The density a wall particle takes in a pair with fluid particle f (Adami, Hu & Adams 2012, J.
// Comput. Phys. 231, eq. 28): f's EOS solved for the wall's pressure (divided by f's burn
// fraction F where it is a partly burnt explosive) from f's own density, to 1e-12 in at most 6
// Newton steps; where F = 0 (an unburnt charge: p does not depend on rho) f's own density.
// *sound_speed: c at that density.
double WallDensityInPair(const materials::EquationOfState& eos, double pressure, double density,
                         double energy, double burn, double* sound_speed) {
  if (!(burn > 0.0)) {
    double p = 0.0;
    eos.Evaluate(density, energy, &p, sound_speed);
    return density;
  }
  return materials::DensityAtPressure(eos, pressure / burn, density, energy, 1e-12, 6, sound_speed);
}

}  // namespace

void FluidSolver::SortFluidFirst(std::vector<std::int32_t>* order) const {
  if (!has_interface_) return;
  std::stable_partition(order->begin(), order->end(),
                        [&](std::int32_t k) { return !particles_.is_interface(k); });
}

PetscErrorCode FluidSolver::PrepareKinds() {
  PetscFunctionBeginUser;
  int local = 0, any = 0;
  for (std::size_t i = 0; i < particles_.n_owned; ++i) local |= particles_.is_interface(i);
  PetscCallMPI(MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_MAX, comm_));
  has_interface_ = any != 0;
  n_fluid_ = particles_.n_owned;
  if (!has_interface_) PetscFunctionReturn(0);
  if (!options_.density_given) options_.density = DensityMode::kContinuity;
  PetscCheck(options_.density == DensityMode::kContinuity, comm_, PETSC_ERR_USER_INPUT,
             "-sph_density %s is not allowed with a structure: the wall condition needs "
             "-sph_density continuity",
             kDensityOptionNames[static_cast<int>(options_.density)]);
  PetscCheck(options_.integrator == Integrator::kKickDriftKick, comm_, PETSC_ERR_USER_INPUT,
             "-sph_integrator pc is not allowed with a structure: the coupled step is the "
             "kick-drift-kick leapfrog (-sph_integrator kdk)");
  PetscCheck(options_.interface == InterfaceMode::kNone, comm_, PETSC_ERR_USER_INPUT,
             "-sph_interface is not allowed with a structure (the wall pairs use the standard "
             "terms; use -sph_interface none)");
  PetscCheck(particles_.dim == 3 && particles_.geometry == Geometry::kPlanar, comm_,
             PETSC_ERR_USER_INPUT,
             "a structure needs a 3D planar fluid (this scene is %dD%s): the shell lives in 3D",
             particles_.dim, particles_.geometry == Geometry::kPlanar ? "" : ", not planar");
  std::vector<std::int32_t> order(particles_.n_owned);
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<std::int32_t>(i);
  SortFluidFirst(&order);
  PermuteOwned(&particles_, order);
  n_fluid_ = CountFluidFirst();
  PetscFunctionReturn(0);
}

std::size_t FluidSolver::CountFluidFirst() const {
  std::size_t n = 0;
  while (n < particles_.n_owned && !particles_.is_interface(n)) ++n;
  return n;
}

PetscErrorCode FluidSolver::RemoveInterfaceParticles(
    const std::function<bool(std::size_t)>& remove) {
  PetscFunctionBeginUser;
  particles_.ClearGhosts();
  std::vector<std::int32_t> kept;
  for (std::size_t i = 0; i < particles_.n_owned; ++i)
    if (i < n_fluid_ || !remove(i)) kept.push_back(static_cast<std::int32_t>(i));
  if (kept.size() != particles_.n_owned) {
    PermuteOwned(&particles_, kept);
    particles_.n_owned = kept.size();
    particles_.Resize(kept.size());
  }
  force_rebuild_ = true;  // ghosts and lists go with the removed particles
  PetscFunctionReturn(0);
}

void FluidSolver::SplitInterfacePairs() {
  NeighbourList fluid;
  fluid.half = list_.half;
  interface_list_.half = list_.half;
  const std::size_t n_owned = list_.n_owned();
  fluid.offsets.assign(n_owned + 1, 0);
  interface_list_.offsets.assign(n_owned + 1, 0);
  fluid.indices.clear();
  interface_list_.indices.clear();
  for (std::size_t i = 0; i < n_owned; ++i) {
    const bool i_interface = particles_.is_interface(i);
    for (std::int64_t k = list_.offsets[i]; k < list_.offsets[i + 1]; ++k) {
      const std::int32_t j = list_.indices[k];
      const bool j_interface = particles_.is_interface(j);
      if (!i_interface && !j_interface) {
        fluid.indices.push_back(j);
      } else if (i_interface != j_interface) {
        interface_list_.indices.push_back(j);
      }
    }
    fluid.offsets[i + 1] = static_cast<std::int64_t>(fluid.indices.size());
    interface_list_.offsets[i + 1] = static_cast<std::int64_t>(interface_list_.indices.size());
  }
  list_ = std::move(fluid);
  ghost_kinds_ = domain_.ghost_kinds();
  if (walls_two_sided_) CutPairsAcrossWalls();
}

namespace {

// A point of a wall's mid-surface, m = x_w + d_w n_w, with the wall's normal there, oriented
// canonically (its largest component positive) so that every wall particle at one surface point
// gives the same sample, whichever side's layer it belongs to.
struct SurfaceSample {
  double m[3], n[3];
};

// The side of its wall that interface particle w wets, +1 or -1 along the wall's canonical
// normal (its normal's largest component made positive; CutPairsAcrossWalls).
inline std::int32_t CanonicalSide(const Particles& p, std::size_t w) {
  const double n[3] = {p.normal_x[w], p.normal_y[w], p.normal_z[w]};
  int largest = 0;
  for (int d = 1; d < 3; ++d)
    if (std::fabs(n[d]) > std::fabs(n[largest])) largest = d;
  return n[largest] < 0.0 ? -1 : 1;
}

// The samples' cells: a dense grid of cubes of side `cell` over their bounding box (grown by
// one cell), each listing its samples.
struct SampleGrid {
  double lower[3] = {0, 0, 0}, cell = 1.0;
  long dims[3] = {0, 0, 0};
  std::vector<std::int32_t> start, entries;  // CSR: cell c's samples are entries[start[c]...]

  long CellOf(const double x[3], long index[3]) const {
    for (int d = 0; d < 3; ++d) {
      index[d] = static_cast<long>(std::floor((x[d] - lower[d]) / cell));
      if (index[d] < 0 || index[d] >= dims[d]) return -1;
    }
    return (index[2] * dims[1] + index[1]) * dims[0] + index[0];
  }
};

void BuildSampleGrid(const std::vector<SurfaceSample>& samples, double cell, SampleGrid* grid) {
  grid->cell = cell;
  double lo[3] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
                  std::numeric_limits<double>::infinity()};
  double hi[3] = {-lo[0], -lo[1], -lo[2]};
  for (const SurfaceSample& sample : samples)
    for (int d = 0; d < 3; ++d)
      lo[d] = std::min(lo[d], sample.m[d]), hi[d] = std::max(hi[d], sample.m[d]);
  for (int d = 0; d < 3; ++d) {
    grid->lower[d] = lo[d] - cell;
    grid->dims[d] = static_cast<long>(std::floor((hi[d] + cell - grid->lower[d]) / cell)) + 1;
  }
  const long n_cells = grid->dims[0] * grid->dims[1] * grid->dims[2];
  grid->start.assign(n_cells + 1, 0);
  std::vector<long> cell_of(samples.size());
  long index[3];
  for (std::size_t k = 0; k < samples.size(); ++k) {
    cell_of[k] = grid->CellOf(samples[k].m, index);
    ++grid->start[cell_of[k] + 1];
  }
  for (long c = 0; c < n_cells; ++c) grid->start[c + 1] += grid->start[c];
  grid->entries.assign(samples.size(), 0);
  std::vector<std::int32_t> fill(grid->start.begin(), grid->start.end() - 1);
  for (std::size_t k = 0; k < samples.size(); ++k)
    grid->entries[fill[cell_of[k]]++] = static_cast<std::int32_t>(k);
}

inline double Along(const double x[3], const SurfaceSample& sample) {
  return (x[0] - sample.m[0]) * sample.n[0] + (x[1] - sample.m[1]) * sample.n[1] +
         (x[2] - sample.m[2]) * sample.n[2];
}

// The distance within the sample's tangent plane from the sample to x's projection on it.
inline double Tangential(const double x[3], const SurfaceSample& sample) {
  const double along = Along(x, sample);
  double sum = 0.0;
  for (int d = 0; d < 3; ++d) {
    const double t = x[d] - sample.m[d] - along * sample.n[d];
    sum += t * t;
  }
  return std::sqrt(sum);
}

}  // namespace

void FluidSolver::CutPairsAcrossWalls() {
  // The wall particles sample their mid-surfaces at most one spacing s <= dx apart, so every
  // point of an intact surface lies within s / sqrt(2) of a sample, and a point of a hole (its
  // cells' particles removed) further than that from every sample is open. A fluid pair (i, j)
  // straddles an intact wall where the samples nearest i or j put them on opposite sides and
  // the segment crosses that sample's plane within the tolerance of it, or both ends lie over
  // the intact surface (within the tolerance of their nearest samples).
  const Particles& p = particles_;
  const std::size_t n = p.size();
  std::vector<SurfaceSample> samples;
  double spacing = 0.0;
  {
    for (std::size_t w = 0; w < n; ++w) {
      if (!p.is_interface(w)) continue;
      spacing = std::max(spacing, p.smoothing_length[w] / options_.h_factor);
    }
    if (spacing <= 0.0) return;
    std::vector<std::pair<std::array<long long, 3>, SurfaceSample>> keyed;
    for (std::size_t w = 0; w < n; ++w) {
      if (!p.is_interface(w)) continue;
      SurfaceSample sample;
      double normal[3] = {p.normal_x[w], p.normal_y[w], p.normal_z[w]};
      sample.m[0] = p.x[w] + p.wall_distance[w] * normal[0];
      sample.m[1] = p.y[w] + p.wall_distance[w] * normal[1];
      sample.m[2] = p.z[w] + p.wall_distance[w] * normal[2];
      const double sign = CanonicalSide(p, w);
      for (int d = 0; d < 3; ++d) sample.n[d] = sign * normal[d];
      // (the layers of both sides at one surface point give one sample)
      std::array<long long, 3> key;
      for (int d = 0; d < 3; ++d) key[d] = std::llround(sample.m[d] / (1e-3 * spacing));
      keyed.emplace_back(key, sample);
    }
    std::sort(keyed.begin(), keyed.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t k = 0; k < keyed.size(); ++k)
      if (k == 0 || keyed[k].first != keyed[k - 1].first) samples.push_back(keyed[k].second);
  }
  const double tolerance = 0.75 * spacing;                            // > s / sqrt(2)
  const double reach = kKernelSupport * options_.h_factor * spacing;  // (about 2h)
  SampleGrid grid;
  BuildSampleGrid(samples, reach, &grid);
  // Each particle's nearest sample within reach (-1: none) and whether it lies over the intact
  // surface there.
  std::vector<std::int32_t> nearest(n, -1);
  std::vector<char> over(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    if (p.is_interface(i)) continue;
    const double x[3] = {p.x[i], p.y[i], p.z[i]};
    long index[3];
    if (grid.CellOf(x, index) < 0) continue;
    double best = reach * reach;
    for (long c2 = std::max(0L, index[2] - 1); c2 <= std::min(grid.dims[2] - 1, index[2] + 1); ++c2)
      for (long c1 = std::max(0L, index[1] - 1); c1 <= std::min(grid.dims[1] - 1, index[1] + 1);
           ++c1)
        for (long c0 = std::max(0L, index[0] - 1); c0 <= std::min(grid.dims[0] - 1, index[0] + 1);
             ++c0) {
          const long c = (c2 * grid.dims[1] + c1) * grid.dims[0] + c0;
          for (std::int32_t e = grid.start[c]; e < grid.start[c + 1]; ++e) {
            const SurfaceSample& sample = samples[grid.entries[e]];
            const double d2 = (x[0] - sample.m[0]) * (x[0] - sample.m[0]) +
                              (x[1] - sample.m[1]) * (x[1] - sample.m[1]) +
                              (x[2] - sample.m[2]) * (x[2] - sample.m[2]);
            if (d2 < best) best = d2, nearest[i] = grid.entries[e];
          }
        }
    if (nearest[i] >= 0) over[i] = Tangential(x, samples[nearest[i]]) < tolerance;
  }
  // The cut.
  const auto position = [&p](std::size_t k, double x[3]) {
    x[0] = p.x[k], x[1] = p.y[k], x[2] = p.z[k];
  };
  NeighbourList kept;
  kept.half = list_.half;
  kept.offsets.assign(list_.offsets.size(), 0);
  kept.indices.reserve(list_.indices.size());
  for (std::size_t i = 0; i + 1 < list_.offsets.size(); ++i) {
    double xi[3];
    position(i, xi);
    for (std::int64_t k = list_.offsets[i]; k < list_.offsets[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(list_.indices[k]);
      bool cut = false;
      if (nearest[i] >= 0 || nearest[j] >= 0) {
        double xj[3];
        position(j, xj);
        for (const std::int32_t s : {nearest[i], nearest[j]}) {
          if (s < 0 || cut) continue;
          const double a = Along(xi, samples[s]), b = Along(xj, samples[s]);
          if (!((a > 0.0) != (b > 0.0))) continue;
          const double t = a / (a - b);
          const double crossing[3] = {xi[0] + t * (xj[0] - xi[0]), xi[1] + t * (xj[1] - xi[1]),
                                      xi[2] + t * (xj[2] - xi[2])};
          cut = Tangential(crossing, samples[s]) < tolerance || (over[i] && over[j]);
        }
      }
      if (!cut) kept.indices.push_back(static_cast<std::int32_t>(j));
    }
    kept.offsets[i + 1] = static_cast<std::int64_t>(kept.indices.size());
  }
  list_ = std::move(kept);
  // Crossings: a fluid particle over the intact surface on the other side than at the last
  // build, where it was over the intact surface too, has gone through the wall (counted where it
  // is owned; a ghost's side is set as its owner sets it, from its last build's copy).
  for (std::size_t i = 0; i < n; ++i) {
    if (p.is_interface(i)) continue;
    std::int32_t side = 0;
    if (nearest[i] >= 0 && over[i]) {
      double x[3];
      position(i, x);
      const double along = Along(x, samples[nearest[i]]);
      if (std::fabs(along) < reach) side = along > 0.0 ? 1 : -1;
    }
    if (side != 0 && particles_.wall_side[i] == -side && i < particles_.n_owned) ++crossings_;
    particles_.wall_side[i] = side;
  }
}

namespace {

// Whether fluid particle f lies on interface particle w's side of its wall (Particles,
// normal_x/y/z and wall_distance): (x_f - x_w) . n_w - d_w > 0.
inline bool OnWallSide(const Particles& p, std::size_t f, std::size_t w) {
  const double along = (p.x[f] - p.x[w]) * p.normal_x[w] + (p.y[f] - p.y[w]) * p.normal_y[w] +
                       (p.z[f] - p.z[w]) * p.normal_z[w];
  return along - p.wall_distance[w] > 0.0;
}

// With walls wetted on both sides: whether wall particle w's spring acts on fluid particle f,
// i.e. f was on w's side of the wall at the last list build (Particles::wall_side), or, where
// it was not near an intact wall then, it is on w's side now.
inline bool SpringSide(const Particles& p, std::size_t f, std::size_t w) {
  return p.wall_side[f] != 0 ? p.wall_side[f] == CanonicalSide(p, w) : OnWallSide(p, f, w);
}

}  // namespace

PetscErrorCode FluidSolver::ComputeWallState() {
  // Adami, Hu & Adams (2012, J. Comput. Phys. 231, eq. 27), over the fluid particles f on the
  // wall particle's side:
  //   p_w = (sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf) / sum_f W_wf,
  // a_w the wall's acceleration. The sums are made over the listed pairs on both sides and the
  // ghosts' parts returned to their sources, as the fluid's own sums are.
  Particles& p = particles_;
  PetscFunctionBeginUser;
  // (inside EvaluateRates' coupling stage)
  const std::size_t n = p.size();
  std::vector<double> weight(n, 0.0), pressure_sum(n, 0.0), rx(n, 0.0), ry(n, 0.0), rz(n, 0.0);
  // 1: a fluid particle behind a wall particle it is near / in front of one
  std::vector<double> behind(n, 0.0), in_front(n, 0.0);
  // (the pairs within the support, active_interface_list_: the others give exact zeros)
  const NeighbourList& pairs = active_interface_list_;
  for (std::size_t i = 0; i < pairs.n_owned(); ++i) {
    for (std::int64_t k = pairs.offsets[i]; k < pairs.offsets[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(pairs.indices[k]);
      const std::size_t w = p.is_interface(i) ? i : j, f = p.is_interface(i) ? j : i;
      const double dx = p.x[w] - p.x[f], dy = p.y[w] - p.y[f], dz = p.z[w] - p.z[f];
      if (!OnWallSide(p, f, w)) {
        // Within the support of a wall particle but behind the surface that separates the
        // wall's sides: a fluid particle that has crossed the wall (with one wetted side).
        if (dx * dx + dy * dy + dz * dz <
            std::pow(0.5 * kKernelSupport * (p.smoothing_length[w] + p.smoothing_length[f]), 2)) {
          behind[f] = 1.0;
        }
        continue;
      }
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double kernel = kernel_.Value(r, 0.5 * (p.smoothing_length[w] + p.smoothing_length[f]));
      if (kernel == 0.0) continue;
      in_front[f] = 1.0;
      weight[w] += kernel;
      pressure_sum[w] += p.pressure[f] * kernel;
      rx[w] += p.density[f] * dx * kernel;
      ry[w] += p.density[f] * dy * kernel;
      rz[w] += p.density[f] * dz * kernel;
    }
  }
  if (TranslatedPairsOnce()) {
    PetscCall(StageBegin(Stage::kHaloExchange));
    PetscCall(
        domain_.AddGhostsToSources({&weight, &pressure_sum, &rx, &ry, &rz}, {&behind, &in_front}));
    PetscCall(StageEnd(Stage::kHaloExchange));
  }
  // (inside the box only: a particle beyond an open side, round the plate's edge, is on its way
  // out of the domain)
  long crossed = 0;
  const DomainSpec& spec = domain_.spec();
  for (std::size_t f = 0; f < n_fluid_; ++f) {
    const double x[3] = {p.x[f], p.y[f], p.z[f]};
    bool inside = true;
    for (int axis = 0; axis < spec.dim; ++axis)
      inside = inside && x[axis] >= spec.lower[axis] && x[axis] <= spec.upper[axis];
    // (behind every wall particle near it: a particle in front of some is beside a curved wall,
    // whose tangent plane at a wall particle further off passes on its other side)
    crossed += behind[f] > 0.0 && in_front[f] == 0.0 && inside ? 1 : 0;
  }
  // (a wall wetted on both sides has fluid behind each side's layers: its crossings are counted
  // at the list builds instead, CutPairsAcrossWalls)
  if (walls_two_sided_) crossed = crossings_;
  PetscCallMPI(MPI_Allreduce(&crossed, &crossed_wall_, 1, MPI_LONG, MPI_SUM, comm_));
  for (std::size_t w = n_fluid_; w < p.n_owned; ++w) {
    if (!(weight[w] > 0.0)) {
      // No fluid on its side (yet): no pressure; it takes part in no pair.
      p.pressure[w] = 0.0;
      continue;
    }
    const double body[3] = {options_.gravity[0] - p.wall_ax[w], options_.gravity[1] - p.wall_ay[w],
                            options_.gravity[2] - p.wall_az[w]};
    p.pressure[w] =
        (pressure_sum[w] + body[0] * rx[w] + body[1] * ry[w] + body[2] * rz[w]) / weight[w];
    // (its own density and sound speed are for output: UpdateInterfaceOutputFields; in a pair
    // it takes the density of the fluid partner's material, AddInterfaceRates)
  }
  PetscCall(StageBegin(Stage::kHaloExchange));
  // (the pairs read a ghost wall particle's pressure only; its own density and sound speed are
  // for output, which writes owned particles)
  PetscCall(domain_.RefreshGhostFields(&particles_, {"pressure"}));
  PetscCall(StageEnd(Stage::kHaloExchange));
  PetscFunctionReturn(0);
}

void FluidSolver::UpdateInterfaceOutputFields() {
  Particles& p = particles_;
  for (std::size_t w = n_fluid_; w < p.n_owned; ++w) {
    double c = 0.0;
    p.density[w] = WallDensityInPair(*(*materials_)[p.material[w]].eos, p.pressure[w],
                                     p.rest_density[w], p.energy[w], 1.0, &c);
    p.sound_speed[w] = c;
  }
}

void FluidSolver::AddInterfaceRates(Rates* rates) {
  // Each fluid-interface pair with the fluid's own pair terms (fluid_pair.hpp): the wall
  // particle w enters with its pressure p_w, the density rho_wf that the fluid partner's EOS
  // gives at p_w (and the partner's energy), the mass rho_wf V_w (V_w = m_w / rho_rest,w, its
  // volume) and its velocity. The fluid side's rates are as for any pair; the wall side gets the
  // opposite force m_f a_f (stored as a force: the mass of w differs from pair to pair). The
  // energy equation's wall-side term, m_w de_w/dt, has no wall to go to: it is summed as the
  // interface's compression power (docs/theory/coupling.md, "Energy").
  const Particles& p = particles_;
  double compression_power = 0.0;
  // (the pairs within the support, active_interface_list_: the others give exact zeros)
  const NeighbourList& pairs = active_interface_list_;
  for (std::size_t i = 0; i < pairs.n_owned(); ++i) {
    for (std::int64_t k = pairs.offsets[i]; k < pairs.offsets[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(pairs.indices[k]);
      const std::size_t w = p.is_interface(i) ? i : j, f = p.is_interface(i) ? j : i;
      if (!(p.pressure[w] == p.pressure[w])) continue;
      const double dx[3] = {p.x[f] - p.x[w], p.y[f] - p.y[w], p.z[f] - p.z[w]};
      const double r = std::sqrt(dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2]);
      // A fluid particle nearer a wall particle than 3/4 of the spacing dx is entering the wall
      // (the wall particles are at most dx apart, so a particle passing a layer comes within
      // dx / sqrt(2) of one; water would need 2.4 times its density to come that close). The
      // pressure terms do not stop a particle whose pressure is at the cavitation floor (the
      // wall then has that pressure too), nor one that has got past the surface between the
      // wall's sides (the side filter below): a spring along the wall's normal pushes it back to
      // the wetted side, m_f c^2 (r0 - r) / r0^2 with r0 = 3 dx / 4 (a particle at the sound
      // speed stops within r0; the period 2 pi r0 / c is beyond the fluid's stable step), equal
      // and opposite on the wall (docs/theory/coupling.md, "Leakage"). A wall wetted on both
      // sides has the other side's fluid within reach of its layers: there the spring acts on
      // the fluid that was on its side at the last list build only (SpringSide).
      const double r0 = 0.75 * p.smoothing_length[w] / options_.h_factor;
      if (r < r0 && (!walls_two_sided_ || SpringSide(p, f, w))) {
        const double c = p.sound_speed[f];  // (the fluid's stable step is made with it)
        const double push = p.mass[f] * c * c * (r0 - r) / (r0 * r0);
        const double normal[3] = {p.normal_x[w], p.normal_y[w], p.normal_z[w]};
        for (int d = 0; d < 3; ++d) {
          (d == 0 ? rates->ax : d == 1 ? rates->ay : rates->az)[f] += push * normal[d] / p.mass[f];
          (d == 0 ? rates->ax : d == 1 ? rates->ay : rates->az)[w] -= push * normal[d];
        }
      }
      if (!OnWallSide(p, f, w)) continue;
      const double hbar = 0.5 * (p.smoothing_length[f] + p.smoothing_length[w]);
      if (!(r < kKernelSupport * hbar)) continue;
      double dv[3] = {p.vx[f] - p.vx[w], p.vy[f] - p.vy[w], p.vz[f] - p.vz[w]};
      // Normal flux: the pair's relative velocity and force along the wall's normal n_w only
      // ((dv.n) n into the pair function, (dx.n) n as the force's direction), so the rates'
      // dv.dx becomes (dv.n)(dx.n) and the pair stays conservative in momentum and energy.
      double direction[3] = {dx[0], dx[1], dx[2]};
      if (wall_pairs_along_normal_) {
        const double n[3] = {p.normal_x[w], p.normal_y[w], p.normal_z[w]};
        const double dv_n = dv[0] * n[0] + dv[1] * n[1] + dv[2] * n[2];
        const double dx_n = dx[0] * n[0] + dx[1] * n[1] + dx[2] * n[2];
        for (int d = 0; d < 3; ++d) {
          dv[d] = dv_n * n[d];
          direction[d] = dx_n * n[d];
        }
      }
      const bool explosive = p.lighting_time[f] < std::numeric_limits<double>::infinity();
      double c_wall = p.sound_speed[f], rho_wall = p.density[f];
      if (options_.wall_density == WallDensity::kEos) {
        rho_wall = WallDensityInPair(*(*materials_)[p.material[f]].eos, p.pressure[w], p.density[f],
                                     p.energy[f], explosive ? p.burn_fraction[f] : 1.0, &c_wall);
      } else if (c_wall > 0.0) {
        // f's EOS linearised about f's state (at most a factor 2 from rho_f)
        rho_wall =
            std::min(2.0 * p.density[f],
                     std::max(0.5 * p.density[f],
                              p.density[f] + (p.pressure[w] - p.pressure[f]) / (c_wall * c_wall)));
      }
      const double mass_wall = rho_wall * p.mass[w] / p.rest_density[w];
      const PairParticle fluid =
          MakePairParticle(p.mass[f], p.density[f], p.pressure[f], p.sound_speed[f], p.energy[f]);
      const PairParticle wall =
          MakePairParticle(mass_wall, rho_wall, p.pressure[w], c_wall, p.energy[f]);
      const double gradient = kernel_.GradientFactor(r, hbar);
      const PairRates pair =
          FluidPairRates(fluid, wall, dx, dv, hbar, gradient, options_.viscosity);
      const double fluid_side = -mass_wall * pair.force_factor * gradient;
      const double wall_side = -p.mass[f] * fluid_side;  // the force on w, -m_f (a_f share)
      rates->ax[f] += fluid_side * direction[0];
      rates->ay[f] += fluid_side * direction[1];
      rates->az[f] += fluid_side * direction[2];
      rates->energy_rate[f] += pair.energy_rate_i;
      rates->density_rate[f] += pair.density_rate_i;
      rates->max_mu[f] = std::max(rates->max_mu[f], pair.mu);
      rates->ax[w] += wall_side * direction[0];
      rates->ay[w] += wall_side * direction[1];
      rates->az[w] += wall_side * direction[2];
      // Once per pair whose fluid side is kept: a pair with a mirror image of a fluid particle
      // is the image of one with the particle itself, listed in the wall particle's image's row.
      // (a translated ghost's pair is listed here only when its rows are not both kept)
      const bool counted = f < p.n_owned || (TranslatedPairsOnce() &&
                                             ghost_kinds_[f - p.n_owned] != GhostKind::kMirror);
      if (counted) compression_power += mass_wall * pair.energy_rate_j;
    }
  }
  step_compression_power_ = compression_power;
}

}  // namespace undex::sph
