// The number-density (volume) form of the pair sums, Hu & Adams 2006 (PairForm::kVolume): equal
// masses give the standard form; with unequal masses the pair exchange still conserves momentum
// and total energy exactly, also in the ring and shell forms; and a 1:833 density jump (air on
// water) on an equal-spacing lattice under a uniform pressure is in equilibrium, which the standard
// form is not.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>

#include "sph/fluid_rates.hpp"
#include "sph/neighbour_list.hpp"
#include "support/random_particles.hpp"

namespace undex::sph {
namespace {

double LargestOf(const std::vector<double>& values) {
  double largest = 0.0;
  for (const double v : values) largest = std::max(largest, std::fabs(v));
  return largest;
}

TEST(MultiphaseForm, EqualMassesGiveTheStandardForm) {
  for (const int dim : {1, 2, 3}) {
    Particles p = test_support::RandomGas(dim, 300, 300, 5 + dim, [](double) { return 0.8; });
    const ViscosityParameters viscosity{1.0, 2.0, 0.01, 0.3};
    NeighbourList list;
    BuildNeighbourList(p, 2.2, true, &list);
    FluidRates standard, volume;
    ComputeFluidRates(p, list, KernelType::kCubicSpline, viscosity, &standard);
    ComputeFluidRates(p, list, KernelType::kCubicSpline, viscosity, &volume, PairForm::kVolume);
    std::vector<double> density_standard, density_volume;
    ComputeSummationDensity(p, list, KernelType::kCubicSpline, &density_standard);
    ComputeSummationDensity(p, list, KernelType::kCubicSpline, &density_volume, PairForm::kVolume);
    const double scale = LargestOf(standard.ax), energy_scale = LargestOf(standard.energy_rate);
    ASSERT_GT(scale, 0.0);
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      EXPECT_NEAR(volume.ax[i], standard.ax[i], 1e-12 * scale);
      EXPECT_NEAR(volume.ay[i], standard.ay[i], 1e-12 * scale);
      EXPECT_NEAR(volume.az[i], standard.az[i], 1e-12 * scale);
      EXPECT_NEAR(volume.energy_rate[i], standard.energy_rate[i], 1e-12 * energy_scale);
      EXPECT_NEAR(density_volume[i], density_standard[i], 1e-13 * density_standard[i]);
    }
  }
}

// Masses spread over a factor of 1000: sum_i m_i a_i = 0 and sum_i m_i (v_i . a_i + de_i/dt) = 0
// to round-off, with viscosity and artificial heat.
TEST(MultiphaseForm, UnequalMassesConserveMomentumAndEnergy) {
  for (const int dim : {1, 2, 3}) {
    Particles p = test_support::RandomGas(dim, 300, 300, 17 + dim,
                                          [](double u) { return std::pow(10.0, 3.0 * u - 1.5); });
    const ViscosityParameters viscosity{1.0, 2.0, 0.01, 0.3};
    NeighbourList list;
    BuildNeighbourList(p, 2.2, true, &list);
    FluidRates rates;
    ComputeFluidRates(p, list, KernelType::kCubicSpline, viscosity, &rates, PairForm::kVolume);
    double momentum[3] = {0, 0, 0}, momentum_scale = 0.0, power = 0.0, power_scale = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      const double force[3] = {p.mass[i] * rates.ax[i], p.mass[i] * rates.ay[i],
                               p.mass[i] * rates.az[i]};
      const double work = force[0] * p.vx[i] + force[1] * p.vy[i] + force[2] * p.vz[i];
      for (int k = 0; k < 3; ++k) {
        momentum[k] += force[k];
        momentum_scale = std::max(momentum_scale, std::fabs(force[k]));
      }
      power += work + p.mass[i] * rates.energy_rate[i];
      power_scale = std::max(power_scale, std::fabs(work));
    }
    ASSERT_GT(momentum_scale, 0.0);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(momentum[k], 0.0, 1e-12 * momentum_scale);
    EXPECT_NEAR(power, 0.0, 1e-12 * power_scale);
  }
}

// The ring (axisymmetric) and shell (spherical) forms, whose pair sums use the area masses
// m = M / (c r^k): the total energy sum_i M_i (v_i^2/2 + e_i) has a zero rate, for either form of
// the pair terms, through the exact energy correction (docs/theory/sph.md, "Reduced
// dimensions"): everywhere with -sph_axis_form conservative and in the spherical form, and with
// the rings' compatible form (the default) where no particle's kernel reaches the axis (r > 2h);
// with particles within 2h of it that form's hoop terms are not exactly conservative (a
// discretisation error). Without
// artificial heat: its conduction term is conservative in the planar geometry only (m_i
// m_j-weighted, it exchanges energy between rings of different r).
TEST(MultiphaseForm, RingsAndShellsConserveEnergy) {
  for (const Geometry geometry : {Geometry::kAxisymmetric, Geometry::kSpherical}) {
    for (const PairForm form : {PairForm::kStandard, PairForm::kVolume}) {
      for (const AxisForm axis_form : {AxisForm::kConservative, AxisForm::kCompatible}) {
        for (const bool off_axis : {false, true}) {
          const int dim = geometry == Geometry::kAxisymmetric ? 2 : 1;
          Particles p = test_support::RandomGas(
              dim, 300, 300, 29 + dim, [](double u) { return std::pow(10.0, 2.0 * u - 1.0); });
          p.geometry = geometry;
          const double largest_h =
              *std::max_element(p.smoothing_length.begin(), p.smoothing_length.end());
          // r > 0; next to the axis: some particles within 2h of it.
          const double inner = off_axis ? 2.0 * largest_h : 0.05 * largest_h;
          std::size_t n_near_axis = 0;
          for (std::size_t i = 0; i < p.size(); ++i) {
            p.x[i] = inner + 0.95 * p.x[i];
            n_near_axis += p.x[i] < 2.0 * p.smoothing_length[i] ? 1 : 0;
          }
          const ViscosityParameters viscosity{1.0, 2.0, 0.01, 0.0};
          NeighbourList list;
          BuildNeighbourList(p, 2.2, true, &list);
          FluidRates rates;
          ComputeFluidRates(p, list, KernelType::kCubicSpline, viscosity, &rates, form, axis_form);
          double power = 0.0, power_scale = 0.0;
          for (std::size_t i = 0; i < p.n_owned; ++i) {
            const double work =
                p.mass[i] * (p.vx[i] * rates.ax[i] + p.vy[i] * rates.ay[i] + p.vz[i] * rates.az[i]);
            power += work + p.mass[i] * rates.energy_rate[i];
            power_scale = std::max(power_scale, std::fabs(work));
          }
          ASSERT_GT(power_scale, 0.0);
          const std::string where = "geometry " + std::to_string(static_cast<int>(geometry)) +
                                    " form " + std::to_string(static_cast<int>(form)) +
                                    " axis form " + std::to_string(static_cast<int>(axis_form)) +
                                    (off_axis ? " off the axis" : " next to the axis");
          if (off_axis) {
            EXPECT_EQ(n_near_axis, 0u) << where;
          } else {
            ASSERT_GT(n_near_axis, 0u) << where;
          }
          if (axis_form == AxisForm::kCompatible && geometry == Geometry::kAxisymmetric &&
              !off_axis) {
            EXPECT_GT(std::fabs(power), 1e-6 * power_scale) << where;
          } else {
            EXPECT_NEAR(power, 0.0, 1e-12 * power_scale) << where;
          }
        }
      }
    }
  }
}

// The interface treatments (PairForm::kInterfaceRiemann, kInterfaceVolume) on a random gas of
// two materials: momentum (planar) and total energy (planar, rings, shells) are conserved by the
// pair exchange.
TEST(Interface, TwoMaterialsConserveMomentumAndEnergy) {
  for (const PairForm form : {PairForm::kInterfaceRiemann, PairForm::kInterfaceVolume}) {
    SCOPED_TRACE(form == PairForm::kInterfaceRiemann ? "riemann" : "volume");
    for (const Geometry geometry :
         {Geometry::kPlanar, Geometry::kAxisymmetric, Geometry::kSpherical}) {
      for (const int dim : {1, 2, 3}) {
        if (geometry == Geometry::kAxisymmetric && dim != 2) continue;
        if (geometry == Geometry::kSpherical && dim != 1) continue;
        Particles p = test_support::RandomGas(
            dim, 300, 300, 41 + dim, [](double u) { return std::pow(10.0, 2.0 * u - 1.0); });
        p.geometry = geometry;
        std::size_t n_cross_candidates = 0;
        for (std::size_t i = 0; i < p.size(); ++i) {
          p.x[i] = 0.05 + 0.95 * p.x[i];  // r > 0 for rings and shells
          p.material[i] = p.x[i] < 0.5 ? 0 : 1;
          n_cross_candidates += p.material[i];
        }
        ASSERT_GT(n_cross_candidates, 0u);
        const ViscosityParameters viscosity{1.0, 2.0, 0.01, 0.0};
        NeighbourList list;
        BuildNeighbourList(p, 2.2, true, &list);
        FluidRates rates, standard;
        // The conservative axis form: exact for every particle (see RingsAndShellsConserveEnergy).
        ComputeFluidRates(p, list, KernelType::kCubicSpline, viscosity, &rates, form,
                          AxisForm::kConservative);
        ComputeFluidRates(p, list, KernelType::kCubicSpline, viscosity, &standard);
        double momentum = 0.0, momentum_scale = 0.0, power = 0.0, power_scale = 0.0, change = 0.0;
        for (std::size_t i = 0; i < p.n_owned; ++i) {
          const double work =
              p.mass[i] * (p.vx[i] * rates.ax[i] + p.vy[i] * rates.ay[i] + p.vz[i] * rates.az[i]);
          power += work + p.mass[i] * rates.energy_rate[i];
          power_scale = std::max(power_scale, std::fabs(work));
          momentum += p.mass[i] * rates.ax[i];
          momentum_scale = std::max(momentum_scale, std::fabs(p.mass[i] * rates.ax[i]));
          change = std::max(change, std::fabs(rates.ax[i] - standard.ax[i]));
        }
        ASSERT_GT(power_scale, 0.0);
        EXPECT_GT(change, 1e-6 * LargestOf(standard.ax));  // the interface pairs did change
        EXPECT_NEAR(power, 0.0, 1e-12 * power_scale) << "geometry " << static_cast<int>(geometry);
        if (geometry == Geometry::kPlanar) {
          EXPECT_NEAR(momentum, 0.0, 1e-12 * momentum_scale);
        }
      }
    }
  }
}

// A 2D lattice (spacing dx, h = 1.3 dx) of water (1000 kg/m^3) below air (1.2 kg/m^3), both at
// p = 1e5 Pa and at rest; the particles more than 3 h from the lattice's edges (which lack
// neighbours) are checked. The density is each form's own summation.
struct AirOnWater {
  static constexpr int kCells = 24;
  static constexpr double kSpacing = 0.01, kPressure = 1e5;
  Particles p;
  NeighbourList list;

  AirOnWater() {
    p.dim = 2;
    for (int row = 0; row < kCells; ++row) {
      for (int column = 0; column < kCells; ++column) {
        const std::size_t k = p.Append();
        p.x[k] = (column + 0.5) * kSpacing;
        p.y[k] = (row + 0.5) * kSpacing;
        const double density = row < kCells / 2 ? 1000.0 : 1.2;
        p.mass[k] = density * kSpacing * kSpacing;
        p.pressure[k] = kPressure;
        p.sound_speed[k] = row < kCells / 2 ? 1480.0 : 340.0;
        p.smoothing_length[k] = 1.3 * kSpacing;
      }
    }
    p.n_owned = p.size();
    BuildNeighbourList(p, 2.0, true, &list);
  }
  // Continuity-density state: each particle's density its material's (water 0, air 1), as a
  // scene starts it, in `geometry` with area masses rho dx^2; the lattice moved `offset` along r
  // (x), the list rebuilt.
  void SetMaterialDensities(Geometry geometry, double offset) {
    p.geometry = geometry;
    for (std::size_t i = 0; i < p.size(); ++i) {
      const bool water = p.y[i] < 0.5 * kCells * kSpacing;
      p.x[i] += offset;
      p.density[i] = water ? 1000.0 : 1.2;
      p.material[i] = water ? 0 : 1;
      p.mass[i] = p.density[i] * kSpacing * kSpacing /
                  GeometryWeight(geometry, p.x[i], p.smoothing_length[i]);
    }
    if (offset != 0.0) BuildNeighbourList(p, 2.0, true, &list);
  }
  bool Interior(std::size_t i) const {
    const double margin = 3.0 * 1.3 * kSpacing, size = kCells * kSpacing;
    return p.x[i] > margin && p.x[i] < size - margin && p.y[i] > margin && p.y[i] < size - margin;
  }
  // The largest |a| rho dx / p of the interior particles, and the largest air density there.
  void Evaluate(PairForm form, double* worst_force, double* air_density) {
    std::vector<double> density;
    ComputeSummationDensity(p, list, KernelType::kCubicSpline, &density, form);
    for (std::size_t i = 0; i < p.size(); ++i) p.density[i] = density[i];
    FluidRates rates;
    ComputeFluidRates(p, list, KernelType::kCubicSpline, ViscosityParameters{}, &rates, form);
    *worst_force = 0.0;
    *air_density = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (!Interior(i)) continue;
      const double a = std::hypot(rates.ax[i], rates.ay[i]);
      *worst_force = std::max(*worst_force, a * p.density[i] * kSpacing / kPressure);
      if (p.y[i] > 0.5 * kCells * kSpacing) *air_density = std::max(*air_density, p.density[i]);
    }
  }
};

TEST(MultiphaseForm, DensityJumpUnderUniformPressureIsInEquilibrium) {
  AirOnWater volume_case, standard_case;
  double volume_force = 0.0, volume_air = 0.0, standard_force = 0.0, standard_air = 0.0;
  volume_case.Evaluate(PairForm::kVolume, &volume_force, &volume_air);
  standard_case.Evaluate(PairForm::kStandard, &standard_force, &standard_air);
  std::printf(
      "VERIFY multiphase air_on_water volume: |a| rho dx / p %.3g, air density %.4g; standard: "
      "%.3g, %.4g\n",
      volume_force, volume_air, standard_force, standard_air);
  EXPECT_LT(volume_force, 1e-12);
  EXPECT_NEAR(volume_air, 1.2, 0.01 * 1.2);  // the lattice sum's own error only
  // The standard summation gives the air next to the water a mixed density, and its pressure
  // terms do not balance across the jump.
  EXPECT_GT(standard_air, 100.0);
  EXPECT_GT(standard_force, 0.1);
}

// The same air on water with continuity density (each particle's density is its material's, as a
// scene starts it), planar and in rings (area masses rho dx^2, the lattice from the axis): under
// the volume interface the interior is in equilibrium; under the standard terms it is not.
double WorstContinuityForce(Geometry geometry, PairForm form) {
  AirOnWater air_on_water;
  air_on_water.SetMaterialDensities(geometry, 0.0);
  const Particles& p = air_on_water.p;
  FluidRates rates;
  ComputeFluidRates(p, air_on_water.list, KernelType::kCubicSpline, ViscosityParameters{}, &rates,
                    form);
  double worst = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (!air_on_water.Interior(i)) continue;
    const double a = std::hypot(rates.ax[i], rates.ay[i]);
    worst = std::max(worst, a * p.density[i] * AirOnWater::kSpacing / AirOnWater::kPressure);
  }
  return worst;
}

TEST(InterfaceVolume, DensityJumpUnderUniformPressureIsInEquilibrium) {
  for (const Geometry geometry : {Geometry::kPlanar, Geometry::kAxisymmetric}) {
    const double volume = WorstContinuityForce(geometry, PairForm::kInterfaceVolume);
    const double standard = WorstContinuityForce(geometry, PairForm::kStandard);
    std::printf(
        "VERIFY interface_volume air_on_water %s: |a| rho dx / p %.3g (standard terms %.3g)\n",
        geometry == Geometry::kPlanar ? "planar" : "rings", volume, standard);
    EXPECT_LT(volume, 1e-12);
    EXPECT_GT(standard, 0.1);
  }
}

// The outside pressure of the open sides (AddOutsidePressure): a lattice at a uniform pressure
// p, with nothing beyond its edges, feels p_o = p outside as the gauge form of its pressure terms
// (each pair's terms with p - p_o = 0, in the weights of its form), so every particle, the edge
// rows included, is then in equilibrium (air on water, the standard and the volume interface
// weights, planar and rings); without it the edges are pushed outwards.
TEST(OutsidePressure, UniformPressureAtOpenEdgesIsInEquilibrium) {
  for (const Geometry geometry : {Geometry::kPlanar, Geometry::kAxisymmetric}) {
    for (const PairForm form : {PairForm::kStandard, PairForm::kInterfaceVolume}) {
      AirOnWater air_on_water;
      // In rings, r in [1, 1.24] m: away from the axis (the test has no axis mirror).
      air_on_water.SetMaterialDensities(geometry, geometry == Geometry::kPlanar ? 0.0 : 1.0);
      const Particles& p = air_on_water.p;
      const std::vector<char> everywhere(p.n_owned, 1);
      FluidRates rates;
      ComputeFluidRates(p, air_on_water.list, KernelType::kCubicSpline, ViscosityParameters{},
                        &rates, form);
      // Without the outside pressure the edges feel vacuum (and the standard terms the jump).
      double vacuum = 0.0;
      for (std::size_t i = 0; i < p.n_owned; ++i) {
        vacuum = std::max(vacuum, std::hypot(rates.ax[i], rates.ay[i]) * p.density[i] *
                                      AirOnWater::kSpacing / AirOnWater::kPressure);
      }
      std::array<std::vector<double>, 3> added;
      AddOutsidePressure(p, air_on_water.list, KernelType::kCubicSpline, form,
                         AirOnWater::kPressure, everywhere, &rates, &added);
      double worst = 0.0;
      for (std::size_t i = 0; i < p.n_owned; ++i) {
        worst = std::max(worst, std::hypot(rates.ax[i], rates.ay[i]) * p.density[i] *
                                    AirOnWater::kSpacing / AirOnWater::kPressure);
      }
      std::printf("VERIFY outside_pressure %s %s: |a| rho dx / p with p_o = p %.3g (vacuum %.3g)\n",
                  geometry == Geometry::kPlanar ? "planar" : "rings",
                  form == PairForm::kStandard ? "standard" : "volume", worst, vacuum);
      EXPECT_LT(worst, 1e-12);
      EXPECT_GT(vacuum, 0.1);
    }
  }
}

}  // namespace
}  // namespace undex::sph
