// The charge load law of -shell_pressure_profile charge (fem/shell_solver.hpp, ChargeLoad): its
// default constants against the free-field study's figures (docs/cases/free_field_load.md), the
// footprint cap, the near/far switch, the arrival table and cube-root similarity.
#include <gtest/gtest.h>

#include <cmath>

#include "fem/shell_solver.hpp"

namespace {

using undex::fem::ChargeLawAt;
using undex::fem::ChargeLoad;
using undex::fem::ChargePressure;
using undex::fem::ChargeRadius;

ChargeLoad Charge(double mass) {
  ChargeLoad charge;
  charge.mass = mass;
  return charge;
}

// P_m [Pa] of the documented law written out here: K (W^(1/3)/R)^alpha MPa.
double PowerLaw(double k, double exponent, double mass, double distance) {
  return 1e6 * k * std::pow(std::cbrt(mass) / distance, exponent);
}

TEST(ChargeLoad, ChargeRadiusIsThatOfTheFreeFieldStudy) {
  // r0 = 52.71 mm for 1 kg of TNT, 105.42 mm for 8 kg (docs/cases/free_field_load.md).
  EXPECT_NEAR(ChargeRadius(1.0), 0.05271, 5e-6);
  EXPECT_NEAR(ChargeRadius(8.0), 2.0 * ChargeRadius(1.0), 1e-15);
  EXPECT_NEAR(ChargeRadius(0.05), 0.01942, 5e-6);
}

TEST(ChargeLoad, NearAndFarLawsAreTheDocumentedFits) {
  const ChargeLoad charge = Charge(1.0);
  const double r0 = ChargeRadius(1.0);
  double peak, theta, arrival;
  // Near law (1.5-6 r0): K = 22.6 MPa, alpha = 1.928, K_theta = 0.424 ms, beta = -1.57.
  ChargeLawAt(charge, 3.0 * r0, &peak, &theta, &arrival);
  EXPECT_NEAR(peak / PowerLaw(22.6, 1.928, 1.0, 3.0 * r0), 1.0, 1e-13);
  EXPECT_NEAR(theta / (1e-3 * 0.424 * std::pow(1.0 / (3.0 * r0), -1.57)), 1.0, 1e-13);
  // Far law (6-12 r0): K = 45.9 MPa, alpha = 1.381, K_theta = 0.0966 ms, beta = -0.479.
  ChargeLawAt(charge, 8.0 * r0, &peak, &theta, &arrival);
  EXPECT_NEAR(peak / PowerLaw(45.9, 1.381, 1.0, 8.0 * r0), 1.0, 1e-13);
  EXPECT_NEAR(theta / (1e-3 * 0.0966 * std::pow(1.0 / (8.0 * r0), -0.479)), 1.0, 1e-13);
  // The switch at 6 r0: the far law from there on, the near law just inside.
  ChargeLawAt(charge, 6.0 * r0, &peak, &theta, &arrival);
  EXPECT_NEAR(peak / PowerLaw(45.9, 1.381, 1.0, 6.0 * r0), 1.0, 1e-13);
  ChargeLawAt(charge, 5.999 * r0, &peak, &theta, &arrival);
  EXPECT_NEAR(peak / PowerLaw(22.6, 1.928, 1.0, 5.999 * r0), 1.0, 1e-13);
}

TEST(ChargeLoad, LawFollowsTheConvergedPeaksWithinItsFitError) {
  // The 1D spherical r0/160 peaks [MPa] (docs/cases/free_field_load.md, "1D spherical
  // cross-check"): the near fit within its largest residual (9.0%) at 1.5-5 r0, the far fit within
  // 0.5% at 6-12 r0 (its rms is 0.2%).
  const double r0 = ChargeRadius(1.0);
  const double scaled[] = {1.5, 2.0, 3.0, 4.0, 5.0, 6.0, 8.0, 10.0, 12.0};
  const double converged[] = {3280.3, 1667.0, 725.7, 430.9, 297.6, 225.5, 150.8, 111.0, 86.6};
  for (int i = 0; i < 9; ++i) {
    double peak, theta, arrival;
    ChargeLawAt(Charge(1.0), scaled[i] * r0, &peak, &theta, &arrival);
    EXPECT_NEAR(peak / (1e6 * converged[i]), 1.0, scaled[i] < 6.0 ? 0.091 : 0.005)
        << "at " << scaled[i] << " r0";
  }
}

TEST(ChargeLoad, FootprintIsCappedAtTheLawsInnermostValue) {
  const ChargeLoad charge = Charge(0.05);
  const double r0 = ChargeRadius(0.05);
  double cap_peak, cap_theta, arrival, peak, theta;
  ChargeLawAt(charge, 1.5 * r0, &cap_peak, &cap_theta, &arrival);
  for (const double scaled : {0.2, 1.0, 1.2, 1.4999}) {
    ChargeLawAt(charge, scaled * r0, &peak, &theta, &arrival);
    EXPECT_DOUBLE_EQ(peak, cap_peak);
    EXPECT_DOUBLE_EQ(theta, cap_theta);
  }
  // 3011 MPa at 1.5 r0 whatever the mass (the near law there).
  EXPECT_NEAR(cap_peak / 1e6, 3011.4, 0.1);
  // A cap at the charge surface extrapolates the near law to 1 r0.
  ChargeLoad surface = charge;
  surface.cap_radius = 1.0;
  ChargeLawAt(surface, 1.2 * r0, &peak, &theta, &arrival);
  EXPECT_NEAR(peak / PowerLaw(22.6, 1.928, 0.05, 1.2 * r0), 1.0, 1e-13);
}

TEST(ChargeLoad, ArrivalFollowsTheMeasuredPeakTimes) {
  const double r0 = ChargeRadius(1.0);
  double peak, theta, arrival;
  // The 1 kg peak times (docs/cases/free_field_load.md, "Pulse shape"): 73.5 us at 4 r0, 321.9 us
  // at 12 r0; halfway between 10 and 12 r0 the mean; at the charge surface r0/D.
  ChargeLawAt(Charge(1.0), 4.0 * r0, &peak, &theta, &arrival);
  EXPECT_NEAR(arrival, 73.5e-6, 1e-12);
  ChargeLawAt(Charge(1.0), 12.0 * r0, &peak, &theta, &arrival);
  EXPECT_NEAR(arrival, 321.9e-6, 1e-12);
  ChargeLawAt(Charge(1.0), 11.0 * r0, &peak, &theta, &arrival);
  EXPECT_NEAR(arrival, 0.5 * (256.5e-6 + 321.9e-6), 1e-12);
  ChargeLawAt(Charge(1.0), r0, &peak, &theta, &arrival);
  EXPECT_NEAR(arrival, r0 / 6930.0, 1e-12);
  // Beyond 12 r0 at the last segment's speed, 2 r0 in 65.4 us.
  ChargeLawAt(Charge(1.0), 14.0 * r0, &peak, &theta, &arrival);
  EXPECT_NEAR(arrival, 321.9e-6 + 65.4e-6, 1e-12);
  // Or at a given speed from the charge surface.
  ChargeLoad sound = Charge(1.0);
  sound.arrival_speed = 1480.0;
  ChargeLawAt(sound, 5.0 * r0, &peak, &theta, &arrival);
  EXPECT_NEAR(arrival, 4.0 * r0 / 1480.0, 1e-15);
}

TEST(ChargeLoad, PressureHistoryIsTheReflectedExponentialFromArrival) {
  const ChargeLoad charge = Charge(0.05);
  const double distance = 0.1;
  double peak, theta, arrival;
  ChargeLawAt(charge, distance, &peak, &theta, &arrival);
  EXPECT_EQ(ChargePressure(charge, distance, 0.999999 * arrival), 0.0);
  EXPECT_NEAR(ChargePressure(charge, distance, arrival) / (2.0 * peak), 1.0, 1e-14);
  EXPECT_NEAR(ChargePressure(charge, distance, arrival + theta) / (2.0 * peak * std::exp(-1.0)),
              1.0, 1e-14);
  ChargeLoad incident = charge;
  incident.reflection = 1.0;
  EXPECT_NEAR(ChargePressure(incident, distance, arrival + 0.5 * theta),
              0.5 * ChargePressure(charge, distance, arrival + 0.5 * theta), 1e-6);
}

TEST(ChargeLoad, CubeRootSimilarity) {
  // 8 kg at twice the distance and twice the time loads as 1 kg (Hopkinson-Cranz), near and far,
  // inside the cap, before and after arrival.
  const double r0 = ChargeRadius(1.0);
  for (const double scaled : {1.2, 2.5, 5.5, 7.0, 13.0}) {
    double peak, theta, arrival;
    ChargeLawAt(Charge(1.0), scaled * r0, &peak, &theta, &arrival);
    for (const double time : {0.5 * arrival, arrival + 0.3 * theta, arrival + 3.0 * theta}) {
      const double small = ChargePressure(Charge(1.0), scaled * r0, time);
      const double large = ChargePressure(Charge(8.0), 2.0 * scaled * r0, 2.0 * time);
      EXPECT_NEAR(large, small, 1e-12 * peak) << scaled << " r0, t = " << time;
    }
  }
}

}  // namespace
