// The fluid right-hand side over a neighbour list: the pair loop (templated on kernel and
// dimension) around FluidPairRates, and the summation density. Not collective; ghosts must be
// current. Accepts a half list (each pair once, both sides updated) or a full list.
#pragma once
#include <array>
#include <vector>

#include "sph/fluid_pair.hpp"
#include "sph/kernels.hpp"
#include "sph/neighbour_list.hpp"
#include "sph/particles.hpp"

namespace undex::sph {

// The form of the pair sums. kStandard: density-weighted (rho_i = sum_j m_j W_ij; pressure term
// m_j (p_i/rho_i^2 + p_j/rho_j^2)). kVolume: the number-density multiphase form of Hu & Adams
// (2006, J. Comput. Phys. 213, eqs. 4 and 8): rho_i = m_i sigma_i, sigma_i = sum_j W_ij, and
// m_i dv_i/dt = -sum_j (p_i V_i^2 + p_j V_j^2) grad_i W_ij, V = m / rho = 1 / sigma, with the
// energy equation m_i de_i/dt = sum_j p_i V_i^2 v_ij . grad_i W_ij that makes the pair exchange
// exactly conservative; the viscosity keeps its pair force m_i m_j Pi_ij grad W. A particle's
// density then does not feel its neighbours' masses, so a density jump on an equal-spacing
// lattice (air on water, 1:800) is in equilibrium under a uniform pressure. Equal masses give
// the standard form. In the ring and shell forms the masses are the area masses and the energy
// correction takes the same substitution (exact; the solver still refuses that combination, see
// docs/theory/sph.md, "Multiphase form").
// kInterfaceRiemann: the standard form, and for a pair of two materials the pressure and
// contact velocity of the acoustic Riemann problem between them along the line of centres
// (Godunov SPH, Parshikov & Medin 2002, J. Comput. Phys. 180): force p*(1/rho_i^2 + 1/rho_j^2),
// work and continuity with each side's velocity relative to u*. No artificial heat with it.
// kInterfaceVolume: the same Riemann pairs with the volume-weighted pressure term 2 p* / (rho_i
// rho_j) for p* (1/rho_i^2 + 1/rho_j^2) (the weighting of Colagrossi & Landrini 2003, J. Comput.
// Phys. 191, eq. 8): each side's pressure gradient is then sum_j V_j (...) grad W / rho_i, so air
// on water at one lattice spacing is in equilibrium under a uniform pressure with continuity
// density, in every geometry, and de_i = (p* / rho_i^2) drho_i holds pair by pair. Through u*
// the water's continuity does not feel the air's motion (the plain volume-weighted terms, with
// v_j in the water's continuity, make the first air rows oscillate against the water's bulk
// modulus, c_eff = sqrt(rho_w c_w^2 / rho_a) ~ 40 km/s, far beyond the CFL step). No
// artificial heat with either.
enum class PairForm : int {
  kStandard = 0,
  kVolume = 1,
  kInterfaceRiemann = 2,
  kInterfaceVolume = 3
};

// The hoop terms of the axisymmetric and spherical forms within 2h of the axis (centre):
// kCompatible takes the hoop rate v_r / r there partly from the kernel estimate of dv_r/dr and
// gives the energy the same dilatation as the density (de = (p / rho^2) drho for the hoop part);
// kConservative keeps the exact v_r / r and the energy correction that conserves the total energy
// exactly, whose hoop work falls to (1 - 2F) of k p / (rho r) next to the axis (F: the kernel's
// share beyond it). Beyond 2h both are the same. docs/theory/sph.md, "Reduced dimensions".
enum class AxisForm : int { kCompatible = 0, kConservative = 1 };

// The arithmetic of the pair loop. kDouble: everything in double. kMixed: the pair terms and
// their sums in single precision (eight SIMD lanes instead of four), the inputs rounded to float
// once per evaluation (positions relative to the centre of the particles' bounding box) and the
// sums converted back to double; the state, the time integration and the neighbour search stay
// in double. For the standard pair form of the planar geometry over a half list, without
// artificial heat or the viscosity switch (MixedPrecisionApplies). Its cost and error:
// docs/performance.md and docs/verification.md, "Mixed precision".
enum class FluidPrecision : int { kDouble = 0, kMixed = 1 };

// Rates of every particle: complete for the owned ones; a ghost's entries hold the j-side terms of
// the pairs listed with it (see ListTranslatedPairsOnce for where they go).
struct FluidRates {
  std::vector<double> ax, ay, az, density_rate, energy_rate, max_mu;
  // Working storage of the pair loops (per-particle packed records of their inputs and sums),
  // kept here so that repeated evaluations into the same rates reuse it.
  std::vector<double> packed_inputs, packed_sums;
  std::vector<float> single_inputs, single_sums;  // (FluidPrecision::kMixed)
  std::vector<double> single_scratch;
};

// Whether the mixed-precision loop covers this evaluation (see FluidPrecision).
bool MixedPrecisionApplies(const Particles& particles, const NeighbourList& list,
                           const ViscosityParameters& viscosity, PairForm form);

// dv/dt (without body forces), de/dt, drho/dt and max |mu| of the owned particles. kMixed where
// MixedPrecisionApplies is false throws std::invalid_argument (the solver refuses such options).
void ComputeFluidRates(const Particles& particles, const NeighbourList& list, KernelType kernel,
                       const ViscosityParameters& viscosity, FluidRates* rates,
                       PairForm form = PairForm::kStandard,
                       AxisForm axis_form = AxisForm::kCompatible,
                       FluidPrecision precision = FluidPrecision::kDouble);

// The pressure p_o outside the open sides of the domain: the particles marked in `near_open`
// (owned; the caller marks those near an open side) get the gauge form of their pressure force,
//   a_i += p_o sum_j m_j w_ij grad_i W_ij,   w_ij = 1/rho_i^2 + 1/rho_j^2 (the form's weight:
//   2 / (rho_i rho_j) for a two-material pair of kInterfaceVolume, (V_i^2 + V_j^2) / (m_i m_j)
//   for kVolume),
// i.e. their pair terms with p - p_o for p, which the missing outside neighbours would have
// balanced; in the interior that sum vanishes to the discretisation error, so it is left out
// there. The energy equation keeps the absolute pressures: the outside does work on the fluid
// (the caller accounts it). `added` gets the acceleration added to each owned particle.
void AddOutsidePressure(const Particles& particles, const NeighbourList& list, KernelType kernel,
                        PairForm form, double outside_pressure, const std::vector<char>& near_open,
                        FluidRates* rates, std::array<std::vector<double>, 3>* added);

// rho_i = m_i W(0, h_i) + sum_j m_j W(r_ij, hbar_ij) (kStandard) or m_i sum_j W(r_ij, hbar_ij)
// with the j = i term W(0, h_i) (kVolume) for the owned particles, into density (resized to
// particles.size(); ghost entries incomplete).
void ComputeSummationDensity(const Particles& particles, const NeighbourList& list,
                             KernelType kernel, std::vector<double>* density,
                             PairForm form = PairForm::kStandard);

}  // namespace undex::sph
