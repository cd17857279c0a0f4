// The fluid right-hand side loops; see fluid_rates.hpp.
#include "sph/fluid_rates.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include "sph/row_staging.hpp"

namespace undex::sph {
namespace {

// The masses of the pair sums: the particles' own (planar), or their area masses m / (c r^k)
// (axisymmetric, spherical; into *storage), for owned and ghost particles.
const double* PairMasses(const Particles& particles, std::vector<double>* storage) {
  if (particles.geometry == Geometry::kPlanar) return particles.mass.data();
  storage->resize(particles.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    (*storage)[i] = particles.mass[i] * GeometryWeight(particles.geometry, particles.x[i],
                                                       particles.smoothing_length[i]);
  }
  return storage->data();
}

// What the ring and shell forms' pair loop leaves for the geometric terms of the owned particles
// (AddGeometricTerms): the energy rate that makes the total energy exactly conserved (-v . G and
// the two-material pairs' shares, see FluidRatesLoop), and the SPH estimate of dv_r/dr.
struct GeometryTerms {
  std::vector<double> conservative_energy_rate, radial_gradient;
};

// The hoop (geometric) terms of the axisymmetric and spherical forms, on the owned particles:
// div v = (plane divergence) + k H with the hoop rate H = v_r / r, so drho/dt gains -k rho H and
// de/dt -k (p / rho) H; the momentum equation has none (no swirl). The energy takes the exact
// correction for it (AxisForm::kConservative), except within 2h of the axis of the ring form
// with AxisForm::kCompatible: there, with s = 1 up to r = h and 0 from 2h, H = s dv_r/dr +
// (1 - s) v_r / r (v_r / r -> dv_r/dr on the axis, and the kernel estimate does not divide the
// noise of v_r by a small r) and de/dt = -s (p / rho) H + (1 - s) (conservative rate): the
// energy follows the same dilatation as the density. Shells need no blend: their weight
// 1 / (4 pi r^2) is even in r, so the correction's kernel moment is complete next to the
// centre (mirror ghosts at -r count r^2). docs/theory/sph.md, "Reduced dimensions".
void AddGeometricTerms(const Particles& particles, AxisForm axis_form, const GeometryTerms& terms,
                       FluidRates* rates) {
  const int k = GeometryExponent(particles.geometry);
  // The ring and shell loop runs for every non-planar geometry (1D and 2D: the solver allows no
  // other) and fills the terms.
  if (k == 0 || terms.radial_gradient.size() < particles.n_owned) return;
  const bool blend =
      axis_form == AxisForm::kCompatible && particles.geometry == Geometry::kAxisymmetric;
  for (std::size_t i = 0; i < particles.n_owned; ++i) {
    const double r = std::fabs(particles.x[i]);
    const double h = particles.smoothing_length[i];
    const double floor = 1e-9 * h;
    const double exact = particles.vx[i] / (r > floor ? r : floor);
    const double s = blend ? std::clamp(2.0 - r / h, 0.0, 1.0) : 0.0;
    const double hoop = s * terms.radial_gradient[i] + (1.0 - s) * exact;
    rates->density_rate[i] -= k * particles.density[i] * hoop;
    rates->energy_rate[i] += (1.0 - s) * terms.conservative_energy_rate[i] -
                             s * k * particles.pressure[i] * hoop / particles.density[i];
  }
}

// Whether the target has SIMD gathers and scatters worth using (AVX-512). With them, a pair loop
// gathers particle j's inputs lane by lane and adds a half-list pair's j-side terms to j in the
// SIMD loop itself (gather, add, scatter; the neighbours of one row are distinct, so lanes cannot
// collide). Without them (AVX2 and older: GCC emulates a gather lane by lane and cannot
// vectorise a loop that stores through an index at all), a row's j inputs are staged in
// contiguous buffers first (row_staging.hpp), and the SIMD loop writes the j-side terms to
// contiguous buffers that are added to per-particle records afterwards, four neighbours at a
// time. Either way every pair term comes from the same arithmetic on the same values and each j
// receives the row's terms in row order (on AMD Zen 3 this path is about 1.2 times as fast as
// emulated gathers with scalar adds; docs/performance.md).
#if defined(__AVX512F__)
constexpr bool kSimdGatherScatter = true;
#else
constexpr bool kSimdGatherScatter = false;
#endif
// Whether a loop over a list sums the half list's j-side terms in packed records and writes
// every rate entry from them at the end (else it adds to arrays zeroed by ComputeFluidRates).
constexpr bool SumsInRecords(bool half_list) {
  return half_list && !kSimdGatherScatter;
}

template <class T>
T InversePower(T inverse_h, int power) {
  T result = 1;
  for (int k = 0; k < power; ++k) result *= inverse_h;
  return result;
}

// Coincident particles exert no force on each other (x_ij = 0). Everything is computed for
// every lane and selected afterwards (no operation depends on a condition), which is what lets
// the compiler vectorise the loops.
template <class T>
[[gnu::always_inline]] inline bool InsideSupport(T r2, T hbar) {
  const T support2 = T(kKernelSupport * kKernelSupport);
  return (r2 < support2 * hbar * hbar) & (r2 > T(0));
}

// The kernel gradient factor of a pair, 1/D of its viscosity and 1/(hbar r), from one division:
// 1/(hbar r D) gives 1/(hbar r), hence 1/hbar and 1/q, and 1/D (D = ViscosityDenominator > 0;
// r = hbar stands in for a coincident pair, whose result is masked). T: the loop's arithmetic.
template <class T>
struct PairGeometry {
  T gradient_factor, inverse_denominator, inverse, r;
};
// (Forced inline: the SIMD pair loops vectorise only what is inlined into them, and GCC's
// inliner declines this call in the larger instantiations.)
template <KernelType kType, int kDim, class T>
[[gnu::always_inline]] inline PairGeometry<T> PairGeometryOf(T r2, T hbar, bool inside, T density_i,
                                                             T density_j, T sigma, T epsilon) {
  const T hbar2 = hbar * hbar;
  const T r2_safe = inside ? r2 : hbar2;
  const T r = std::sqrt(r2_safe);
  const T rho_bar = T(0.5) * (density_i + density_j);
  const T denominator = (r2 + epsilon * hbar * hbar) * rho_bar;  // ViscosityDenominator
  const T inverse_all = r * (T(1) / (hbar * r2_safe * denominator));
  const T inverse = denominator * inverse_all;
  const T inverse_h = r * inverse;
  const T q = r * inverse_h;
  const T kernel_factor = sigma * InversePower(inverse_h, kDim + 2) *
                          KernelShapeDerivativeOverQ<kType>(q, hbar2 * inverse, kDim);
  return PairGeometry<T>{inside ? kernel_factor : T(0), hbar * r * inverse_all, inverse, r};
}

// Raw field pointers of the particle arrays: the loops read through these so that writes to
// the rate arrays cannot alias them (the compiler keeps them in registers).
struct FieldPointers {
  const double* __restrict x;
  const double* __restrict y;
  const double* __restrict z;
  const double* __restrict vx;
  const double* __restrict vy;
  const double* __restrict vz;
  const double* __restrict mass;
  const double* __restrict density;
  const double* __restrict pressure;
  const double* __restrict sound_speed;
  const double* __restrict energy;
  const double* __restrict h;
  explicit FieldPointers(const Particles& p)
      : x(p.x.data()),
        y(p.y.data()),
        z(p.z.data()),
        vx(p.vx.data()),
        vy(p.vy.data()),
        vz(p.vz.data()),
        mass(p.mass.data()),
        density(p.density.data()),
        pressure(p.pressure.data()),
        sound_speed(p.sound_speed.data()),
        energy(p.energy.data()),
        h(p.smoothing_length.data()) {}
};

// The pair loop over the neighbour list, specialised on kernel, dimension, list kind and heat
// term. Rates are accumulated for owned and ghost particles (the caller discards the ghost
// entries, or adds them to their sources where the list holds a pair with a translated ghost in
// one row only: ListTranslatedPairsOnce). The inner loop is branch free and runs as SIMD lanes
// (`omp simd`): pairs outside the support (Verlet-skin candidates) and coincident particles get a
// zero gradient factor and a zero mu instead of a `continue`. The neighbours of one row are
// distinct, so the half list's updates of the j side (gather, add, scatter) cannot collide between
// lanes. What a loop carries beyond the plain pair terms: nothing; per-particle viscosity alphas
// (the switch); or those and the ring or shell weights with their energy correction.
enum Extras : int { kNoExtras = 0, kSwitchAlphas = 1, kRingsAndShells = 2 };
// How a pair of two materials is treated: as any pair, or by the acoustic Riemann problem between
// them with the standard or the volume-weighted pressure term (PairForm::kInterfaceRiemann,
// kInterfaceVolume).
enum Interface : int { kPlainPairs = 0, kRiemannPairs = 1, kVolumePairs = 2 };

template <KernelType kType, int kDim, bool kHalf, bool kHeat, int kExtras, bool kVolume,
          int kInterface>
void FluidRatesLoop(const Particles& particles, const NeighbourList& list,
                    const ViscosityParameters& viscosity, FluidRates* rates_out,
                    GeometryTerms* terms) {
  const FieldPointers p(particles);
  double* __restrict ax = rates_out->ax.data();
  double* __restrict ay = rates_out->ay.data();
  double* __restrict az = rates_out->az.data();
  double* __restrict density_rate = rates_out->density_rate.data();
  double* __restrict energy_rate = rates_out->energy_rate.data();
  double* __restrict max_mu = rates_out->max_mu.data();
  const double sigma = KernelNormalisation(kType, kDim);
  const std::size_t n_owned = list.n_owned();
  const std::int64_t* __restrict offsets = list.offsets.data();
  const std::int32_t* __restrict indices = list.indices.data();
  // The pair sums' masses (the area masses in the axisymmetric and spherical geometries), and
  // once per particle m / rho and the pressure term: p / rho^2, or p V^2 in the volume form
  // (with 1 / m).
  std::vector<double> area_masses;
  const double* __restrict mass = PairMasses(particles, &area_masses);
  std::vector<double> pressure_terms(particles.size()), volumes(particles.size()), alphas;
  std::vector<double> inverse_masses(kVolume ? particles.size() : 0);
  for (std::size_t i = 0; i < particles.size(); ++i) {
    volumes[i] = mass[i] / p.density[i];
    pressure_terms[i] = kVolume ? p.pressure[i] * volumes[i] * volumes[i]
                                : p.pressure[i] / (p.density[i] * p.density[i]);
    if constexpr (kVolume) inverse_masses[i] = 1.0 / mass[i];
  }
  const double* __restrict inverse_mass = inverse_masses.data();
  // Ring and shell weights w = 1 / (c r^k) and their inverses (1 when planar), and the energy
  // correction sums G (see below).
  constexpr bool kExtended = kExtras != kNoExtras;
  constexpr bool kWeighted = kExtras == kRingsAndShells;
  std::vector<double> weights, inverse_weights, correction_x, correction_y;
  if constexpr (kExtended) {
    alphas.resize(particles.size());
    for (std::size_t i = 0; i < particles.size(); ++i) {
      alphas[i] = viscosity.use_switch ? particles.alpha[i] : viscosity.alpha;
    }
  }
  if constexpr (kWeighted) {
    weights.resize(particles.size());
    inverse_weights.resize(particles.size());
    correction_x.assign(particles.size(), 0.0);
    correction_y.assign(particles.size(), 0.0);
    for (std::size_t i = 0; i < particles.size(); ++i) {
      weights[i] = mass[i] / p.mass[i];
      inverse_weights[i] = p.mass[i] / mass[i];
    }
  }
  const double* __restrict pressure_term = pressure_terms.data();
  const double* __restrict volume = volumes.data();
  const double* __restrict alpha = alphas.data();
  const double* __restrict weight = weights.data();
  const double* __restrict inverse_weight = inverse_weights.data();
  double* __restrict correction_sum_x = correction_x.data();
  double* __restrict correction_sum_y = correction_y.data();
  // The conservative energy terms and dv_r/dr (kWeighted; AddGeometricTerms).
  if constexpr (kWeighted) {
    terms->conservative_energy_rate.assign(particles.size(), 0.0);
    terms->radial_gradient.assign(particles.size(), 0.0);
  }
  double* __restrict conservative_energy =
      kWeighted ? terms->conservative_energy_rate.data() : nullptr;
  double* __restrict radial_gradient = kWeighted ? terms->radial_gradient.data() : nullptr;
  // One side of a pair (kernels' inputs of particle k).
  auto particle_at = [&](std::size_t k) {
    return PairParticle{mass[k],
                        p.density[k],
                        p.pressure[k],
                        p.sound_speed[k],
                        p.energy[k],
                        pressure_term[k],
                        volume[k],
                        kExtended ? alpha[k] : 0.0,
                        kVolume ? inverse_mass[k] : 0.0};
  };
  const std::int32_t* __restrict material = particles.material.data();
  // Without SIMD gathers and scatters: the records of the inputs every loop reads of particle
  // j (position, h, velocity, pair mass, density, sound speed, pressure term, volume), a row's
  // staged copy of them, and the j-side terms of a row (acceleration, density and energy rates,
  // mu, and with rings or shells the four geometric sums). A staged row is padded to whole
  // vectors with particle i itself (a coincident pair: its terms are exact zeros, so adding its
  // j-side terms to i's record leaves it as it is), so its staging, loops and record updates
  // have no scalar remainder, and its pair geometry (square root, division, kernel factor) is
  // computed in a first pass of its own (below).
  constexpr bool kStage = !kSimdGatherScatter;
  constexpr bool kDefer = SumsInRecords(kHalf);
  PackedRecords<3> records(kStage ? particles.size() : 0, &rates_out->packed_inputs, false);
  if constexpr (kStage) {
    const double* fields[12] = {p.x,  p.y,  p.z,       p.h,           p.vx,          p.vy,
                                p.vz, mass, p.density, p.sound_speed, pressure_term, volume};
    PackRecords(fields, particles.size(), &records);
  }
  RowBuffers staging(list.offsets, kStage ? 16 : 0);
  std::vector<std::int32_t> row_index(kStage ? staging.stride() : 0);
  double* staged_rows[16];
  for (int field = 0; field < 16; ++field) staged_rows[field] = staging.field(kStage ? field : 0);
  const double* __restrict staged_x = staged_rows[0];
  const double* __restrict staged_y = staged_rows[1];
  const double* __restrict staged_z = staged_rows[2];
  const double* __restrict staged_h = staged_rows[3];
  const double* __restrict staged_vx = staged_rows[4];
  const double* __restrict staged_vy = staged_rows[5];
  const double* __restrict staged_vz = staged_rows[6];
  const double* __restrict staged_mass = staged_rows[7];
  const double* __restrict staged_density = staged_rows[8];
  const double* __restrict staged_sound_speed = staged_rows[9];
  const double* __restrict staged_pressure_term = staged_rows[10];
  const double* __restrict staged_volume = staged_rows[11];
  // and the pair geometry of the row (below).
  double* __restrict staged_gradient_factor = staged_rows[12];
  double* __restrict staged_inverse_denominator = staged_rows[13];
  double* __restrict staged_inverse = staged_rows[14];
  double* __restrict staged_r = staged_rows[15];
  // The half list's sums then go to per-particle records (acceleration, density rate | energy
  // rate, mu, and with rings or shells the conservative energy and dv_r/dr | the correction
  // sums G), copied to the arrays at the end: a row's j-side terms are added record by record
  // (AddRowToRecords), in the same order as the scatters would add them.
  constexpr int kAccumulatorGroups = kWeighted ? 3 : 2;
  constexpr int kMuField = 5;
  PackedRecords<kAccumulatorGroups> accumulators(kDefer ? particles.size() : 0,
                                                 &rates_out->packed_sums, true);
  RowBuffers buffers(list.offsets, kDefer ? 4 * kAccumulatorGroups : 0);
  double* deferred_rows[4 * kAccumulatorGroups];
  for (int field = 0; field < 4 * kAccumulatorGroups; ++field) {
    deferred_rows[field] = buffers.field(kDefer ? field : 0);
  }
  double* __restrict deferred_ax = deferred_rows[0];
  double* __restrict deferred_ay = deferred_rows[1];
  double* __restrict deferred_az = deferred_rows[2];
  double* __restrict deferred_density = deferred_rows[3];
  double* __restrict deferred_energy = deferred_rows[4];
  double* __restrict deferred_mu = deferred_rows[kMuField];
  double* __restrict deferred_conservative = deferred_rows[kWeighted ? 6 : 0];
  double* __restrict deferred_radial = deferred_rows[kWeighted ? 7 : 0];
  double* __restrict deferred_correction_x = deferred_rows[kWeighted ? 8 : 0];
  double* __restrict deferred_correction_y = deferred_rows[kWeighted ? 9 : 0];
  auto GeometryOf = [sigma, &viscosity](double r2, double hbar, bool inside, double density_i,
                                        double density_j) {
    return PairGeometryOf<kType, kDim>(r2, hbar, inside, density_i, density_j, sigma,
                                       viscosity.epsilon);
  };
  for (std::size_t i = 0; i < n_owned; ++i) {
    const PairParticle particle_i = particle_at(i);
    const std::int32_t material_i = material[i];
    const double xi = p.x[i], yi = p.y[i], zi = p.z[i], hi = p.h[i];
    const double vxi = p.vx[i], vyi = p.vy[i], vzi = p.vz[i];
    double* __restrict accumulator_i = kDefer ? accumulators.record(i) : nullptr;
    double acc_x = 0.0, acc_y = 0.0, acc_z = 0.0, drho_i = 0.0, de_i = 0.0;
    double mu_i = kDefer ? accumulator_i[kMuField] : max_mu[i];
    double correction_x_i = 0.0, correction_y_i = 0.0, conservative_energy_i = 0.0,
           radial_gradient_i = 0.0;
    const double weight_i = kWeighted ? weight[i] : 1.0;
    const double inverse_weight_i = kWeighted ? inverse_weight[i] : 1.0;
    const std::int64_t row_begin = offsets[i], row_end = offsets[i + 1];
    const std::int64_t n_row = row_end - row_begin;
    const std::int64_t n_loop = kStage ? (n_row + 3) / 4 * 4 : n_row;  // (padded)
    if constexpr (kStage) {
      CopyPaddedRow(indices + row_begin, n_row, n_loop, static_cast<std::int32_t>(i),
                    row_index.data());
      StageRow(records, row_index.data(), n_loop, staged_rows);
      // The square root and the division first, in a loop of their own: its iterations are
      // short, so many are in flight and their latencies overlap (in one loop with the pair
      // terms, fewer than two iterations fit the out-of-order window).
#pragma omp simd
      for (std::int64_t slot = 0; slot < n_loop; ++slot) {
        const double dx = xi - staged_x[slot], dy = yi - staged_y[slot], dz = zi - staged_z[slot];
        const double r2 = dx * dx + dy * dy + dz * dz;
        const double hbar = 0.5 * (hi + staged_h[slot]);
        const PairGeometry<double> geometry =
            GeometryOf(r2, hbar, InsideSupport(r2, hbar), particle_i.density, staged_density[slot]);
        staged_gradient_factor[slot] = geometry.gradient_factor;
        staged_inverse_denominator[slot] = geometry.inverse_denominator;
        staged_inverse[slot] = geometry.inverse;
        if constexpr (kInterface != kPlainPairs) staged_r[slot] = geometry.r;
      }
    }
#pragma omp simd reduction(+ : acc_x, acc_y, acc_z, drho_i, de_i, correction_x_i, \
                               correction_y_i, conservative_energy_i, radial_gradient_i) reduction(max : mu_i)
    for (std::int64_t slot = 0; slot < n_loop; ++slot) {  // the position in the row's buffers
      const std::int32_t j = kStage ? row_index[slot] : indices[row_begin + slot];
      const double dx = xi - (kStage ? staged_x[slot] : p.x[j]);
      const double dy = yi - (kStage ? staged_y[slot] : p.y[j]);
      const double dz = zi - (kStage ? staged_z[slot] : p.z[j]);
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double hbar = 0.5 * (hi + (kStage ? staged_h[slot] : p.h[j]));
      const bool inside = InsideSupport(r2, hbar);
      const PairParticle particle_j{kStage ? staged_mass[slot] : mass[j],
                                    kStage ? staged_density[slot] : p.density[j],
                                    p.pressure[j],
                                    kStage ? staged_sound_speed[slot] : p.sound_speed[j],
                                    p.energy[j],
                                    kStage ? staged_pressure_term[slot] : pressure_term[j],
                                    kStage ? staged_volume[slot] : volume[j],
                                    kExtended ? alpha[j] : 0.0,
                                    kVolume ? inverse_mass[j] : 0.0};
      const PairGeometry<double> geometry =
          kStage ? PairGeometry<double>{staged_gradient_factor[slot],
                                        staged_inverse_denominator[slot], staged_inverse[slot],
                                        kInterface != kPlainPairs ? staged_r[slot] : 0.0}
                 : GeometryOf(r2, hbar, inside, particle_i.density, particle_j.density);
      const double gradient_factor = geometry.gradient_factor;
      const double inverse_denominator = geometry.inverse_denominator;
      const double inverse = geometry.inverse;
      const double r = geometry.r;  // (read by the interface pairs only)
      const double dvx = vxi - (kStage ? staged_vx[slot] : p.vx[j]);
      const double dvy = vyi - (kStage ? staged_vy[slot] : p.vy[j]);
      const double dvz = vzi - (kStage ? staged_vz[slot] : p.vz[j]);
      const double v_dot_x = dvx * dx + dvy * dy + dvz * dz;
      PairRates rates = FluidPairRatesOf<kHeat, kExtended, kVolume>(particle_i, particle_j, r2,
                                                                    v_dot_x, hbar, gradient_factor,
                                                                    inverse_denominator, viscosity);
      // A pair of two materials (kRiemannPairs, kVolumePairs): the acoustic Riemann problem along
      // x_ij gives p* and u*; what the pair's rates become, and, with rings or shells, the share
      // of the whole-mass energy exchange that the correction G would have returned (below).
      const bool cross = kInterface != kPlainPairs && material[j] != material_i;
      double interface_leftover = 0.0;
      if constexpr (kInterface != kPlainPairs) {
        const double inverse_r = hbar * inverse;  // 1 / r
        const double vi_dot_d = vxi * dx + vyi * dy + vzi * dz;
        const double u_i = vi_dot_d * inverse_r, u_j = (vi_dot_d - v_dot_x) * inverse_r;
        const double z_i = particle_i.density * particle_i.sound_speed;
        const double z_j = particle_j.density * particle_j.sound_speed;
        const double rho2_i = particle_i.density * particle_i.density;
        const double rho2_j = particle_j.density * particle_j.density;
        const double inverse_both = 1.0 / ((z_i + z_j) * rho2_i * rho2_j);
        const double inverse_z = rho2_i * rho2_j * inverse_both;
        // p* times 1/rho_i^2 + 1/rho_j^2 (kRiemannPairs) or 2 / (rho_i rho_j) (kVolumePairs).
        const double pressure_weight =
            (kInterface == kVolumePairs ? 2.0 * particle_i.density * particle_j.density
                                        : rho2_i + rho2_j) *
            (z_i + z_j) * inverse_both;
        const double p_star_raw =
            (z_i * particle_j.pressure + z_j * particle_i.pressure + z_i * z_j * (u_j - u_i)) *
            inverse_z;
        const double p_star = p_star_raw > 0.0 ? p_star_raw : 0.0;  // no tension across
        const double u_star =
            (z_i * u_i + z_j * u_j + particle_j.pressure - particle_i.pressure) * inverse_z;
        const double pair_pressure = p_star * pressure_weight;
        const double grad_r = gradient_factor * r;  // grad_i W . x_ij / r
        const double half_viscous_work = 0.5 * rates.viscous * gradient_factor * v_dot_x;
        const double force_factor = pair_pressure + rates.viscous;
        const double energy_i = pair_pressure * grad_r * (u_i - u_star) + half_viscous_work;
        const double energy_j = pair_pressure * grad_r * (u_star - u_j) + half_viscous_work;
        if constexpr (kWeighted) {
          // M_i de_i + M_j de_j + M_i v_i.a_i + M_j v_j.a_j = m_i m_j (1/w_i - 1/w_j)
          // (E_i - F_ij grad W . v_i) with de_i = m_j E_i: returned half to each side.
          const double leftover = (inverse_weight_i - inverse_weight[j]) *
                                  (energy_i - force_factor * gradient_factor * vi_dot_d);
          interface_leftover = cross ? -0.5 * leftover : 0.0;
        }
        rates.force_factor = cross ? force_factor : rates.force_factor;
        rates.energy_rate_i = cross ? particle_j.mass * energy_i : rates.energy_rate_i;
        rates.energy_rate_j = cross ? particle_i.mass * energy_j : rates.energy_rate_j;
        rates.density_rate_i =
            cross ? 2.0 * particle_i.density * particle_j.volume * grad_r * (u_i - u_star)
                  : rates.density_rate_i;
        rates.density_rate_j =
            cross ? 2.0 * particle_j.density * particle_i.volume * grad_r * (u_star - u_j)
                  : rates.density_rate_j;
      }
      const double mu = inside ? rates.mu : 0.0;
      const double force_i = -particle_j.mass * rates.force_factor * gradient_factor;
      acc_x += force_i * dx;
      acc_y += force_i * dy;
      acc_z += force_i * dz;
      drho_i += rates.density_rate_i;
      de_i += rates.energy_rate_i;
      mu_i = mu > mu_i ? mu : mu_i;
      if constexpr (kWeighted) {
        // G_i += m_j (w_i / w_j - 1) (p_j / rho_j^2 + Pi_ij / 2) grad_i W_ij, and the j side
        // (the volume form: p_j V_j^2 / (m_i m_j) for p_j / rho_j^2, as in the pair terms).
        const double half_viscous = 0.5 * rates.viscous;
        const double same = cross ? 0.0 : 1.0;  // a two-material pair returns its share above
        const double term_i = same * particle_j.mass * (weight_i * inverse_weight[j] - 1.0) *
                              (rates.pressure_j + half_viscous) * gradient_factor;
        conservative_energy_i += particle_j.mass * weight_i * interface_leftover;
        correction_x_i += term_i * dx;
        correction_y_i += term_i * dy;
        // dv_r/dr: -sum_j V_j (v_r,i - v_r,j) dW/dr_i, and the j side (the same product).
        const double radial_term = -dvx * dx * gradient_factor;
        radial_gradient_i += particle_j.volume * radial_term;
        if constexpr (kHalf) {
          const double term_j = same * particle_i.mass * (weight[j] * inverse_weight_i - 1.0) *
                                (rates.pressure_i + half_viscous) * gradient_factor;
          const double conservative_j = particle_i.mass * weight[j] * interface_leftover;
          const double radial_j = particle_i.volume * radial_term;
          if constexpr (kDefer) {
            deferred_conservative[slot] = conservative_j;
            deferred_radial[slot] = radial_j;
            deferred_correction_x[slot] = -(term_j * dx);  // (a - b is a + (-b) exactly)
            deferred_correction_y[slot] = -(term_j * dy);
          } else {
            conservative_energy[j] += conservative_j;
            radial_gradient[j] += radial_j;
            correction_sum_x[j] -= term_j * dx;
            correction_sum_y[j] -= term_j * dy;
          }
        }
      }
      if constexpr (kHalf) {
        const double force_j = particle_i.mass * rates.force_factor * gradient_factor;
        if constexpr (kDefer) {
          deferred_ax[slot] = force_j * dx;
          deferred_ay[slot] = force_j * dy;
          deferred_az[slot] = force_j * dz;
          deferred_density[slot] = rates.density_rate_j;
          deferred_energy[slot] = rates.energy_rate_j;
          deferred_mu[slot] = mu;
        } else {
          ax[j] += force_j * dx;
          ay[j] += force_j * dy;
          az[j] += force_j * dz;
          density_rate[j] += rates.density_rate_j;
          energy_rate[j] += rates.energy_rate_j;
          max_mu[j] = mu > max_mu[j] ? mu : max_mu[j];
        }
      }
    }
    if constexpr (kDefer) {
      AddRowToRecords(row_index.data(), n_loop, deferred_rows, kWeighted ? 10 : 6, kMuField,
                      &accumulators);
      accumulator_i[0] += acc_x;
      accumulator_i[1] += acc_y;
      accumulator_i[2] += acc_z;
      accumulator_i[3] += drho_i;
      accumulator_i[4] += de_i;
      accumulator_i[kMuField] = mu_i;
      if constexpr (kWeighted) {
        accumulator_i[6] += conservative_energy_i;
        accumulator_i[7] += radial_gradient_i;
        accumulator_i[8] += correction_x_i;
        accumulator_i[9] += correction_y_i;
      }
    } else {
      ax[i] += acc_x;
      ay[i] += acc_y;
      az[i] += acc_z;
      density_rate[i] += drho_i;
      energy_rate[i] += de_i;
      max_mu[i] = mu_i;
      if constexpr (kWeighted) {
        correction_sum_x[i] += correction_x_i;
        correction_sum_y[i] += correction_y_i;
        conservative_energy[i] += conservative_energy_i;
        radial_gradient[i] += radial_gradient_i;
      }
    }
  }
  if constexpr (kDefer) {
    // The records hold the whole sums (and mu from 0): the arrays take them (ComputeFluidRates
    // leaves the rate arrays unset for this path).
    double* outputs[10] = {ax,
                           ay,
                           az,
                           density_rate,
                           energy_rate,
                           max_mu,
                           conservative_energy,
                           radial_gradient,
                           correction_sum_x,
                           correction_sum_y};
    UnpackRecords(accumulators, particles.size(), kWeighted ? 10 : 6, outputs);
  }
  // The ring and shell forms' energy equation: the pair terms above use the area masses m, so
  // they exchange sum_ij (M_j m_i - M_i m_j) (p_j/rho_j^2 + Pi_ij/2) v_i . grad_i W_ij of energy
  // between kinetic and internal that no pair returns (M = m / w, the whole masses); de_i/dt =
  // -v_i . G_i returns it exactly, and is -k p v_r / (rho r) (the divergence's hoop part) in the
  // bulk; stored with the two-material pairs' shares for AddGeometricTerms, which applies it
  // (fully, or blended next to the axis). docs/theory/sph.md, "Reduced dimensions".
  if constexpr (kWeighted) {
    for (std::size_t i = 0; i < n_owned; ++i) {
      conservative_energy[i] -= p.vx[i] * correction_sum_x[i] + p.vy[i] * correction_sum_y[i];
    }
  }
}

// The mixed-precision loop (FluidPrecision::kMixed): the standard pair terms of the planar
// geometry over a half list, as FluidRatesLoop computes them (the same functions, instantiated
// for float), with the pair arithmetic and every sum in single precision: per-particle float
// records of the inputs (positions relative to the centre of the particles' bounding box, so
// that their rounding is relative to the extent of this rank's particles, not to the origin),
// rows staged eight neighbours at a time, eight SIMD lanes per pass, and float records of the
// sums, converted to the double rate arrays at the end. The state, the integration and the
// neighbour search stay in double. A pair's terms still act on both sides with opposite signs,
// but the two sides round their sums separately, so momentum and energy are conserved to float
// round-off of the sums, not to double round-off (docs/theory/sph.md, "Mixed precision").
template <KernelType kType, int kDim>
void MixedPrecisionRatesLoop(const Particles& particles, const NeighbourList& list,
                             const ViscosityParameters& viscosity, FluidRates* rates_out) {
  const FieldPointers p(particles);
  const std::size_t n = particles.size();
  const std::size_t n_owned = list.n_owned();
  const std::int64_t* __restrict offsets = list.offsets.data();
  const std::int32_t* __restrict indices = list.indices.data();
  double centre[3] = {0.0, 0.0, 0.0};
  const double* coordinates[3] = {p.x, p.y, p.z};
  for (int axis = 0; axis < 3 && n > 0; ++axis) {
    const double* __restrict coordinate = coordinates[axis];
    double low = coordinate[0], high = coordinate[0];
#pragma omp simd reduction(min : low) reduction(max : high)
    for (std::size_t i = 0; i < n; ++i) {
      low = coordinate[i] < low ? coordinate[i] : low;
      high = coordinate[i] > high ? coordinate[i] : high;
    }
    centre[axis] = 0.5 * (low + high);
  }
  // The records: x, y, z (from the centre), h, vx, vy, vz, m | rho, c, p / rho^2, m / rho.
  constexpr int kInputs = 12;
  rates_out->single_scratch.resize(2 * n);
  double* __restrict pressure_terms = rates_out->single_scratch.data();
  double* __restrict volumes = pressure_terms + n;
  for (std::size_t i = 0; i < n; ++i) {
    pressure_terms[i] = p.pressure[i] / (p.density[i] * p.density[i]);
    volumes[i] = p.mass[i] / p.density[i];
  }
  PackedRecords<2, float> records(n, &rates_out->single_inputs, false);
  const double* fields[kInputs] = {p.x,  p.y,    p.z,       p.h,           p.vx,           p.vy,
                                   p.vz, p.mass, p.density, p.sound_speed, pressure_terms, volumes};
  const double shifts[kInputs] = {centre[0], centre[1], centre[2], 0, 0, 0, 0, 0, 0, 0, 0, 0};
  PackRecords(fields, shifts, n, kInputs, &records);
  // The sums: acceleration, density rate, energy rate, mu.
  constexpr int kSums = 6;
  constexpr int kMuField = 5;
  PackedRecords<1, float> sums(n, &rates_out->single_sums, true);
  // A row is computed in chunks of at most kChunk slots (the row padded to whole vectors of
  // eight with i), staged in one block of fixed-size arrays: every buffer of the passes is then
  // at a compile-time offset from one address, which leaves the registers to the arithmetic
  // (with a pointer per buffer, the pair pass spilled some of them to the stack).
  constexpr std::int64_t kChunk = 64;
  struct alignas(32) Chunk {
    float input[kInputs][kChunk];
    float gradient_factor[kChunk], inverse_denominator[kChunk], r2[kChunk];
    float sums[kSums][kChunk];
    std::int32_t index[kChunk];
  };
  const auto chunk_storage = std::make_unique<Chunk>();
  Chunk& chunk = *chunk_storage;
  float* staged_rows[kInputs];
  for (int field = 0; field < kInputs; ++field) staged_rows[field] = chunk.input[field];
  float* deferred_rows[kSums];
  for (int field = 0; field < kSums; ++field) deferred_rows[field] = chunk.sums[field];
  const auto& staged_x = chunk.input[0];
  const auto& staged_y = chunk.input[1];
  const auto& staged_z = chunk.input[2];
  const auto& staged_h = chunk.input[3];
  const auto& staged_vx = chunk.input[4];
  const auto& staged_vy = chunk.input[5];
  const auto& staged_vz = chunk.input[6];
  const auto& staged_mass = chunk.input[7];
  const auto& staged_density = chunk.input[8];
  const auto& staged_sound_speed = chunk.input[9];
  const auto& staged_pressure_term = chunk.input[10];
  const auto& staged_volume = chunk.input[11];
  auto& staged_gradient_factor = chunk.gradient_factor;
  auto& staged_inverse_denominator = chunk.inverse_denominator;
  auto& staged_r2 = chunk.r2;
  auto& deferred_ax = chunk.sums[0];
  auto& deferred_ay = chunk.sums[1];
  auto& deferred_az = chunk.sums[2];
  auto& deferred_density = chunk.sums[3];
  auto& deferred_energy = chunk.sums[4];
  auto& deferred_mu = chunk.sums[kMuField];
  const float sigma = static_cast<float>(KernelNormalisation(kType, kDim));
  const float epsilon = static_cast<float>(viscosity.epsilon);
  for (std::size_t i = 0; i < n_owned; ++i) {
    const float* record_i = records.record(i);
    const PairParticleOf<float> particle_i{record_i[7], record_i[8],  0.0f,        record_i[9],
                                           0.0f,        record_i[10], record_i[11]};
    const float xi = record_i[0], yi = record_i[1], zi = record_i[2], hi = record_i[3];
    const float vxi = record_i[4], vyi = record_i[5], vzi = record_i[6];
    float* __restrict sums_i = sums.record(i);
    float acc_x = 0.0f, acc_y = 0.0f, acc_z = 0.0f, drho_i = 0.0f, de_i = 0.0f;
    float mu_i = sums_i[kMuField];
    const std::int64_t row_begin = offsets[i], row_end = offsets[i + 1];
    const std::int64_t n_row = row_end - row_begin;
    const std::int64_t n_loop = (n_row + 7) / 8 * 8;  // padded with i (exact zeros, as above)
    for (std::int64_t begin = 0; begin < n_loop; begin += kChunk) {
      const std::int64_t n_chunk = std::min(kChunk, n_loop - begin);
      const std::int64_t n_listed = std::clamp<std::int64_t>(n_row - begin, 0, n_chunk);
      CopyPaddedRow(indices + row_begin + begin, n_listed, n_chunk, static_cast<std::int32_t>(i),
                    chunk.index);
      StageRow(records, chunk.index, n_chunk, kInputs, staged_rows);
#pragma omp simd
      for (std::int64_t slot = 0; slot < n_chunk; ++slot) {
        const float dx = xi - staged_x[slot], dy = yi - staged_y[slot], dz = zi - staged_z[slot];
        const float r2 = dx * dx + dy * dy + dz * dz;
        const float hbar = 0.5f * (hi + staged_h[slot]);
        const PairGeometry<float> geometry =
            PairGeometryOf<kType, kDim>(r2, hbar, InsideSupport(r2, hbar), particle_i.density,
                                        staged_density[slot], sigma, epsilon);
        staged_gradient_factor[slot] = geometry.gradient_factor;
        staged_inverse_denominator[slot] = geometry.inverse_denominator;
        staged_r2[slot] = r2;
      }
#pragma omp simd reduction(+ : acc_x, acc_y, acc_z, drho_i, de_i) reduction(max : mu_i)
      for (std::int64_t slot = 0; slot < n_chunk; ++slot) {
        const float dx = xi - staged_x[slot], dy = yi - staged_y[slot], dz = zi - staged_z[slot];
        const float r2 = staged_r2[slot];
        const float hbar = 0.5f * (hi + staged_h[slot]);
        const PairParticleOf<float> particle_j{
            staged_mass[slot],          staged_density[slot], 0.0f, staged_sound_speed[slot], 0.0f,
            staged_pressure_term[slot], staged_volume[slot]};
        const float gradient_factor = staged_gradient_factor[slot];
        const float v_dot_x = (vxi - staged_vx[slot]) * dx + (vyi - staged_vy[slot]) * dy +
                              (vzi - staged_vz[slot]) * dz;
        const PairRatesOf<float> rates = FluidPairRatesOf<false, false, false, float>(
            particle_i, particle_j, r2, v_dot_x, hbar, gradient_factor,
            staged_inverse_denominator[slot], viscosity);
        const float mu = gradient_factor != 0.0f ? rates.mu : 0.0f;  // (inside the support)
        const float force_i = -particle_j.mass * rates.force_factor * gradient_factor;
        acc_x += force_i * dx;
        acc_y += force_i * dy;
        acc_z += force_i * dz;
        drho_i += rates.density_rate_i;
        de_i += rates.energy_rate_i;
        mu_i = mu > mu_i ? mu : mu_i;
        const float force_j = particle_i.mass * rates.force_factor * gradient_factor;
        deferred_ax[slot] = force_j * dx;
        deferred_ay[slot] = force_j * dy;
        deferred_az[slot] = force_j * dz;
        deferred_density[slot] = rates.density_rate_j;
        deferred_energy[slot] = rates.energy_rate_j;
        deferred_mu[slot] = mu;
      }
      AddRowToRecords(chunk.index, n_chunk, deferred_rows, kSums, kMuField, &sums);
    }
    sums_i[0] += acc_x;
    sums_i[1] += acc_y;
    sums_i[2] += acc_z;
    sums_i[3] += drho_i;
    sums_i[4] += de_i;
    sums_i[kMuField] = mu_i;
  }
  double* outputs[kSums] = {rates_out->ax.data(),          rates_out->ay.data(),
                            rates_out->az.data(),          rates_out->density_rate.data(),
                            rates_out->energy_rate.data(), rates_out->max_mu.data()};
  UnpackRecords(sums, n, kSums, outputs);
}

// The loop with the extras the state needs: ring or shell weights in the axisymmetric and
// spherical forms (1D and 2D only), switch alphas with -sph_av_switch, else none.
template <KernelType kType, int kDim, bool kHalf, bool kHeat, bool kVolume, int kInterface>
void FluidRatesLoopForExtras(const Particles& p, const NeighbourList& list,
                             const ViscosityParameters& viscosity, FluidRates* rates,
                             GeometryTerms* terms) {
  if constexpr (kDim < 3) {
    if (p.geometry != Geometry::kPlanar) {
      FluidRatesLoop<kType, kDim, kHalf, kHeat, kRingsAndShells, kVolume, kInterface>(
          p, list, viscosity, rates, terms);
      return;
    }
  }
  if (viscosity.use_switch) {
    FluidRatesLoop<kType, kDim, kHalf, kHeat, kSwitchAlphas, kVolume, kInterface>(
        p, list, viscosity, rates, terms);
  } else {
    FluidRatesLoop<kType, kDim, kHalf, kHeat, kNoExtras, kVolume, kInterface>(p, list, viscosity,
                                                                              rates, terms);
  }
}

template <KernelType kType, bool kHalf, bool kHeat, bool kVolume, int kInterface>
void FluidRatesLoopForDim(int dim, const Particles& p, const NeighbourList& list,
                          const ViscosityParameters& viscosity, FluidRates* rates,
                          GeometryTerms* terms) {
  if (dim == 1)
    FluidRatesLoopForExtras<kType, 1, kHalf, kHeat, kVolume, kInterface>(p, list, viscosity, rates,
                                                                         terms);
  if (dim == 2)
    FluidRatesLoopForExtras<kType, 2, kHalf, kHeat, kVolume, kInterface>(p, list, viscosity, rates,
                                                                         terms);
  if (dim == 3)
    FluidRatesLoopForExtras<kType, 3, kHalf, kHeat, kVolume, kInterface>(p, list, viscosity, rates,
                                                                         terms);
}

// An interface treatment has no artificial heat (the caller refuses the combination).
template <KernelType kType, bool kVolume, int kInterface>
void FluidRatesLoopForKernel(int dim, const Particles& p, const NeighbourList& list,
                             const ViscosityParameters& viscosity, FluidRates* rates,
                             GeometryTerms* terms) {
  const bool heat = kInterface == kPlainPairs && viscosity.heat > 0.0;
  if (list.half && !heat)
    FluidRatesLoopForDim<kType, true, false, kVolume, kInterface>(dim, p, list, viscosity, rates,
                                                                  terms);
  if (list.half && heat)
    FluidRatesLoopForDim<kType, true, kInterface == kPlainPairs, kVolume, kInterface>(
        dim, p, list, viscosity, rates, terms);
  if (!list.half && !heat)
    FluidRatesLoopForDim<kType, false, false, kVolume, kInterface>(dim, p, list, viscosity, rates,
                                                                   terms);
  if (!list.half && heat)
    FluidRatesLoopForDim<kType, false, kInterface == kPlainPairs, kVolume, kInterface>(
        dim, p, list, viscosity, rates, terms);
}

// Summation density rho_i = m_i W(0, h_i) + sum_j m_j W(r_ij, hbar_ij) over the list, or with
// m_i for m_j (kVolume: rho_i = m_i sigma_i); branch free SIMD inner loop as in FluidRatesLoop
// (W vanishes beyond the support by construction).
template <KernelType kType, int kDim, bool kHalf, bool kVolume>
void SummationDensityLoop(const Particles& particles, const NeighbourList& list,
                          double* __restrict density) {
  const FieldPointers p(particles);
  const double sigma = KernelNormalisation(kType, kDim);
  const std::size_t n_owned = list.n_owned();
  const std::int64_t* __restrict offsets = list.offsets.data();
  const std::int32_t* __restrict indices = list.indices.data();
  std::vector<double> area_masses;
  const double* __restrict mass = PairMasses(particles, &area_masses);
  constexpr bool kDefer = kHalf && !kSimdGatherScatter;  // as in FluidRatesLoop
  RowBuffers buffers(list.offsets, kDefer ? 1 : 0);
  double* __restrict deferred_density = buffers.field(0);
  for (std::size_t i = 0; i < n_owned; ++i) {
    const double xi = p.x[i], yi = p.y[i], zi = p.z[i], hi = p.h[i], mi = mass[i];
    double rho_i = mi * sigma * InversePower(1.0 / hi, kDim) * KernelShape<kType>(0.0, kDim);
    const std::int64_t row_begin = offsets[i], row_end = offsets[i + 1];
#pragma omp simd reduction(+ : rho_i)
    for (std::int64_t k = row_begin; k < row_end; ++k) {
      const std::int32_t j = indices[k];
      const double dx = xi - p.x[j], dy = yi - p.y[j], dz = zi - p.z[j];
      const double hbar = 0.5 * (hi + p.h[j]);
      const double r2 = dx * dx + dy * dy + dz * dz;
      const double inverse_h = 1.0 / hbar;
      const double w = sigma * InversePower(inverse_h, kDim) *
                       KernelShape<kType>(std::sqrt(r2) * inverse_h, kDim);
      rho_i += (kVolume ? mi : mass[j]) * w;
      if constexpr (kDefer) {
        deferred_density[k - row_begin] = (kVolume ? mass[j] : mi) * w;
      } else if constexpr (kHalf) {
        density[j] += (kVolume ? mass[j] : mi) * w;
      }
    }
    if constexpr (kDefer) {
      for (std::int64_t k = row_begin; k < row_end; ++k) {
        density[indices[k]] += deferred_density[k - row_begin];
      }
    }
    density[i] += rho_i;
  }
}

template <KernelType kType, bool kVolume>
void SummationDensityForDim(int dim, const Particles& p, const NeighbourList& list,
                            double* density) {
  if (list.half) {
    if (dim == 1) SummationDensityLoop<kType, 1, true, kVolume>(p, list, density);
    if (dim == 2) SummationDensityLoop<kType, 2, true, kVolume>(p, list, density);
    if (dim == 3) SummationDensityLoop<kType, 3, true, kVolume>(p, list, density);
  } else {
    if (dim == 1) SummationDensityLoop<kType, 1, false, kVolume>(p, list, density);
    if (dim == 2) SummationDensityLoop<kType, 2, false, kVolume>(p, list, density);
    if (dim == 3) SummationDensityLoop<kType, 3, false, kVolume>(p, list, density);
  }
}

template <bool kVolume, int kInterface>
void FluidRatesForForm(const Particles& particles, const NeighbourList& list, KernelType kernel,
                       const ViscosityParameters& viscosity, FluidRates* rates,
                       GeometryTerms* terms) {
  if (kernel == KernelType::kCubicSpline) {
    FluidRatesLoopForKernel<KernelType::kCubicSpline, kVolume, kInterface>(
        particles.dim, particles, list, viscosity, rates, terms);
  } else {
    FluidRatesLoopForKernel<KernelType::kWendlandC2, kVolume, kInterface>(
        particles.dim, particles, list, viscosity, rates, terms);
  }
}

template <bool kVolume>
void SummationDensityForForm(const Particles& particles, const NeighbourList& list,
                             KernelType kernel, double* density) {
  if (kernel == KernelType::kCubicSpline) {
    SummationDensityForDim<KernelType::kCubicSpline, kVolume>(particles.dim, particles, list,
                                                              density);
  } else {
    SummationDensityForDim<KernelType::kWendlandC2, kVolume>(particles.dim, particles, list,
                                                             density);
  }
}

}  // namespace

bool MixedPrecisionApplies(const Particles& particles, const NeighbourList& list,
                           const ViscosityParameters& viscosity, PairForm form) {
  return list.half && particles.geometry == Geometry::kPlanar && form == PairForm::kStandard &&
         !(viscosity.heat > 0.0) && !viscosity.use_switch;
}

void ComputeFluidRates(const Particles& particles, const NeighbourList& list, KernelType kernel,
                       const ViscosityParameters& viscosity, FluidRates* rates, PairForm form,
                       AxisForm axis_form, FluidPrecision precision) {
  const std::size_t n = particles.size();
  const bool mixed = precision == FluidPrecision::kMixed;
  if (mixed && !MixedPrecisionApplies(particles, list, viscosity, form)) {
    throw std::invalid_argument(
        "ComputeFluidRates: the mixed-precision loop needs a half list, the planar geometry, the "
        "standard pair form, no artificial heat and no viscosity switch");
  }
  const bool written_whole = mixed || SumsInRecords(list.half);
  for (auto* field : {&rates->ax, &rates->ay, &rates->az, &rates->density_rate, &rates->energy_rate,
                      &rates->max_mu}) {
    if (written_whole) {
      field->resize(n);
    } else {
      field->assign(n, 0.0);
    }
  }
  if (mixed) {
    const int dim = particles.dim;
    if (kernel == KernelType::kCubicSpline) {
      if (dim == 1)
        MixedPrecisionRatesLoop<KernelType::kCubicSpline, 1>(particles, list, viscosity, rates);
      if (dim == 2)
        MixedPrecisionRatesLoop<KernelType::kCubicSpline, 2>(particles, list, viscosity, rates);
      if (dim == 3)
        MixedPrecisionRatesLoop<KernelType::kCubicSpline, 3>(particles, list, viscosity, rates);
    } else {
      if (dim == 1)
        MixedPrecisionRatesLoop<KernelType::kWendlandC2, 1>(particles, list, viscosity, rates);
      if (dim == 2)
        MixedPrecisionRatesLoop<KernelType::kWendlandC2, 2>(particles, list, viscosity, rates);
      if (dim == 3)
        MixedPrecisionRatesLoop<KernelType::kWendlandC2, 3>(particles, list, viscosity, rates);
    }
    return;
  }
  GeometryTerms terms;
  if (form == PairForm::kVolume) {
    FluidRatesForForm<true, kPlainPairs>(particles, list, kernel, viscosity, rates, &terms);
  } else if (form == PairForm::kInterfaceRiemann) {
    FluidRatesForForm<false, kRiemannPairs>(particles, list, kernel, viscosity, rates, &terms);
  } else if (form == PairForm::kInterfaceVolume) {
    FluidRatesForForm<false, kVolumePairs>(particles, list, kernel, viscosity, rates, &terms);
  } else {
    FluidRatesForForm<false, kPlainPairs>(particles, list, kernel, viscosity, rates, &terms);
  }
  AddGeometricTerms(particles, axis_form, terms, rates);
}

void AddOutsidePressure(const Particles& particles, const NeighbourList& list, KernelType kernel,
                        PairForm form, double outside_pressure, const std::vector<char>& near_open,
                        FluidRates* rates, std::array<std::vector<double>, 3>* added) {
  const std::size_t n_owned = list.n_owned();
  for (auto& component : *added) component.assign(n_owned, 0.0);
  std::vector<double> area_masses;
  const double* mass = PairMasses(particles, &area_masses);
  const Kernel w{kernel, particles.dim};
  const double* x[3] = {particles.x.data(), particles.y.data(), particles.z.data()};
  const auto& h = particles.smoothing_length;
  const auto& rho = particles.density;
  const auto& material = particles.material;
  // The pair's weight w_ij of the pressure terms (see the header).
  auto weight = [&](std::size_t i, std::size_t j) {
    if (form == PairForm::kVolume) {
      const double v_i = mass[i] / rho[i], v_j = mass[j] / rho[j];
      return (v_i * v_i + v_j * v_j) / (mass[i] * mass[j]);
    }
    if (form == PairForm::kInterfaceVolume && material[i] != material[j]) {
      return 2.0 / (rho[i] * rho[j]);
    }
    return 1.0 / (rho[i] * rho[i]) + 1.0 / (rho[j] * rho[j]);
  };
  for (std::size_t i = 0; i < n_owned; ++i) {
    const bool mark_i = near_open[i] != 0;
    for (std::int64_t k = list.offsets[i]; k < list.offsets[i + 1]; ++k) {
      const std::size_t j = static_cast<std::size_t>(list.indices[k]);
      const bool mark_j = list.half && j < n_owned && near_open[j] != 0;
      if (!mark_i && !mark_j) continue;
      double d[3] = {0, 0, 0}, r2 = 0.0;
      for (int axis = 0; axis < particles.dim; ++axis) {
        d[axis] = x[axis][i] - x[axis][j];
        r2 += d[axis] * d[axis];
      }
      const double hbar = 0.5 * (h[i] + h[j]);
      if (!(r2 > 0.0) || r2 >= kKernelSupport * kKernelSupport * hbar * hbar) continue;
      // p_o w_ij grad_i W_ij, times m_j on i and -m_i on j.
      const double factor = outside_pressure * weight(i, j) * w.GradientFactor(std::sqrt(r2), hbar);
      for (int axis = 0; axis < particles.dim; ++axis) {
        if (mark_i) (*added)[axis][i] += mass[j] * factor * d[axis];
        if (mark_j) (*added)[axis][j] -= mass[i] * factor * d[axis];
      }
    }
  }
  std::vector<double>* acceleration[3] = {&rates->ax, &rates->ay, &rates->az};
  for (int axis = 0; axis < particles.dim; ++axis) {
    for (std::size_t i = 0; i < n_owned; ++i) (*acceleration[axis])[i] += (*added)[axis][i];
  }
}

void ComputeSummationDensity(const Particles& particles, const NeighbourList& list,
                             KernelType kernel, std::vector<double>* density, PairForm form) {
  density->assign(particles.size(), 0.0);
  if (form == PairForm::kVolume) {
    SummationDensityForForm<true>(particles, list, kernel, density->data());
  } else {
    SummationDensityForForm<false>(particles, list, kernel, density->data());
  }
}

}  // namespace undex::sph
