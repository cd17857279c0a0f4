// JWL equation of state of detonation products; see jwl.hpp and docs/theory/eos.md section 2.
#include "materials/jwl.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace undex::materials {
PetscErrorCode Jwl::SetFromOptions(PetscOptionItems* PetscOptionsObject, const std::string& prefix,
                                   const ParameterDefaults& defaults) {
  PetscFunctionBeginUser;
  PetscCall(ReadEosConstant(PetscOptionsObject, defaults, "rho0",
                            "JWL: density of the unreacted explosive in kg/m^3 (> 0)",
                            &constants_.rho0));
  PetscCall(
      ReadEosConstant(PetscOptionsObject, defaults, "A", "JWL: A in Pa (>= 0)", &constants_.A));
  PetscCall(
      ReadEosConstant(PetscOptionsObject, defaults, "B", "JWL: B in Pa (>= 0)", &constants_.B));
  PetscCall(ReadEosConstant(PetscOptionsObject, defaults, "R1", "JWL: R1 (> R2)", &constants_.R1));
  PetscCall(ReadEosConstant(PetscOptionsObject, defaults, "R2", "JWL: R2 (> 0)", &constants_.R2));
  PetscCall(ReadEosConstant(PetscOptionsObject, defaults, "omega", "JWL: omega (> 0)",
                            &constants_.omega));
  PetscCall(ReadEosConstant(PetscOptionsObject, defaults, "e0",
                            "JWL: detonation energy per unit mass in J/kg (> 0)", &constants_.e0));
  PetscCall(ReadEosConstant(PetscOptionsObject, defaults, "D",
                            "JWL: detonation speed in m/s (> 0), used by the programmed burn",
                            &constants_.D));
  PetscCall(ReadEosConstant(PetscOptionsObject, defaults, "p_cj",
                            "JWL: Chapman-Jouguet pressure in Pa (> 0), a reference value",
                            &constants_.p_cj));
  const char* p = prefix.c_str();
  PetscCheck(constants_.rho0 > 0.0, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT,
             "-%srho0 = %g is not allowed: the JWL reference density rho0 must be > 0", p,
             constants_.rho0);
  PetscCheck(constants_.A >= 0.0, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT,
             "-%sA = %g is not allowed: the JWL A must be >= 0", p, constants_.A);
  PetscCheck(constants_.B >= 0.0, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT,
             "-%sB = %g is not allowed: the JWL B must be >= 0", p, constants_.B);
  PetscCheck(constants_.R2 > 0.0, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT,
             "-%sR2 = %g is not allowed: the JWL R2 must be > 0", p, constants_.R2);
  PetscCheck(constants_.R1 > constants_.R2, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT,
             "-%sR1 = %g is not allowed with -%sR2 = %g: the JWL rates must satisfy R1 > R2", p,
             constants_.R1, p, constants_.R2);
  PetscCheck(constants_.omega > 0.0, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT,
             "-%somega = %g is not allowed: the JWL omega must be > 0", p, constants_.omega);
  PetscCheck(constants_.e0 > 0.0, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT,
             "-%se0 = %g is not allowed: the detonation energy e0 must be > 0", p, constants_.e0);
  PetscCheck(constants_.D > 0.0, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT,
             "-%sD = %g is not allowed: the detonation speed D must be > 0", p, constants_.D);
  PetscCheck(constants_.p_cj > 0.0, PETSC_COMM_WORLD, PETSC_ERR_USER_INPUT,
             "-%sp_cj = %g is not allowed: the Chapman-Jouguet pressure must be > 0", p,
             constants_.p_cj);
  PetscFunctionReturn(0);
}

double Jwl::ColdPressure(double V) const {
  return constants_.A * (1.0 - constants_.omega / (constants_.R1 * V)) *
             std::exp(-constants_.R1 * V) +
         constants_.B * (1.0 - constants_.omega / (constants_.R2 * V)) *
             std::exp(-constants_.R2 * V);
}

void Jwl::Evaluate(double density, double specific_energy, double* pressure,
                   double* sound_speed) const {
  const double c_floor = kSoundSpeedFloorFraction * constants_.D;
  if (density <= 0.0) {  // vacuum: no pressure, the floor as signal speed (NaN propagates)
    *pressure = 0.0;
    *sound_speed = c_floor;
    return;
  }
  const double V = constants_.rho0 / density;
  const double w = constants_.omega;
  const double exp1 = std::exp(-constants_.R1 * V), exp2 = std::exp(-constants_.R2 * V);
  const double p = constants_.A * (1.0 - w / (constants_.R1 * V)) * exp1 +
                   constants_.B * (1.0 - w / (constants_.R2 * V)) * exp2 +
                   w * density * specific_energy;
  // d/dV of A(1 - w/(R V))e^(-R V) = A e^(-R V) (w/(R V^2) + w/V - R); dV/drho = -V/rho.
  const double dcold_dV =
      constants_.A * exp1 * (w / (constants_.R1 * V * V) + w / V - constants_.R1) +
      constants_.B * exp2 * (w / (constants_.R2 * V * V) + w / V - constants_.R2);
  const double dp_drho = -dcold_dV * V / density + w * specific_energy;
  const double dp_de = w * density;
  const double c2 = dp_drho + p / (density * density) * dp_de;
  *pressure = p;
  *sound_speed = std::sqrt(std::max(c2, c_floor * c_floor));
}

double Jwl::SpecificEnergy(double density, double pressure) const {
  return (pressure - ColdPressure(constants_.rho0 / density)) / (constants_.omega * density);
}

std::string Jwl::Describe() const {
  std::ostringstream out;
  out << "JWL, rho0 = " << constants_.rho0 << " kg/m^3, A = " << constants_.A
      << " Pa, B = " << constants_.B << " Pa, R1 = " << constants_.R1 << ", R2 = " << constants_.R2
      << ", omega = " << constants_.omega << ", e0 = " << constants_.e0
      << " J/kg, D = " << constants_.D << " m/s, p_cj = " << constants_.p_cj << " Pa";
  return out.str();
}

}  // namespace undex::materials
