// The SPH fluid pair interaction: one pure function giving both particles' contributions to
// dv/dt, de/dt and drho/dt (Monaghan 1992, Ann. Rev. Astron. Astrophys. 30, eqs. 2.4, 2.10,
// 2.11, 4.1; artificial heat conduction after Price 2008, J. Comput. Phys. 227, eq. 28).
//   a_i     += -m_j (p_i/rho_i^2 + p_j/rho_j^2 + Pi_ij) grad_i W_ij
//   de_i/dt += m_j (p_i/rho_i^2 + Pi_ij/2) v_ij . grad_i W_ij + heat conduction
//   drho_i  += rho_i (m_j / rho_j) v_ij . grad_i W_ij   (continuity, the rho_i V_j form)
// with W_ij = W(r_ij, hbar_ij), hbar = (h_i + h_j)/2, and the Monaghan viscosity
//   Pi_ij = (-alpha cbar mu + beta mu^2) / rhobar, mu = hbar v_ij.x_ij / (r^2 + eps hbar^2)
// for approaching pairs (v_ij.x_ij < 0), else 0. The j-side terms follow by antisymmetry of
// grad W, so momentum and total energy are conserved pair by pair.
// Axisymmetric and spherical forms (docs/theory/sph.md "Reduced dimensions"): m are the area
// masses m / (c r^k) of the rings or shells, the same pair terms act in the r-z (or r) plane,
// and the loops add the geometric terms; the viscosity switch (kExtended) gives each particle
// its own alpha.
#pragma once
#include <cmath>

namespace undex::sph {

struct ViscosityParameters {
  double alpha = 1.0;     // linear (bulk) coefficient
  double beta = 2.0;      // quadratic (von Neumann-Richtmyer) coefficient
  double epsilon = 0.01;  // keeps mu finite as r -> 0
  double heat = 0.0;      // artificial heat conduction coefficient alpha_u (0 = off)
  // Viscosity switch (Morris & Monaghan 1997, J. Comput. Phys. 136): each particle carries its
  // own alpha_i in [alpha_min, alpha], raised by compression and decaying over h / (decay c)
  // elsewhere; a pair uses (alpha_i + alpha_j) / 2.
  bool use_switch = false;
  double alpha_min = 0.1;
  double decay = 0.2;
};

// One side of the pair: the particle's own state, in the loop's arithmetic type T (double, or
// float in the mixed-precision loop, fluid_rates.hpp FluidPrecision).
template <class T>
struct PairParticleOf {
  T mass, density, pressure, sound_speed, energy;
  T pressure_term;     // p / rho^2 (precomputed once per particle by the loops)
  T volume;            // m / rho (likewise)
  T alpha = 0;         // the particle's viscosity alpha_i (kExtended)
  T inverse_mass = 0;  // 1 / m (kVolume)
};
using PairParticle = PairParticleOf<double>;

inline PairParticle MakePairParticle(double mass, double density, double pressure,
                                     double sound_speed, double energy) {
  return {mass,          density, pressure, sound_speed, energy, pressure / (density * density),
          mass / density};
}

template <class T>
struct PairRatesOf {
  // a_i += -m_j * force_factor * grad_i W, a_j += +m_i * force_factor * grad_i W
  T force_factor;
  T viscous;         // Pi_ij
  T energy_rate_i;   // de_i/dt contribution
  T energy_rate_j;   // de_j/dt contribution
  T density_rate_i;  // drho_i/dt contribution (continuity)
  T density_rate_j;  // drho_j/dt contribution
  T mu;              // |mu_ij| of the viscosity (0 for receding pairs), for the time step
  T pressure_i;      // the pressure terms used: p / rho^2 of each side (kVolume: the
  T pressure_j;      // p V^2 / (m_i m_j) that stands for it)
};
using PairRates = PairRatesOf<double>;

// dx = x_i - x_j, dv = v_i - v_j, grad_i W_ij = gradient_factor * dx (see kernels.hpp).
// Branch free (the viscosity uses min(v_ij.x_ij, 0), which is zero for receding pairs) so that
// pair loops vectorise; kHeat selects the artificial heat conduction term at compile time.
// Every pair quantity is symmetric in (i, j) bit for bit (sums of the two sides, products of dx
// and dv, which both change sign), so a full-list loop gets exactly opposite pair forces.
// r2 = |x_ij|^2 and v_dot_x = v_ij . x_ij are passed in (the loops have them as scalars), and
// inverse_denominator = 1 / ViscosityDenominator(...): a loop can fold that division into its
// kernel's, so that a pair costs one division.
inline double ViscosityDenominator(double r2, double hbar, double rho_bar,
                                   const ViscosityParameters& viscosity) {
  return (r2 + viscosity.epsilon * hbar * hbar) * rho_bar;  // (r^2 + eps hbar^2) rhobar
}

// kExtended: the pair has per-particle viscosity alphas (the switch); otherwise alpha is
// viscosity.alpha. kVolume: pressure_term is p V^2 (V = m / rho) and the pressure part is the
// number-density form of Hu & Adams (2006), a_i += -(p_i V_i^2 + p_j V_j^2) grad_i W / m_i:
// written as the standard form's m_j (...) with p_i V_i^2 / (m_i m_j) for p_i / rho_i^2, which
// also gives the matching de_i/dt = (p_i V_i^2 / m_i) v_ij . grad_i W (fluid_rates.hpp, PairForm).
// T is the arithmetic type (the viscosity parameters are rounded to it); with double the
// constants are exact and the results those of the double expressions.
template <bool kHeat, bool kExtended = false, bool kVolume = false, class T = double>
inline PairRatesOf<T> FluidPairRatesOf(const PairParticleOf<T>& pi, const PairParticleOf<T>& pj,
                                       T r2, T v_dot_x, T hbar, T gradient_factor,
                                       T inverse_denominator,
                                       const ViscosityParameters& viscosity) {
  const T half = T(0.5);
  const T v_dot_grad = gradient_factor * v_dot_x;        // v_ij . grad_i W_ij
  const T approach = (v_dot_x < T(0) ? v_dot_x : T(0));  // v_ij . x_ij if approaching, else 0
  const T c_bar = half * (pi.sound_speed + pj.sound_speed);
  const T rho_bar = half * (pi.density + pj.density);
  const T smoothing_term = r2 + T(viscosity.epsilon) * hbar * hbar;
  const T mu = hbar * approach * rho_bar * inverse_denominator;  // hbar v.x / (r^2+eps h^2)
  const T inverse_rho_bar = smoothing_term * inverse_denominator;
  const T alpha = kExtended ? half * (pi.alpha + pj.alpha) : T(viscosity.alpha);
  const T pi_ij = (-alpha * c_bar * mu + T(viscosity.beta) * mu * mu) * inverse_rho_bar;
  const T pair_scale = kVolume ? pi.inverse_mass * pj.inverse_mass : T(1);
  const T pressure_i = kVolume ? pi.pressure_term * pair_scale : pi.pressure_term;
  const T pressure_j = kVolume ? pj.pressure_term * pair_scale : pj.pressure_term;
  PairRatesOf<T> rates;
  rates.viscous = pi_ij;
  rates.force_factor = pressure_i + pressure_j + pi_ij;
  rates.energy_rate_i = pj.mass * (pressure_i + half * pi_ij) * v_dot_grad;
  rates.energy_rate_j = pi.mass * (pressure_j + half * pi_ij) * v_dot_grad;
  rates.density_rate_i = pi.density * pj.volume * v_dot_grad;
  rates.density_rate_j = pj.density * pi.volume * v_dot_grad;
  rates.mu = -mu;  // mu <= 0
  rates.pressure_i = pressure_i;
  rates.pressure_j = pressure_j;
  if constexpr (kHeat) {
    // du_i/dt += m_j alpha_u v_sig (u_i - u_j) / rhobar * (xhat . grad_i W), with
    // v_sig = sqrt(|p_i - p_j| / rhobar); xhat . grad_i W = gradient_factor * r <= 0.
    const T signal = std::sqrt(std::abs(pi.pressure - pj.pressure) * inverse_rho_bar);
    const T conduction = T(viscosity.heat) * signal * (pi.energy - pj.energy) * inverse_rho_bar *
                         gradient_factor * std::sqrt(r2);
    rates.energy_rate_i += pj.mass * conduction;
    rates.energy_rate_j -= pi.mass * conduction;
  }
  return rates;
}

inline PairRates FluidPairRates(const PairParticle& pi, const PairParticle& pj, const double dx[3],
                                const double dv[3], double hbar, double gradient_factor,
                                const ViscosityParameters& viscosity) {
  const double r2 = dx[0] * dx[0] + dx[1] * dx[1] + dx[2] * dx[2];
  const double v_dot_x = dv[0] * dx[0] + dv[1] * dx[1] + dv[2] * dx[2];
  const double inverse_denominator =
      1.0 / ViscosityDenominator(r2, hbar, 0.5 * (pi.density + pj.density), viscosity);
  return viscosity.heat > 0.0 ? FluidPairRatesOf<true>(pi, pj, r2, v_dot_x, hbar, gradient_factor,
                                                       inverse_denominator, viscosity)
                              : FluidPairRatesOf<false>(pi, pj, r2, v_dot_x, hbar, gradient_factor,
                                                        inverse_denominator, viscosity);
}

}  // namespace undex::sph
